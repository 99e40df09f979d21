#include "app_context.h"

#include <cstdlib>
#include <filesystem>

#include "o4a/core/errors.h"
#include "o4a/core/grid_topology.h"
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
  Config c = Config::Load(path.empty() ? ConfigsDir() + "/demo.yaml" : path);
  for (const auto& o : overrides) c.Set(o);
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
  // Holes: blocked 4-connected components enclosed by the navigable space.
  std::vector<std::uint8_t> blocked(space.mask.size());
  for (size_t i = 0; i < blocked.size(); ++i) blocked[i] = !space.mask[i];
  const ComponentLabels parts = LabelComponents(blocked, g.width, g.height, 4);
  std::vector<bool> outside(parts.sizes.size(), false);
  for (int cy = 0; cy < g.height; ++cy)
    for (int cx = 0; cx < g.width; ++cx)
      if (cx == 0 || cy == 0 || cx == g.width - 1 || cy == g.height - 1) {
        const int l = parts.label[g.Index(cx, cy)];
        if (l >= 0) outside[l] = true;
      }
  const auto min_cells = static_cast<std::int64_t>(sim::kMinHoleAreaM2 / g.CellArea());
  for (int cy = 0; cy < g.height; ++cy)
    for (int cx = 0; cx < g.width; ++cx) {
      const int i = g.Index(cx, cy);
      viz::MapLayer l;
      const sim::Cell c = map.at(cx, cy);
      if (space.mask[i]) {
        l = viz::MapLayer::kNavigable;
      } else {
        const int part = parts.label[i];
        const bool hole = part >= 0 && !outside[part] && parts.sizes[part] >= min_cells;
        if (c == sim::Cell::kFree)
          l = space.clearance[i] >= space.agent_radius ? viz::MapLayer::kUnreachable
              : hole                                   ? viz::MapLayer::kHole
                                                       : viz::MapLayer::kTooNarrow;
        else
          l = hole ? viz::MapLayer::kHole
              : c == sim::Cell::kOccupied ? viz::MapLayer::kOccupied
                                          : viz::MapLayer::kUnknown;
      }
      in.layer[i] = l;
    }
  const auto& r = world.report();
  char line[256];
  std::snprintf(line, sizeof line, "navigable %.1f m2 of %.1f m2 free, %d hole(s); %d region(s), %.1f m2 dropped",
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
  if (ec) throw InputError(path, "", "cannot create directory " + parent.string() + ": " + ec.message());
}

}  // namespace o4a::app
