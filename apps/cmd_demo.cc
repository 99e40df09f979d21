// o4a demo: the pipeline on the default built-in map, into runs/demo/.
// Stages so far: map figure → sample views → dataset collection → index.md.
#include <CLI/CLI.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "app_context.h"
#include "commands.h"
#include "o4a/core/dataset.h"
#include "o4a/core/errors.h"
#include "o4a/core/rng.h"
#include "o4a/sim/explorer.h"
#include "o4a/sim/map_loader.h"
#include "o4a/viz/image_io.h"

namespace o4a::app {

namespace fs = std::filesystem;

namespace {
struct DemoArgs {
  std::string out = "runs/demo", map, config;
  std::vector<std::string> set;
  std::uint64_t seed = 1;
  bool quick = false;
};

// A stage is complete when its output exists and reads back (checked, not assumed).
bool DatasetIsValid(const std::string& path) {
  if (!fs::exists(path)) return false;
  try {
    DatasetReader::Open(path);
    return true;
  } catch (const InputError&) {
    return false;
  }
}

void RunDemo(const DemoArgs& a) {
  const auto t0 = std::chrono::steady_clock::now();
  Config config = LoadConfig(a.config, a.set);
  const std::string map = a.map.empty() ? sim::DefaultMapName(MapsDir()) : a.map;
  fs::create_directories(a.out);
  const auto sim_options = sim::SimulatorOptions::FromConfig(config);
  auto world = MakeWorld(map, sim_options);

  std::cout << "[1/3] map figure\n";
  viz::WritePng(viz::RenderMapFigure(MapFigureFor(*world, "map: " + map)), a.out + "/map.png");

  std::cout << "[2/3] sample views\n";
  Rng rng = Rng(a.seed).Derive(streams::kEpisodes);
  sim::Simulator simulator(*world);
  std::vector<std::string> views;
  for (int k = 0; k < 4; ++k) {
    const auto& space = world->space();
    const auto& g = space.geometry;
    Point2 p;
    do {
      p = {g.origin.x + rng.Uniform() * g.width * g.resolution, g.origin.y + rng.Uniform() * g.height * g.resolution};
    } while (!space.IsNavigable(p));
    simulator.Teleport({p.x, p.y, rng.Uniform(-kPi, kPi)});
    const Observation obs = simulator.Observe();
    const std::string name = "view_" + std::to_string(k) + ".png";
    viz::WritePng(viz::Upscale(viz::HStack({obs.front, obs.back}), 4), a.out + "/" + name);
    views.push_back(name);
  }

  std::cout << "[3/3] collect dataset\n";
  const std::string data = a.out + "/data.h5";
  auto collect = sim::CollectOptions::FromConfig(config);
  if (a.quick) {
    collect.trajectories = std::min(collect.trajectories, 4);
    collect.explorer.steps = std::min(collect.explorer.steps, 100);
  }
  std::string collect_note;
  if (DatasetIsValid(data)) {
    collect_note = "kept the existing, valid " + data;
    std::cout << "      " << collect_note << "\n";
  } else {
    DatasetWriter writer(data, config.ToYaml());
    const EnvironmentInfo info = sim::MakeEnvironmentInfo(world->map().name(), map, sim_options, a.seed);
    writer.BeginEnvironment(info);
    ProgressBar bar("collect", std::cerr, IsTerminal(std::cerr));
    const auto summary = sim::CollectEnvironment(*world, collect, a.seed, &writer, bar.AsCallback());
    bar.Finish();
    writer.EndEnvironment();
    writer.Finish();
    collect_note = summary.BriefReport();
  }

  std::ofstream index(a.out + "/index.md");
  index << "# o4a demo on `" << map << "`\n\n"
        << "Stages run so far: map figure, sample views, dataset collection. Training, the graph,\n"
        << "audits, topology and navigation join as their issues land.\n\n"
        << "## Map\n\n![map](map.png)\n\n"
        << "Navigable area " << world->report().navigable_area_m2 << " m², " << world->report().holes
        << " hole(s).\n\n## Views (front | back)\n\n";
  for (const auto& v : views) index << "![" << v << "](" << v << ")\n";
  index << "\n## Dataset\n\n`data.h5`: " << collect_note << "\n";
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "\nsummary\n  map        " << map << " (" << world->report().navigable_area_m2
            << " m² navigable, " << world->report().holes << " holes)\n  dataset    " << data << ": "
            << collect_note << "\n  report     " << a.out << "/index.md\n  time       " << secs << " s\n";
}
}  // namespace

void AddDemoCommand(CLI::App& app) {
  auto args = std::make_shared<DemoArgs>();
  auto* cmd = app.add_subcommand("demo", "Run the pipeline on the default map into runs/demo/ (resumable)");
  cmd->add_option("--out", args->out, "Output folder");
  cmd->add_option("--map", args->map, "Map (default: the default built-in map)");
  cmd->add_option("--config", args->config, "Config YAML (default configs/demo.yaml)");
  cmd->add_option("--set", args->set, "Override a config key: key=value (repeatable)");
  cmd->add_option("--seed", args->seed, "Random seed");
  cmd->add_flag("--quick", args->quick, "Smaller everything, same stages (≤ 3 minutes)");
  cmd->callback([args] { RunDemo(*args); });
}

}  // namespace o4a::app
