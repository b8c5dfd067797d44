#pragma once
#include "common/app.hpp"

namespace hinton::wire {
void add_worker_command(isee::Program& program);  // hinton worker
}
