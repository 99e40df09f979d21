// o4a render --map MAP --pose X,Y,THETA_DEG --out view.png
#include <CLI/CLI.hpp>
#include <iostream>
#include <sstream>

#include "app_context.h"
#include "commands.h"
#include "o4a/core/errors.h"
#include "o4a/viz/image_io.h"
#include "option_checks.h"

namespace o4a::app {

namespace {
struct RenderArgs {
  std::string map, pose, out, config;
  std::vector<std::string> set;
  int image_size = 0;
  int scale = 1;
};

Pose2 ParsePose(const std::string& text) {
  std::stringstream ss(text);
  std::string part;
  std::vector<double> v;
  while (std::getline(ss, part, ',')) {
    try {
      size_t used = 0;
      v.push_back(std::stod(part, &used));
      if (used != part.size()) throw std::invalid_argument(part);
    } catch (const std::logic_error&) {
      throw InputError("--pose", text, "expected X,Y,THETA_DEG (numbers)");
    }
  }
  if (v.size() != 3) throw InputError("--pose", text, "expected X,Y,THETA_DEG");
  return {v[0], v[1], DegToRad(v[2])};
}
}  // namespace

void AddRenderCommand(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  auto* cmd = app.add_subcommand("render", "Render the front|back views at a pose, side by side");
  cmd->add_option("--map", args->map, "Built-in name, random:seed=S,area=A, or a map_server YAML")
      ->required();
  cmd->add_option("--pose", args->pose, "X,Y,THETA_DEG in the map frame (metres, degrees CCW from +x)")
      ->required();
  cmd->add_option("--out", args->out, "Output PNG")->required();
  cmd->add_option("--image-size", args->image_size, "Square view size in pixels (default: config)")
      ->check(PositiveCount());
  cmd->add_option("--scale", args->scale, "Enlarge the PNG by this factor (nearest neighbour)")
      ->check(CLI::Range(1, 16));
  cmd->add_option("--config", args->config, "Config YAML (default configs/demo.yaml)");
  cmd->add_option("--set", args->set, "Override a config key: key=value (repeatable)");
  cmd->callback([args] {
    Config config = LoadConfig(args->config, args->set);
    SetImageSize(&config, args->image_size);
    auto world = MakeWorld(args->map, sim::SimulatorOptions::FromConfig(config));
    const Pose2 pose = ParsePose(args->pose);
    if (!world->space().Fits(pose.position()))
      std::cerr << "o4a: warning: the agent does not fit at " << args->pose << " (inside or near a wall)\n";
    sim::Simulator simulator(*world);
    simulator.Teleport(pose);
    const Observation obs = simulator.Observe();
    EnsureParentDir(args->out);
    viz::WritePng(viz::Upscale(viz::HStack({obs.front, obs.back}), args->scale), args->out);
    std::cout << "wrote " << args->out << " (front | back)\n";
  });
}

}  // namespace o4a::app
