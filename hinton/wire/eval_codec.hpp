#pragma once
#include <optional>
#include <string>
// hinton evaluation types <-> isee.farm.v1 messages (proto/farm.proto). Decoding validates what a
// peer sent (ranges, finiteness, enum values) and throws std::invalid_argument naming the field.
#include "hinton/eval/evaluate.hpp"
#include "proto/farm.pb.h"

namespace hinton::wire {

namespace fpb = isee::farm::v1;

inline constexpr const char* kFarmProtocol = "isee.farm";
inline constexpr unsigned kFarmMajor = 1;
// 1.1: EvalSpec.fall_*; 1.2: gravity_scale; 1.3: EvalSpec.settings; 1.4: settings.scale;
// 1.5: fitness terms may read the controller's neurons (a channel naming a port, "@..."), and
//      COURSE_SPEED with its distance; 1.6: FitnessTerm.free_hz
inline constexpr unsigned kFarmMinor = 7;

// The first fitness term of `spec` that a worker of protocol minor `minor` would not evaluate
// (as "term 'LABEL' reads neuron '@...' (1.5)"), or nullopt.
std::optional<std::string> term_newer_than(const EvalSpec& spec, unsigned minor);

void encode(const EvalSpec& spec, fpb::EvalSpec& out);
EvalSpec decode(const fpb::EvalSpec& spec);

void encode(const EvalTask& task, fpb::Task& out);  // task_id, network, spec
EvalTask decode(const fpb::Task& task);             // throws for a bad network or spec

void encode(const EvalResult& result, fpb::Result& out);
EvalResult decode(const fpb::Result& result);  // throws for non-finite fitness, bad status

fpb::Hello make_farm_hello(const std::string& worker_id, unsigned capacity, const std::string& robot);

}  // namespace hinton::wire
