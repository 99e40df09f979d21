#include "o4a/sim/map_loader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "o4a/core/errors.h"
#include "test_util.h"

namespace o4a::sim {
namespace {

const std::string kMaps = std::string(O4A_SOURCE_DIR) + "/maps";

std::string WriteMap(const std::string& dir, const cv::Mat& img, const std::string& yaml_extra,
                     const std::string& name = "m") {
  cv::imwrite(dir + "/" + name + ".pgm", img);
  std::ofstream(dir + "/" + name + ".yaml")
      << "image: " << name << ".pgm\nresolution: 0.05\norigin: [0.0, 0.0, 0.0]\n"
      << yaml_extra;
  return dir + "/" + name + ".yaml";
}

const char* kThresholds = "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";

// A 4 m × 3 m room: free 254 inside a black border, grey unknown outside it.
cv::Mat RoomImage() {
  cv::Mat img(70, 90, CV_8U, cv::Scalar(205));
  img(cv::Rect(3, 3, 84, 64)).setTo(0);
  img(cv::Rect(5, 5, 80, 60)).setTo(254);
  return img;
}

TEST(MapLoader, ReadsTrinaryMapWithRowsFlipped) {
  const std::string dir = test::TempDir();
  cv::Mat img = RoomImage();
  img(cv::Rect(40, 5, 2, 2)).setTo(0);  // an obstacle near the image top = high y
  const OccupancyMap map = LoadMapServerYaml(WriteMap(dir, img, kThresholds));
  EXPECT_EQ(map.geometry().width, 90);
  EXPECT_EQ(map.geometry().height, 70);
  EXPECT_EQ(map.at(10, 10), Cell::kFree);
  EXPECT_EQ(map.at(0, 0), Cell::kUnknown);
  EXPECT_EQ(map.at(3, 3), Cell::kOccupied);
  EXPECT_EQ(map.at(40, 70 - 1 - 5), Cell::kOccupied);
  EXPECT_NEAR(map.FreeArea(), 80 * 60 * 0.0025 - 4 * 0.0025, 1e-9);
}

TEST(MapLoader, NegateAndRawModes) {
  const std::string dir = test::TempDir();
  cv::Mat inverted = 255 - RoomImage();
  const OccupancyMap neg = LoadMapServerYaml(
      WriteMap(dir, inverted, "negate: 1\noccupied_thresh: 0.65\nfree_thresh: 0.196\n", "neg"));
  EXPECT_EQ(neg.at(10, 10), Cell::kFree);
  EXPECT_EQ(neg.at(3, 3), Cell::kOccupied);
  cv::Mat raw(10, 10, CV_8U, cv::Scalar(0));
  raw(cv::Rect(0, 0, 10, 2)).setTo(100);
  raw(cv::Rect(0, 2, 10, 1)).setTo(255);
  const OccupancyMap r =
      LoadMapServerYaml(WriteMap(dir, raw, std::string(kThresholds) + "mode: raw\n", "raw"));
  EXPECT_EQ(r.at(5, 0), Cell::kFree);
  EXPECT_EQ(r.at(5, 9), Cell::kOccupied);
  EXPECT_EQ(r.at(5, 7), Cell::kUnknown);
}

TEST(MapLoader, ErrorsNameFileAndField) {
  const std::string dir = test::TempDir();
  auto expect_field = [&](const std::string& yaml_extra, const std::string& field, bool write_image = true) {
    const std::string path = write_image ? WriteMap(dir, RoomImage(), yaml_extra) : dir + "/m.yaml";
    try {
      LoadMapServerYaml(path);
      ADD_FAILURE() << "expected InputError for field " << field;
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), field) << e.what();
      EXPECT_NE(std::string(e.what()).find("m.yaml"), std::string::npos) << e.what();
    }
  };
  expect_field("negate: 0\noccupied_thresh: 0.3\nfree_thresh: 0.5\n", "free_thresh");
  expect_field("negate: 0\noccupied_thresh: 1.5\nfree_thresh: 0.1\n", "occupied_thresh");
  expect_field("negate: 0\nfree_thresh: 0.1\n", "occupied_thresh");
  expect_field(std::string(kThresholds) + "mode: fancy\n", "mode");
  expect_field("negate: 2\noccupied_thresh: 0.65\nfree_thresh: 0.196\n", "negate");
  expect_field("negat: 1\noccupied_thresh: 0.65\nfree_thresh: 0.196\n",
               "negat");  // a typo is not the default
  // Missing image file.
  std::ofstream(dir + "/m.yaml") << "image: nowhere.pgm\nresolution: 0.05\norigin: [0,0,0]\n" << kThresholds;
  expect_field("", "image", false);
  // Malformed YAML.
  std::ofstream(dir + "/m.yaml") << "image: [unclosed\n";
  expect_field("", "", false);
  std::ofstream(dir + "/m.yaml") << "image: m.pgm\nresolution: -1\norigin: [0,0,0]\n" << kThresholds;
  expect_field("", "resolution", false);
}

TEST(MapLoader, EmptyFreeSpaceIsAnInputError) {
  const std::string dir = test::TempDir();
  const OccupancyMap map =
      LoadMapServerYaml(WriteMap(dir, cv::Mat(40, 40, CV_8U, cv::Scalar(0)), kThresholds));
  NavigableReport report;
  try {
    ComputeNavigableSpace(map, 0.18, "m.yaml", &report);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "free space");
  }
}

TEST(MapLoader, NoisyMapKeepsLargestRegionAndSpeckle) {
  const std::string dir = test::TempDir();
  cv::Mat img(120, 200, CV_8U, cv::Scalar(205));                       // grey unknown background
  img(cv::Rect(5, 5, 120, 110)).setTo(254);                            // big room 6 m × 5.5 m
  img(cv::Rect(140, 20, 40, 40)).setTo(254);                           // a separate 2 m × 2 m room
  img.at<std::uint8_t>(60, 60) = 0;                                    // furniture speckle
  for (int k = 0; k < 30; ++k) img.at<std::uint8_t>(3, 10 + k) = 254;  // a laser fan into unknown
  img(cv::Rect(4, 5, 1, 110)).setTo(120);                              // anti-aliased wall edge (grey)
  const OccupancyMap map = LoadMapServerYaml(WriteMap(dir, img, kThresholds));
  NavigableReport report;
  const NavigableSpace space = ComputeNavigableSpace(map, 0.18, "m.yaml", &report);
  EXPECT_EQ(report.regions, 2);
  EXPECT_NEAR(report.dropped_area_m2, std::pow(2.0 - 2 * 0.2, 2), 0.5);
  EXPECT_GT(report.navigable_area_m2, 25.0);
  // The speckle stays an obstacle: the agent's disc cannot sit on it.
  EXPECT_FALSE(space.IsNavigable(60, 120 - 1 - 60));
  EXPECT_TRUE(space.IsNavigable(60, 120 - 1 - 70));
  // The small room is not navigable, the laser fan is too narrow to be.
  EXPECT_FALSE(space.IsNavigable(160, 120 - 1 - 40));
  EXPECT_FALSE(space.IsNavigable(20, 120 - 1 - 3));
}

TEST(BuiltinMaps, FiveDifferentPlansWithinTheAreaBudget) {
  const auto maps = ListBuiltinMaps(kMaps);
  ASSERT_GE(maps.size(), 5u);
  EXPECT_EQ(maps.front().name, DefaultMapName(kMaps));
  int with_holes = 0;
  for (const auto& m : maps) {
    const OccupancyMap map = LoadMapServerYaml(m.yaml_path);
    NavigableReport report;
    ComputeNavigableSpace(map, 0.18, m.yaml_path, &report);
    EXPECT_GE(report.free_area_m2, 60.0) << m.name;
    EXPECT_LE(report.free_area_m2, 150.0) << m.name;
    EXPECT_EQ(report.regions, 1) << m.name;
    with_holes += report.holes > 0;
  }
  EXPECT_GE(with_holes, 3);
}

TEST(BuiltinMaps, ResolveAcceptsNamesRandomAndPaths) {
  EXPECT_EQ(ResolveMap("apartment", kMaps).name(), "apartment");
  EXPECT_EQ(ResolveMap(kMaps + "/house.yaml", kMaps).name(), "house");
  EXPECT_EQ(ResolveMap("random:seed=3,area=80", kMaps).name(), "random_s3_a80");
  EXPECT_THROW(ResolveMap("atlantis", kMaps), InputError);
}

TEST(BuiltinMaps, ExportRoundTrips) {
  const std::string dir = test::TempDir();
  const OccupancyMap a = ResolveMap("random:seed=5,area=60", kMaps);
  SaveMapServerYaml(a, dir + "/r.yaml");
  const OccupancyMap b = LoadMapServerYaml(dir + "/r.yaml");
  EXPECT_EQ(a.cells(), b.cells());
  EXPECT_NEAR(a.geometry().origin.x, b.geometry().origin.x, 1e-9);
}

// A folder where the map YAML belongs: yaml-cpp let a std::ios_failure escape (tests/fuzz/map_yaml_fuzz).
TEST(MapLoader, AFolderNamedLikeTheYamlIsAnInputError) {
  const std::string dir = test::TempDir();
  std::filesystem::create_directories(dir + "/map.yaml");
  EXPECT_THROW(LoadMapServerYaml(dir + "/map.yaml"), InputError);
}

}  // namespace
}  // namespace o4a::sim
