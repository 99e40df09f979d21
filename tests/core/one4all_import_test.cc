#include "o4a/core/one4all_import.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "o4a/core/dataset.h"
#include "o4a/core/errors.h"
#include "test_util.h"

namespace o4a {
namespace {

namespace fs = std::filesystem;

// Writes traj_<k> with `n` frames: front half red-ish, back half blue-ish (BGR on disk).
void WriteTrajectory(const fs::path& env, int k, int n, int width) {
  const fs::path traj = env / ("traj_" + std::to_string(k));
  fs::create_directories(traj / "images");
  fs::create_directories(traj / "meta");
  for (int t = 0; t < n; ++t) {
    cv::Mat img(6, width, CV_8UC3);
    for (int u = 0; u < width; ++u)
      img.col(u).setTo(u < width / 2 ? cv::Scalar(0, 0, 200 + t) : cv::Scalar(100 + t, 0, 0));
    cv::imwrite((traj / "images" / (std::to_string(t) + ".png")).string(), img);
    const double yaw = 0.3 * t;
    nlohmann::json meta = {{"pose",
                            {{"x", 1.0 + t},
                             {"y", 2.0},
                             {"z", 0.0},
                             {"orientation.w", std::cos(yaw / 2)},
                             {"orientation.x", 0.0},
                             {"orientation.y", 0.0},
                             {"orientation.z", std::sin(yaw / 2)}}},
                           {"actions", {{"0", t % 4}}},
                           {"reward", 0}};
    std::ofstream(traj / "meta" / (std::to_string(t) + ".json")) << meta.dump();
  }
}

TEST(One4AllImport, ConvertsLayoutPosesAndActions) {
  const fs::path root = test::TempDir();
  WriteTrajectory(root / "data" / "envA", 0, 4, 16);
  WriteTrajectory(root / "data" / "envA", 1, 3, 16);
  WriteTrajectory(root / "data" / "envB", 0, 2, 16);
  const std::string out = (root / "imported.h5").string();
  const ImportSummary s = ImportOne4AllDirectory((root / "data").string(), out, nullptr);
  EXPECT_EQ(s.environments, 2);
  EXPECT_EQ(s.trajectories, 3);
  EXPECT_EQ(s.frames, 9);
  const DatasetReader r = DatasetReader::Open(out);
  ASSERT_EQ(r.environments().size(), 2u);
  EXPECT_EQ(r.environments()[0].name, "envA");
  EXPECT_EQ(r.environments()[0].image_width, 8);
  const auto actions = r.Actions(0);
  EXPECT_EQ(std::vector<std::int8_t>(actions.begin(), actions.end()),
            (std::vector<std::int8_t>{0, 1, 2, kNoAction, 0, 1, kNoAction}));
  const auto poses = r.GroundTruthPoses(0);
  EXPECT_NEAR(poses[2].x, 3.0, 1e-12);
  EXPECT_NEAR(poses[2].theta, 0.6, 1e-9);
  const Image front = r.ReadImage(0, 1, false), back = r.ReadImage(0, 1, true);
  EXPECT_EQ(front.pixel(0, 0)[0], 201);  // red channel of the front half (RGB in the file)
  EXPECT_EQ(back.pixel(0, 0)[2], 101);   // blue channel of the back half
}

TEST(One4AllImport, SingleEnvironmentFolder) {
  const fs::path root = test::TempDir();
  WriteTrajectory(root / "scene", 0, 3, 16);
  const ImportSummary s =
      ImportOne4AllDirectory((root / "scene").string(), (root / "o.h5").string(), nullptr);
  EXPECT_EQ(s.environments, 1);
  EXPECT_EQ(DatasetReader::Open((root / "o.h5").string()).environments()[0].name, "scene");
}

TEST(One4AllImport, BadInputsNameTheFile) {
  const fs::path root = test::TempDir();
  EXPECT_THROW(ImportOne4AllDirectory((root / "none").string(), (root / "o.h5").string(), nullptr),
               InputError);
  WriteTrajectory(root / "odd", 0, 2, 15);
  EXPECT_THROW(ImportOne4AllDirectory((root / "odd").string(), (root / "o.h5").string(), nullptr),
               InputError);
  WriteTrajectory(root / "nometa", 0, 2, 16);
  fs::remove(root / "nometa" / "traj_0" / "meta" / "1.json");
  try {
    ImportOne4AllDirectory((root / "nometa").string(), (root / "o.h5").string(), nullptr);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("1.json"), std::string::npos);
  }
  EXPECT_FALSE(fs::exists(root / "o.h5"));
}

// A folder named like a meta file had let a std::ios_failure escape from the stream
// (tests/fuzz/one4all_import_fuzz).
TEST(One4AllImport, AFolderWhereAMetaFileBelongsIsAnInputError) {
  const fs::path root = test::TempDir();
  WriteTrajectory(root / "env", 0, 2, 16);
  fs::remove(root / "env" / "traj_0" / "meta" / "1.json");
  fs::create_directory(root / "env" / "traj_0" / "meta" / "1.json");
  try {
    ImportOne4AllDirectory((root / "env").string(), (root / "o.h5").string(), nullptr);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("1.json"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(root / "o.h5"));
}

// traj_<k>/ folders without images had been imported into a dataset with no environments, which
// DatasetReader then refused (tests/fuzz/one4all_import_fuzz).
TEST(One4AllImport, TrajectoriesWithoutImagesAreAnInputErrorNotAnEmptyDataset) {
  const fs::path root = test::TempDir();
  fs::create_directories(root / "env" / "traj_0" / "images");
  fs::create_directories(root / "env" / "traj_1" / "meta");
  try {
    ImportOne4AllDirectory((root / "env").string(), (root / "o.h5").string(), nullptr);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no frames"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(root / "o.h5"));
}

// A folder or image number beyond long let std::out_of_range escape from std::stol (found reviewing
// one4all_import.cc for tests/fuzz/one4all_import_fuzz, which then reproduced it).
TEST(One4AllImport, ANumberTooLargeInANameIsAnInputError) {
  const fs::path root = test::TempDir();
  WriteTrajectory(root / "env", 0, 2, 16);
  fs::create_directories(root / "env" / "traj_99999999999999999999" / "images");
  EXPECT_THROW(ImportOne4AllDirectory((root / "env").string(), (root / "o.h5").string(), nullptr),
               InputError);
  fs::remove_all(root / "env" / "traj_99999999999999999999");
  std::ofstream(root / "env" / "traj_0" / "images" / "123456789012345678901234.png") << "x";
  EXPECT_THROW(ImportOne4AllDirectory((root / "env").string(), (root / "o.h5").string(), nullptr),
               InputError);
}

}  // namespace
}  // namespace o4a
