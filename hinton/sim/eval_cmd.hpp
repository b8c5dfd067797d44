#pragma once
#include "common/app.hpp"

namespace hinton {
void add_eval_command(isee::Program& program);  // hinton eval
}
