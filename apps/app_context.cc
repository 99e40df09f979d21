#include "app_context.h"

#include <cstdlib>
#include <filesystem>

#include "o4a/analysis/topology_check.h"
#include "o4a/core/errors.h"
#include "o4a/learn/bundle.h"
#include "o4a/sim/map_loader.h"

#ifndef O4A_SOURCE_DIR
#define O4A_SOURCE_DIR "."
#endif

namespace o4a::app {

namespace fs = std::filesystem;

std::string MapsDir() {
  if (const char* env = std::getenv("O4A_MAPS_DIR")) return env;
  return std::string(O4A_SOURCE_DIR) + "/maps";
}

std::string ConfigsDir() {
  if (const char* env = std::getenv("O4A_CONFIGS_DIR")) return env;
  return std::string(O4A_SOURCE_DIR) + "/configs";
}

Config LoadConfig(const std::string& path, const std::vector<std::string>& overrides) {
  const Config defaults = Config::Load(ConfigsDir() + "/demo.yaml");
  Config c = path.empty() ? defaults : Config::Load(path, defaults);
  for (const auto& o : overrides) c.Set(o, defaults);
  return c;
}

Config LoadBundleConfig(const std::string& bundle, const std::string& config_path,
                        const std::vector<std::string>& overrides, const std::vector<std::string>& sections) {
  Config c = config_path.empty()
                 ? Config::FromString(learn::ReadBundleInfo(bundle).config_yaml, bundle + "/bundle.yaml")
                 : LoadConfig(config_path, {});
  const Config defaults = LoadConfig("", {});
  for (const auto& section : sections) c.AddMissing(defaults, section);
  for (const auto& o : overrides) c.Set(o, defaults);
  return c;
}

void SetImageSize(Config* config, int size) {
  if (size <= 0) return;
  config->Override("sim.image_width", std::to_string(size));
  config->Override("sim.image_height", std::to_string(size));
}

std::unique_ptr<sim::World> MakeWorld(const std::string& map_spec, const sim::SimulatorOptions& options) {
  return std::make_unique<sim::World>(sim::ResolveMap(map_spec, MapsDir()), options, map_spec);
}

viz::MapFigureInput MapFigureFor(const sim::World& world, const std::string& title) {
  const auto& map = world.map();
  const auto& space = world.space();
  const GridGeometry& g = map.geometry();
  viz::MapFigureInput in;
  in.geometry = g;
  in.title = title;
  in.layer.resize(static_cast<size_t>(g.width) * g.height);
  // Holes: obstacles enclosed by the navigable space (the topology check's definition).
  const analysis::MapHoles holes = analysis::FindMapHoles(space.mask, space.geometry, sim::kMinHoleAreaM2);
  for (int cy = 0; cy < g.height; ++cy)
    for (int cx = 0; cx < g.width; ++cx) {
      const int i = g.Index(cx, cy);
      viz::MapLayer l;
      const sim::Cell c = map.at(cx, cy);
      if (space.mask[i]) {
        l = viz::MapLayer::kNavigable;
      } else {
        const bool hole = holes.label[i] >= 0;
        if (c == sim::Cell::kFree)
          l = space.clearance[i] >= space.agent_radius ? viz::MapLayer::kUnreachable
              : hole                                   ? viz::MapLayer::kHole
                                                       : viz::MapLayer::kTooNarrow;
        else
          l = hole                        ? viz::MapLayer::kHole
              : c == sim::Cell::kOccupied ? viz::MapLayer::kOccupied
                                          : viz::MapLayer::kUnknown;
      }
      in.layer[i] = l;
    }
  const auto& r = world.report();
  char line[256];
  std::snprintf(line, sizeof line,
                "navigable %.1f m2 of %.1f m2 free, %d hole(s); %d region(s), %.1f m2 dropped",
                r.navigable_area_m2, r.free_area_m2, r.holes, r.regions, r.dropped_area_m2);
  in.notes.push_back(line);
  std::snprintf(line, sizeof line, "%d x %d cells at %.3f m, agent radius %.2f m", g.width, g.height,
                g.resolution, space.agent_radius);
  in.notes.push_back(line);
  return in;
}

void EnsureParentDir(const std::string& path) {
  const fs::path parent = fs::path(path).parent_path();
  if (parent.empty()) return;
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) throw IoError(path, "", "cannot create directory " + parent.string() + ": " + ec.message());
}

}  // namespace o4a::app
