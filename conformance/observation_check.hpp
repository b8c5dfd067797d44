#pragma once
// What every Observation of a running episode must satisfy (sim.md 3.2-3.3, sim.proto Observation).
#include <cstdint>
#include <string>

#include "proto/sim.pb.h"

namespace conformance {

// Fails the case (CaseFailure) unless `obs` is the observation of `episode_id` at `step`: t =
// step * control period, one value per described sensor and observable, all finite, sensors inside
// their declared range. `what` prefixes the reason ("reset", "step 3 -> 4", ...).
void check_observation(const isee::sim::v1::Observation& obs, std::uint64_t episode_id, std::uint64_t step,
                       const isee::sim::v1::RobotDescription& robot, const std::string& what);

// True when both observations carry bit-identical values (step, t, sensors, observables, done, status).
bool same_observation(const isee::sim::v1::Observation& a, const isee::sim::v1::Observation& b);

// "sensor 'x' differs at step 4: 0.1 vs 0.2" for the first difference, for failure reasons.
std::string first_difference(const isee::sim::v1::Observation& a, const isee::sim::v1::Observation& b,
                             const isee::sim::v1::RobotDescription& robot);

}  // namespace conformance
