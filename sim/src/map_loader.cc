#include "o4a/sim/map_loader.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "o4a/core/atomic_write.h"
#include "o4a/core/errors.h"
#include "o4a/core/text_file.h"
#include "o4a/sim/random_floor_plan.h"

namespace o4a::sim {

namespace fs = std::filesystem;

namespace {

constexpr double kMinResolutionM = 1e-4;
constexpr double kMaxResolutionM = 10.0;
constexpr double kMaxOriginM = 1e6;
constexpr double kMaxCells = 1e8;

template <typename T>
T Required(const YAML::Node& root, const std::string& key, const std::string& path) {
  const YAML::Node& node = root[key];
  if (!node.IsDefined() || node.IsNull()) throw InputError(path, key, "missing required field");
  try {
    return node.as<T>();
  } catch (const YAML::Exception&) {
    throw InputError(path, key, "has the wrong type: '" + YAML::Dump(node) + "'");
  }
}

}  // namespace

OccupancyMap LoadMapServerYaml(const std::string& yaml_path) {
  const std::string text = ReadTextFile(yaml_path, "map YAML");
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(yaml_path, "", std::string("malformed YAML: ") + e.what());
  }
  if (!root.IsMap()) throw InputError(yaml_path, "", "a map YAML must be a mapping");
  // map_server's keys only: a misspelled optional one (`negat: 1`) would otherwise read as its default.
  for (const auto& kv : root) {
    const std::string key = kv.first.IsScalar() ? kv.first.as<std::string>() : YAML::Dump(kv.first);
    static const char* const kKeys[] = {"image",           "resolution",  "origin", "negate",
                                        "occupied_thresh", "free_thresh", "mode"};
    if (std::find(std::begin(kKeys), std::end(kKeys), key) == std::end(kKeys))
      throw InputError(
          yaml_path, key,
          "not a map_server key (image, resolution, origin, negate, occupied_thresh, free_thresh, mode)");
  }
  const auto image_name = Required<std::string>(root, "image", yaml_path);
  const auto resolution = Required<double>(root, "resolution", yaml_path);
  const auto origin = Required<std::vector<double>>(root, "origin", yaml_path);
  const int negate = root["negate"].IsDefined() ? Required<int>(root, "negate", yaml_path) : 0;
  const auto occupied_thresh = Required<double>(root, "occupied_thresh", yaml_path);
  const auto free_thresh = Required<double>(root, "free_thresh", yaml_path);
  const std::string mode =
      root["mode"].IsDefined() ? Required<std::string>(root, "mode", yaml_path) : "trinary";
  // Bounds far outside any floor plan: a number beyond them is a typo, not a building.
  if (!(resolution >= kMinResolutionM && resolution <= kMaxResolutionM))
    throw InputError(
        yaml_path, "resolution",
        "must be a number of metres per cell in [1e-4, 10], got " + YAML::Dump(root["resolution"]));
  if (origin.size() < 2 || origin.size() > 3 || !(std::abs(origin[0]) <= kMaxOriginM) ||
      !(std::abs(origin[1]) <= kMaxOriginM))
    throw InputError(yaml_path, "origin", "must be [x, y, yaw] with |x|, |y| <= 1e6 m");
  if (origin.size() == 3 && !(std::abs(origin[2]) <= 1e-9))
    throw InputError(yaml_path, "origin", "rotated maps (yaw != 0) are not supported");
  if (negate != 0 && negate != 1) throw InputError(yaml_path, "negate", "must be 0 or 1");
  if (!(free_thresh >= 0.0 && free_thresh <= 1.0))
    throw InputError(yaml_path, "free_thresh", "must lie in [0, 1]");
  if (!(occupied_thresh >= 0.0 && occupied_thresh <= 1.0))
    throw InputError(yaml_path, "occupied_thresh", "must lie in [0, 1]");
  if (!(free_thresh < occupied_thresh))
    throw InputError(yaml_path, "free_thresh", "must be below occupied_thresh");
  if (mode != "trinary" && mode != "scale" && mode != "raw")
    throw InputError(yaml_path, "mode", "must be trinary, scale or raw, not '" + mode + "'");

  fs::path image_path = image_name;
  if (image_path.is_relative()) image_path = fs::path(yaml_path).parent_path() / image_path;
  if (!fs::exists(image_path))
    throw InputError(yaml_path, "image", "image file not found: " + image_path.string());
  cv::Mat img;
  try {  // OpenCV throws on a header declaring more pixels than it allows
    img = cv::imread(image_path.string(), cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    throw InputError(image_path.string(), "", std::string("cannot decode image: ") + e.err);
  }
  if (img.empty())
    throw InputError(image_path.string(), "", "cannot decode image (PGM, PNG or BMP expected)");
  if (img.depth() != CV_8U) throw InputError(image_path.string(), "", "only 8-bit images are supported");
  if (static_cast<double>(img.cols) * img.rows > kMaxCells)
    throw InputError(image_path.string(), "", "more than 1e8 cells: not a floor plan o4a can handle");

  GridGeometry g;
  g.width = img.cols;
  g.height = img.rows;
  g.resolution = resolution;
  g.origin = {origin[0], origin[1]};
  std::vector<Cell> cells(static_cast<size_t>(g.width) * g.height, Cell::kUnknown);
  const int channels = img.channels();
  for (int row = 0; row < img.rows; ++row) {
    const std::uint8_t* px = img.ptr<std::uint8_t>(row);
    const int cy = g.height - 1 - row;  // image row 0 is the top of the map
    for (int cx = 0; cx < g.width; ++cx, px += channels) {
      // Colour images: the mean of the colour channels; alpha < 255 means unknown (map_server).
      int sum = 0;
      const int colour_channels = channels >= 3 ? 3 : 1;
      for (int k = 0; k < colour_channels; ++k) sum += px[k];
      const double value = static_cast<double>(sum) / colour_channels;
      const bool transparent = (channels == 4 || channels == 2) && px[channels - 1] < 255;
      Cell cell;
      if (mode == "raw") {
        // Raw values: 0 free, 100 occupied, anything else unknown.
        const int v = static_cast<int>(std::lround(value));
        const double p = v <= 100 ? v / 100.0 : -1.0;
        cell = p < 0                 ? Cell::kUnknown
               : p > occupied_thresh ? Cell::kOccupied
               : p < free_thresh     ? Cell::kFree
                                     : Cell::kUnknown;
      } else {
        double p = (255.0 - value) / 255.0;
        if (negate) p = 1.0 - p;
        cell = transparent           ? Cell::kUnknown
               : p > occupied_thresh ? Cell::kOccupied
               : p < free_thresh     ? Cell::kFree
                                     : Cell::kUnknown;  // scale mode: in-between is unknown
      }
      cells[g.Index(cx, cy)] = cell;
    }
  }
  const std::string name = fs::path(yaml_path).stem().string();
  return OccupancyMap(name, g, std::move(cells));
}

void SaveMapServerYaml(const OccupancyMap& map, const std::string& yaml_path) {
  const GridGeometry& g = map.geometry();
  cv::Mat img(g.height, g.width, CV_8U);
  for (int cy = 0; cy < g.height; ++cy)
    for (int cx = 0; cx < g.width; ++cx) {
      const Cell c = map.at(cx, cy);
      img.at<std::uint8_t>(g.height - 1 - cy, cx) = c == Cell::kFree ? 254 : c == Cell::kOccupied ? 0 : 205;
    }
  const fs::path yaml(yaml_path);
  const fs::path pgm = fs::path(yaml).replace_extension(".pgm");
  std::vector<std::uint8_t> encoded;
  if (!cv::imencode(".pgm", img, encoded)) throw IoError(pgm.string(), "", "cannot encode the map image");
  WriteFileAtomically(pgm.string(), std::string(encoded.begin(), encoded.end()));
  std::ostringstream out;
  out << "image: " << pgm.filename().string() << "\n"
      << "resolution: " << g.resolution << "\n"
      << "origin: [" << g.origin.x << ", " << g.origin.y << ", 0.0]\n"
      << "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\nmode: trinary\n";
  WriteFileAtomically(yaml_path, out.str());
}

std::string DefaultMapName(const std::string& maps_dir) {
  std::ifstream in(fs::path(maps_dir) / "DEFAULT");
  std::string name;
  if (!(in >> name))
    throw InputError((fs::path(maps_dir) / "DEFAULT").string(), "",
                     "missing: it names the default built-in map");
  return name;
}

std::vector<BuiltinMap> ListBuiltinMaps(const std::string& maps_dir) {
  std::vector<BuiltinMap> maps;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(maps_dir, ec))
    if (entry.path().extension() == ".yaml")
      maps.push_back({entry.path().stem().string(), entry.path().string()});
  if (ec || maps.empty()) throw InputError(maps_dir, "", "no built-in maps (*.yaml) found");
  const std::string def = DefaultMapName(maps_dir);
  std::sort(maps.begin(), maps.end(), [&](const BuiltinMap& a, const BuiltinMap& b) {
    if ((a.name == def) != (b.name == def)) return a.name == def;
    return a.name < b.name;
  });
  return maps;
}

OccupancyMap ResolveMap(const std::string& spec, const std::string& maps_dir) {
  if (spec.rfind("random:", 0) == 0 || spec == "random")
    return GenerateRandomFloorPlan(ParseRandomFloorPlanSpec(spec));
  if (spec.size() > 5 && (spec.substr(spec.size() - 5) == ".yaml" || spec.find('/') != std::string::npos))
    return LoadMapServerYaml(spec);
  const fs::path builtin = fs::path(maps_dir) / (spec + ".yaml");
  if (fs::exists(builtin)) return LoadMapServerYaml(builtin.string());
  std::string names;
  for (const auto& m : ListBuiltinMaps(maps_dir)) names += " " + m.name;
  throw InputError("--map", spec,
                   "unknown map; use a built-in name (" + names.substr(1) +
                       "), random:seed=S,area=A, or a map_server YAML path");
}

}  // namespace o4a::sim
