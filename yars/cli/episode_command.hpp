#pragma once
// `yars episode --robot R --seed S --steps N --motors zero|sine [--env flat|barriers]
//  [--substeps K] [--noise SIGMA] [--csv FILE|-]`: one scripted episode in-process.
#include "common/app.hpp"

namespace yars {

void add_episode_command(isee::Program& program);

}  // namespace yars
