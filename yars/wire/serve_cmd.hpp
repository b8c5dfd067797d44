#pragma once
#include "common/app.hpp"

namespace yars::wire {
// Registers `yars serve`.
void add_serve_command(isee::Program& program);
}  // namespace yars::wire
