#pragma once
// What the subcommands do with a config they loaded: read every section into its Options (each
// checks its ranges), fill in missing sections, and write it back into a bundle.
#include "o4a/core/config.h"
#include "o4a/learn/options.h"
#include "o4a/sim/explorer.h"
#include "o4a/sim/simulator.h"

namespace o4a::fuzz {

inline void UseConfig(Config c, const Config& defaults) {
  for (const char* section : {"train_ik", "train_fk", "train_geodesic", "graph"})
    c.AddMissing(defaults, section);
  sim::SimulatorOptions::FromConfig(c);
  sim::CollectOptions::FromConfig(c);
  learn::ModelOptions::FromConfig(c);
  learn::LocalTrainOptions::FromConfig(c);
  learn::IkRefineOptions::FromConfig(c);
  learn::FkTrainOptions::FromConfig(c);
  learn::GeodesicTrainOptions::FromConfig(c);
  learn::GraphBuildOptions::FromConfig(c);
  Config::FromString(c.ToYaml(), "bundle.yaml");
}

}  // namespace o4a::fuzz
