#pragma once
// Map sources: ROS map_server YAML + PGM/PNG files, the built-in floor plans in maps/,
// and the procedural generator ("random:seed=S,area=A").
#include <string>
#include <vector>

#include "o4a/sim/occupancy_map.h"

namespace o4a::sim {

// Reads a map_server YAML (image, resolution, origin, negate, occupied_thresh,
// free_thresh, optional mode: trinary|scale|raw). InputError names the file and field.
OccupancyMap LoadMapServerYaml(const std::string& yaml_path);

// Writes a map as map_server YAML + PGM (trinary: 0 occupied, 254 free, 205 unknown).
void SaveMapServerYaml(const OccupancyMap& map, const std::string& yaml_path);

struct BuiltinMap {
  std::string name;
  std::string yaml_path;
};
// The built-in maps in `maps_dir`, the default first (its name is in maps/DEFAULT).
std::vector<BuiltinMap> ListBuiltinMaps(const std::string& maps_dir);
std::string DefaultMapName(const std::string& maps_dir);

// Resolves a map argument: a built-in name, "random:seed=S,area=A", or a YAML path.
OccupancyMap ResolveMap(const std::string& spec, const std::string& maps_dir);

}  // namespace o4a::sim
