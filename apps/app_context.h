#pragma once
// What every subcommand shares: where the built-in maps and configs live, loading the
// config with its --set overrides, and the map figure input.
#include <string>
#include <vector>

#include "o4a/core/config.h"
#include "o4a/sim/simulator.h"
#include "o4a/viz/map_figure.h"

namespace o4a::app {

// maps/ and configs/ of the source tree (or $O4A_MAPS_DIR / $O4A_CONFIGS_DIR).
std::string MapsDir();
std::string ConfigsDir();

// Loads `path` (default configs/demo.yaml) and applies every "key=value" of --set.
Config LoadConfig(const std::string& path, const std::vector<std::string>& overrides);

// The config a command on a trained bundle runs with: the bundle's own (bundle.yaml), or
// `config_path` when given; then the keys of `sections` it lacks, from configs/demo.yaml (bundles
// trained before those sections existed); then every "key=value" of --set.
Config LoadBundleConfig(const std::string& bundle, const std::string& config_path,
                        const std::vector<std::string>& overrides,
                        const std::vector<std::string>& sections = {});

// --image-size N: square views of N pixels (0 keeps the config's size).
void SetImageSize(Config* config, int size);

// A World for a map argument (built-in name, random:..., or YAML path).
std::unique_ptr<sim::World> MakeWorld(const std::string& map_spec, const sim::SimulatorOptions& options);

viz::MapFigureInput MapFigureFor(const sim::World& world, const std::string& title);

// Creates the parent directory of an output file.
void EnsureParentDir(const std::string& path);

}  // namespace o4a::app
