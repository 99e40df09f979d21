// o4a collect --map MAP [--map MAP2 …] --trajectories N --steps T --seed S --out data.h5
#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>

#include "app_context.h"
#include "commands.h"
#include "o4a/core/dataset.h"
#include "o4a/core/errors.h"
#include "o4a/sim/explorer.h"
#include "o4a/sim/map_loader.h"
#include "option_checks.h"

namespace o4a::app {

namespace {
struct CollectArgs {
  std::vector<std::string> maps;
  std::string out, config;
  std::vector<std::string> set;
  int trajectories = 0, steps = 0, image_size = 0, threads = 0;
  std::uint64_t seed = 0;
};

// Environment names must be unique HDF5 group names.
std::string EnvName(const sim::OccupancyMap& map, const std::vector<std::string>& taken) {
  std::string name;
  for (char c : map.name()) name += (std::isalnum(static_cast<unsigned char>(c)) || c == '_') ? c : '_';
  std::string unique = name;
  for (int k = 2; std::find(taken.begin(), taken.end(), unique) != taken.end(); ++k)
    unique = name + "_" + std::to_string(k);
  return unique;
}
}  // namespace

void AddCollectCommand(CLI::App& app) {
  auto args = std::make_shared<CollectArgs>();
  auto* cmd = app.add_subcommand("collect",
                                 "Explore maps and record a dataset (images, actions; GT poses kept apart)");
  cmd->add_option("--map", args->maps, "Map (repeat for a multi-environment dataset)")->required();
  cmd->add_option("--trajectories", args->trajectories, "Trajectories per map (default: config)")
      ->check(PositiveCount());
  cmd->add_option("--steps", args->steps, "Frames per trajectory (default: config)")->check(PositiveCount());
  cmd->add_option("--image-size", args->image_size, "Square view size in pixels (default: config, 64)")
      ->check(PositiveCount());
  cmd->add_option("--seed", args->seed, "Random seed (same seed, same bytes)");
  cmd->add_option("--threads", args->threads, "Worker threads (default: all cores)")->check(PositiveCount());
  cmd->add_option("--out", args->out, "Output HDF5 dataset")->required();
  cmd->add_option("--config", args->config, "Config YAML (default configs/demo.yaml)");
  cmd->add_option("--set", args->set, "Override a config key: key=value (repeatable)");
  cmd->callback([args] {
    Config config = LoadConfig(args->config, args->set);
    SetImageSize(&config, args->image_size);
    if (args->trajectories > 0) config.Override("collect.trajectories", std::to_string(args->trajectories));
    if (args->steps > 0) config.Override("collect.steps", std::to_string(args->steps));
    config.Override("collect.seed", std::to_string(args->seed));
    const auto sim_options = sim::SimulatorOptions::FromConfig(config);
    auto collect = sim::CollectOptions::FromConfig(config);
    collect.threads = args->threads;
    EnsureParentDir(args->out);
    DatasetWriter writer(args->out, config.ToYaml());
    std::vector<std::string> names;
    for (size_t m = 0; m < args->maps.size(); ++m) {
      const std::string& spec = args->maps[m];
      sim::OccupancyMap map = sim::ResolveMap(spec, MapsDir());
      const EnvironmentInfo info =
          sim::MakeEnvironmentInfo(EnvName(map, names), spec, sim_options, args->seed + m);
      names.push_back(info.name);
      const sim::World world(std::move(map), sim_options, spec);
      writer.BeginEnvironment(info);
      ProgressBar bar("collect " + info.name, std::cerr, IsTerminal(std::cerr));
      const auto summary = sim::CollectEnvironment(world, collect, args->seed + m, &writer, bar.AsCallback());
      bar.Finish();
      writer.EndEnvironment();
      std::cout << info.name << ": " << summary.BriefReport() << "\n";
    }
    writer.Finish();
    std::cout << "wrote " << args->out << "\n";
  });
}

}  // namespace o4a::app
