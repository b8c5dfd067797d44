#pragma once
// ODE's process and thread set-up: dInitODE2 once per process, dAllocateODEDataForThread once per
// thread. Every Episode calls it; threads that use ODE otherwise call it first.
namespace yars {

void ensure_ode_thread();

}  // namespace yars
