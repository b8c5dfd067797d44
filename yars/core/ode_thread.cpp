#include "yars/core/ode_thread.hpp"

#include <ode/ode.h>

#include <mutex>
#include <stdexcept>

namespace yars {

void ensure_ode_thread() {
  static std::once_flag init_once;
  std::call_once(init_once, [] {
    if (dInitODE2(0) == 0) throw std::runtime_error("dInitODE2 failed");
  });
  thread_local bool thread_ready = false;
  if (!thread_ready) {
    if (dAllocateODEDataForThread(dAllocateMaskAll) == 0) throw std::runtime_error("dAllocateODEDataForThread failed");
    thread_ready = true;
  }
}

}  // namespace yars
