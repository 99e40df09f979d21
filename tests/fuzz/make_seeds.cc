// Writes the seed corpora of the fuzz targets: one folder per target under OUT, each seed a small
// well-formed input written by o4a's own writers (run_fuzz.sh calls this before fuzzing).
// Usage: o4a_fuzz_seeds OUT
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz_support.h"
#include "o4a/core/point_table.h"
#include "o4a/learn/bundle.h"
#include "o4a/sim/map_loader.h"
#include "valid_files.h"

namespace fs = std::filesystem;

namespace {

std::string Slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void Seed(const fs::path& dir, const std::string& name, const std::string& bytes) {
  fs::create_directories(dir);
  std::ofstream(dir / name, std::ios::binary) << bytes;
}

// The archive of fuzz_support.h: "@@ name" lines, each followed by its file.
std::string Archive(const std::vector<std::pair<std::string, std::string>>& files) {
  std::string out;
  for (const auto& [name, contents] : files) out += "@@ " + name + "\n" + contents + "\n";
  return out;
}

// A 24 x 16 room with a pillar, as map_server YAML + PGM.
std::pair<std::string, std::string> SmallMap(const fs::path& scratch) {
  using o4a::sim::Cell;
  o4a::GridGeometry g;
  g.width = 24;
  g.height = 16;
  g.resolution = 0.1;
  std::vector<Cell> cells(static_cast<std::size_t>(g.width) * g.height, Cell::kFree);
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) {
      const bool wall = x == 0 || y == 0 || x == g.width - 1 || y == g.height - 1;
      const bool pillar = x >= 10 && x < 14 && y >= 6 && y < 10;
      if (wall || pillar) cells[g.Index(x, y)] = Cell::kOccupied;
    }
  const fs::path yaml = scratch / "map.yaml";
  o4a::sim::SaveMapServerYaml(o4a::sim::OccupancyMap("room", g, std::move(cells)), yaml.string());
  return {Slurp(yaml), Slurp(scratch / "map.pgm")};
}

std::string Encode(const cv::Mat& image, const std::string& ext) {
  std::vector<std::uint8_t> bytes;
  cv::imencode(ext, image, bytes);
  return {bytes.begin(), bytes.end()};
}

void MapSeeds(const fs::path& out, const fs::path& scratch) {
  const auto [yaml, pgm] = SmallMap(scratch);
  const cv::Mat image = cv::imread((scratch / "map.pgm").string(), cv::IMREAD_UNCHANGED);
  Seed(out, "pgm", Archive({{"map.yaml", yaml}, {"map.pgm", pgm}}));
  std::string png_yaml = yaml;
  png_yaml.replace(png_yaml.find("map.pgm"), 7, "map.png");
  Seed(out, "png_scale",
       Archive({{"map.yaml", png_yaml + "mode: scale\n"}, {"map.png", Encode(image, ".png")}}));
  cv::Mat rgba;
  cv::cvtColor(image, rgba, cv::COLOR_GRAY2BGRA);
  Seed(out, "png_rgba_negate",
       Archive({{"map.yaml",
                 "image: m.png\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 1\n"
                 "occupied_thresh: 0.65\nfree_thresh: 0.196\n"},
                {"m.png", Encode(rgba, ".png")}}));
  Seed(out, "bmp_raw",
       Archive({{"map.yaml",
                 "image: m.bmp\nresolution: 0.1\norigin: [1.5, -2, 0]\noccupied_thresh: 0.65\n"
                 "free_thresh: 0.196\nmode: raw\n"},
                {"m.bmp", Encode(image, ".bmp")}}));
}

std::string Byte(char b) { return std::string(1, b); }

void H5Seeds(const fs::path& out, void (*write)(const std::string&), const fs::path& scratch,
             const std::string& prefix = "") {
  const fs::path file = scratch / "valid.h5";
  write(file.string());
  Seed(out, "edits", prefix + Byte(1));  // the valid file as it is
  // Its bytes, for byte-level mutation, unless they are too many to mutate quickly (the dataset's
  // chunks are preallocated: 250 kB for 12 frames).
  const std::string bytes = Slurp(file);
  if (bytes.size() <= 64 * 1024) Seed(out, "file", prefix + Byte(0) + bytes);
  fs::remove(file);
}

void PointSeeds(const fs::path& out, const fs::path& scratch) {
  o4a::PointTable t;
  t.rows = 4;
  t.cols = 2;
  t.values = {0, 0, 1.5, 0, 1, -1e-3, 0, 2e5};
  o4a::WritePointTableCsv(t, (scratch / "p.csv").string());
  o4a::WritePointTableNpy(t, (scratch / "p.npy").string());
  Seed(out, "csv", Byte(0) + Slurp(scratch / "p.csv"));
  Seed(out, "npy", Byte(1) + Slurp(scratch / "p.npy"));
  H5Seeds(out, o4a::fuzz::WriteValidPointsH5, scratch, Byte(2));
}

void ConfigSeeds(const fs::path& out, const fs::path& source) {
  const std::string demo = Slurp(source / "configs/demo.yaml");
  Seed(out, "tiny", Archive({{"config.yaml", Slurp(source / "configs/tiny.yaml")}}));
  Seed(out, "base",
       Archive({{"config.yaml", "base: base.yaml\nsim:\n  image_width: 48\ntrain:\n  seed: 3\n"},
                {"base.yaml", demo},
                {"set", "sim.image_height=48\ngraph.candidates=exhaustive\n"}}));
}

void BundleSeeds(const fs::path& out, const fs::path& scratch, const fs::path& source) {
  const fs::path dir = scratch / "bundle";
  o4a::learn::BundleInfo info;
  info.environments = {"apartment", "house"};
  info.has_local = true;
  info.has_fk = true;
  info.geodesic_envs = {"apartment"};
  info.step_distance = 1.25;
  info.config_yaml = Slurp(source / "configs/tiny.yaml");
  o4a::learn::WriteBundleInfo(dir.string(), info);
  Seed(out, "bundle",
       Archive({{"bundle.yaml", Slurp(dir / "bundle.yaml")},
                {"backbone.pt", ""},
                {"ik.pt", ""},
                {"fk.pt", ""},
                {"geodesic/apartment.pt", ""}}));
}

void One4AllSeeds(const fs::path& out) {
  cv::Mat views(4, 8, CV_8UC3, cv::Scalar(10, 200, 30));  // front | back, 4 x 4 each
  const std::string png = Encode(views, ".png");
  std::vector<std::pair<std::string, std::string>> files;
  for (int traj = 0; traj < 2; ++traj)
    for (int t = 0; t < 3; ++t) {
      const std::string dir = "traj_" + std::to_string(traj) + "/";
      std::ostringstream meta;
      meta << R"({"pose": {"x": )" << 0.25 * t << R"(, "y": 0.0, "z": 0.0, "orientation.w": 1.0,)"
           << R"( "orientation.x": 0.0, "orientation.y": 0.0, "orientation.z": 0.0}, "actions": {"a": 1}})";
      files.push_back({dir + "images/" + std::to_string(t) + ".png", png});
      files.push_back({dir + "meta/" + std::to_string(t) + ".json", meta.str()});
    }
  Seed(out, "two_trajectories", Archive(files));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: o4a_fuzz_seeds OUT\n";
    return 2;
  }
  const fs::path out = argv[1], source = o4a::fuzz::SourceDir();
  const fs::path scratch = out / ".scratch";
  fs::create_directories(scratch);
  MapSeeds(out / "map_yaml_fuzz", scratch);
  H5Seeds(out / "dataset_fuzz", o4a::fuzz::WriteValidDataset, scratch);
  H5Seeds(out / "embeddings_fuzz", o4a::fuzz::WriteValidEmbeddings, scratch);
  H5Seeds(out / "graph_h5_fuzz", o4a::fuzz::WriteValidGraphH5, scratch);
  o4a::fuzz::WriteValidGraphML((scratch / "g.graphml").string());
  Seed(out / "graphml_fuzz", "o4a", Slurp(scratch / "g.graphml"));
  Seed(out / "graphml_fuzz", "networkx_undirected",
       "<?xml version='1.0' encoding='utf-8'?>\n<graphml xmlns=\"http://graphml.graphdrawing.org/xmlns\">"
       "<key id=\"d0\" for=\"edge\" attr.name=\"weight\" attr.type=\"double\"/>"
       "<graph edgedefault=\"undirected\"><node id=\"a\"/><node id=\"b\"/><node id=\"c\"/>"
       "<edge source=\"a\" target=\"b\"><data key=\"d0\">0.5</data></edge><edge source=\"b\" target=\"c\"/>"
       "</graph></graphml>\n");
  PointSeeds(out / "point_table_fuzz", scratch);
  ConfigSeeds(out / "config_fuzz", source);
  BundleSeeds(out / "bundle_fuzz", scratch, source);
  One4AllSeeds(out / "one4all_import_fuzz");
  fs::remove_all(scratch);
  return 0;
}
