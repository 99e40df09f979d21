#include "o4a/core/dataset.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>

#include "o4a/core/errors.h"
#include "test_util.h"

namespace o4a {
namespace {

EnvironmentInfo Info(const std::string& name, int w, int h) {
  EnvironmentInfo info;
  info.name = name;
  info.map_spec = "test:" + name;
  info.image_width = w;
  info.image_height = h;
  info.seed = 5;
  return info;
}

TrajectoryRecord MakeTrajectory(int n, int w, int h, int salt) {
  TrajectoryRecord t;
  for (int i = 0; i < n; ++i) {
    Image f(w, h), b(w, h);
    for (size_t k = 0; k < f.rgb.size(); ++k) {
      f.rgb[k] = static_cast<std::uint8_t>((k * 7 + i + salt) % 251);
      b.rgb[k] = static_cast<std::uint8_t>((k * 3 + 2 * i + salt) % 241);
    }
    t.front.push_back(f);
    t.back.push_back(b);
    t.actions.push_back(i + 1 < n ? static_cast<std::int8_t>(1 + i % 3) : kNoAction);
    t.poses.push_back({0.25 * i, -0.5 * salt, 0.1 * i});
  }
  return t;
}

std::string WriteSample(const std::string& dir) {
  const std::string path = dir + "/data.h5";
  DatasetWriter w(path, "sim:\n  image_width: 8\n");
  w.BeginEnvironment(Info("alpha", 8, 6));
  w.Append(MakeTrajectory(5, 8, 6, 1));
  w.Append(MakeTrajectory(3, 8, 6, 2));
  w.EndEnvironment();
  w.BeginEnvironment(Info("beta", 8, 6));
  w.Append(MakeTrajectory(4, 8, 6, 3));
  w.EndEnvironment();
  w.Finish();
  return path;
}

TEST(Dataset, RoundTripKeepsEveryArrayAndAttribute) {
  const std::string path = WriteSample(test::TempDir());
  const DatasetReader r = DatasetReader::Open(path);
  ASSERT_EQ(r.environments().size(), 2u);
  EXPECT_EQ(r.environments()[0].name, "alpha");
  EXPECT_EQ(r.environments()[1].name, "beta");
  EXPECT_EQ(r.NumFrames(0), 8);
  EXPECT_EQ(r.TotalFrames(), 12);
  EXPECT_EQ(r.GlobalOffset(1), 8);
  EXPECT_EQ(r.environments()[0].seed, 5);
  EXPECT_DOUBLE_EQ(r.environments()[0].forward_step_m, 0.25);
  EXPECT_NE(r.config_yaml().find("image_width"), std::string::npos);
  const auto spans = r.Trajectories(0);
  ASSERT_EQ(spans.size(), 2u);
  EXPECT_EQ(spans[1].begin, 5);
  EXPECT_EQ(spans[1].length, 3);
  const auto actions = r.Actions(0);
  EXPECT_EQ(actions[4], kNoAction);
  EXPECT_EQ(actions[0], 1);
  const auto expect = MakeTrajectory(3, 8, 6, 2);
  EXPECT_EQ(r.ReadImage(0, 6, false).rgb, expect.front[1].rgb);
  EXPECT_EQ(r.ReadImage(0, 6, true).rgb, expect.back[1].rgb);
  const auto poses = r.GroundTruthPoses(1);
  EXPECT_DOUBLE_EQ(poses[3].x, 0.75);
  EXPECT_DOUBLE_EQ(poses[3].y, -1.5);
}

TEST(Dataset, UnfinishedWriterLeavesNoFile) {
  const std::string dir = test::TempDir();
  {
    DatasetWriter w(dir + "/data.h5", "");
    w.BeginEnvironment(Info("alpha", 8, 6));
    w.Append(MakeTrajectory(5, 8, 6, 1));
    // Destroyed without Finish(), as after a crash or an exception.
  }
  EXPECT_FALSE(std::filesystem::exists(dir + "/data.h5"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/data.h5.partial"));
}

TEST(Dataset, TruncatedFileIsAnInputError) {
  const std::string dir = test::TempDir();
  const std::string path = WriteSample(dir);
  const auto size = std::filesystem::file_size(path);
  std::filesystem::resize_file(path, size / 2);
  EXPECT_THROW(DatasetReader::Open(path), InputError);
  std::ofstream(dir + "/text.h5") << "not hdf5 at all";
  EXPECT_THROW(DatasetReader::Open(dir + "/text.h5"), InputError);
  EXPECT_THROW(DatasetReader::Open(dir + "/absent.h5"), InputError);
}

TEST(Dataset, WrongVersionAndShapesAreRejected) {
  const std::string dir = test::TempDir();
  {
    const std::string path = WriteSample(dir);
    H5File f = H5File::Create(dir + "/v2.h5");
    f.WriteAttribute("/", "format", std::string(kDatasetFormat));
    f.WriteAttribute("/", "format_version", std::int64_t{2});
    f.Close();
    try {
      DatasetReader::Open(dir + "/v2.h5");
      FAIL();
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("version"), std::string::npos);
    }
  }
  {
    // An environment whose action array is one short.
    H5File f = H5File::Create(dir + "/shape.h5");
    f.WriteAttribute("/", "format", std::string(kDatasetFormat));
    f.WriteAttribute("/", "format_version", kDatasetFormatVersion);
    f.CreateGroup("/envs/e");
    for (auto [k, v] : {std::pair{"image_width", 4}, {"image_height", 4}, {"seed", 0}})
      f.WriteAttribute("/envs/e", k, std::int64_t{v});
    for (auto k : {"hfov_deg", "forward_step_m", "rotate_step_deg", "agent_radius_m"})
      f.WriteAttribute("/envs/e", k, 1.0);
    f.WriteAttribute("/envs/e", "map", std::string("m"));
    std::vector<std::uint8_t> img(2 * 4 * 4 * 3);
    f.Write<std::uint8_t>("/envs/e/front", {2, 4, 4, 3}, img);
    f.Write<std::uint8_t>("/envs/e/back", {2, 4, 4, 3}, img);
    f.Write<std::int8_t>("/envs/e/action", {1}, std::vector<std::int8_t>{1});
    f.Close();
    try {
      DatasetReader::Open(dir + "/shape.h5");
      FAIL();
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), "/envs/e/action");
    }
  }
}

// Trajectory lengths whose sum overflows int64, an image width beyond int and a NaN field of view
// are refused (found reviewing DatasetReader::Open while fuzzing it).
TEST(Dataset, OverflowingLengthsAndOutOfRangeAttributesAreRejected) {
  const std::string dir = test::TempDir();
  auto write = [&](const std::string& name, std::vector<std::int64_t> starts,
                   std::vector<std::int64_t> lengths, std::int64_t width, double hfov) {
    H5File f = H5File::Create(dir + "/" + name);
    f.WriteAttribute("/", "format", std::string(kDatasetFormat));
    f.WriteAttribute("/", "format_version", kDatasetFormatVersion);
    f.CreateGroup("/envs/e");
    f.WriteAttribute("/envs/e", "image_width", width);
    f.WriteAttribute("/envs/e", "image_height", std::int64_t{4});
    f.WriteAttribute("/envs/e", "seed", std::int64_t{0});
    f.WriteAttribute("/envs/e", "hfov_deg", hfov);
    for (auto k : {"forward_step_m", "rotate_step_deg", "agent_radius_m"})
      f.WriteAttribute("/envs/e", k, 0.5);
    f.WriteAttribute("/envs/e", "map", std::string("m"));
    std::vector<std::uint8_t> img(2 * 4 * 4 * 3);
    f.Write<std::uint8_t>("/envs/e/front", {2, 4, 4, 3}, img);
    f.Write<std::uint8_t>("/envs/e/back", {2, 4, 4, 3}, img);
    f.Write<std::int8_t>("/envs/e/action", {2}, std::vector<std::int8_t>{1, -1});
    f.Write<double>("/envs/e/gt/pose", {2, 3}, std::vector<double>(6, 0.0));
    f.Write<std::int64_t>("/envs/e/traj_start", {static_cast<std::int64_t>(starts.size())}, starts);
    f.Write<std::int64_t>("/envs/e/traj_length", {static_cast<std::int64_t>(lengths.size())}, lengths);
    f.Close();
    return dir + "/" + name;
  };
  auto field = [](const std::string& path) {
    try {
      DatasetReader::Open(path);
    } catch (const InputError& e) {
      return e.field();
    }
    return std::string("no error");
  };
  const std::int64_t big = std::numeric_limits<std::int64_t>::max();  // 1 + big overflows
  EXPECT_EQ(field(write("ok.h5", {0}, {2}, 4, 90.0)), "no error");
  EXPECT_EQ(field(write("overflow.h5", {0, 1}, {1, big}, 4, 90.0)), "/envs/e/traj_start");
  EXPECT_EQ(field(write("wide.h5", {0}, {2}, (std::int64_t{1} << 32) + 4, 90.0)), "/envs/e@image_width");
  EXPECT_EQ(field(write("nan.h5", {0}, {2}, 4, std::nan(""))), "/envs/e@hfov_deg");
}

// Fletcher-32 on every chunked dataset: one flipped byte in image, action or pose data is an
// InputError naming the dataset; a file written before the checksums (no filter) still reads.
// Bytes HDF5 stored for the images, actions and poses — each chunk's data and its Fletcher-32 checksum,
// every byte of a chunk up to 512 bytes, 512 spread over a larger one (the poses' chunk is 96 kB, most
// of it room for rows to come) and its last 4 — flipped in turn, in place: every flip is reported,
// naming the array.
TEST(Dataset, FlippedBytesOfTheImagesActionsAndPosesAreReported) {
  const std::string dir = test::TempDir();
  const std::string path = WriteSample(dir);
  const std::string listing = dir + "/chunks.txt";
  // Where HDF5 put each chunk (h5py reads the chunk index, which is metadata).
  const std::string cmd =
      "/usr/bin/python3 -c \"import h5py\nf = h5py.File('" + path + "', 'r')\n" +
      "for n in ['front', 'back', 'action', 'gt/pose']:\n" +
      "  d = f['envs/alpha/' + n]\n  assert d.fletcher32\n" + "  for i in range(d.id.get_num_chunks()):\n" +
      "    c = d.id.get_chunk_info(i)\n    print(n, c.byte_offset, c.size)\n\" > " + listing;
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream chunks(listing);
  test::BytePatcher file(path);
  std::string name;
  std::int64_t offset = 0, size = 0, flips = 0;
  std::map<std::string, std::int64_t> flipped;
  while (chunks >> name >> offset >> size) {
    std::vector<std::int64_t> positions;
    for (std::int64_t k = 0; k < std::min<std::int64_t>(size, 512); ++k)
      positions.push_back(offset + (size <= 512 ? k : k * size / 512));
    for (std::int64_t k = std::max<std::int64_t>(size - 4, 0); k < size; ++k) positions.push_back(offset + k);
    for (const std::int64_t at : positions) {
      const auto flip = [&] { file.Put(at, static_cast<char>(file.Get(at) ^ 0x10)); };
      flip();
      try {
        const DatasetReader r = DatasetReader::Open(path);
        std::vector<std::uint8_t> front(8 * 6 * 3 * 8), back(front.size());
        if (name == "front") r.ReadFrames(0, 0, 8, front.data(), nullptr);
        if (name == "back") r.ReadFrames(0, 0, 8, nullptr, back.data());
        if (name == "action") r.Actions(0);
        if (name == "gt/pose") r.GroundTruthPoses(0);
        ADD_FAILURE() << "byte " << at << " of " << name << " flipped passed unnoticed";
      } catch (const InputError& e) {
        EXPECT_NE(e.field().find("/envs/alpha/" + name), std::string::npos) << e.what();
      }
      flip();  // back
      ++flips;
      ++flipped[name];
    }
  }
  EXPECT_EQ(flipped.size(), 4u);
  EXPECT_GT(flips, 1500);
  const std::string old = dir + "/unfiltered.h5";
  std::filesystem::copy_file(path, old);
  const std::string rewrite = "/usr/bin/python3 -c \"import h5py; f = h5py.File('" + old +
                              "', 'r+'); g = f['envs/alpha']; a = g['action'][()]; del g['action']; "
                              "g.create_dataset('action', data=a)\"";
  ASSERT_EQ(std::system(rewrite.c_str()), 0) << rewrite;
  EXPECT_EQ(DatasetReader::Open(old).Actions(0), DatasetReader::Open(path).Actions(0));
}

TEST(Dataset, ReadableWithH5py) {
  const std::string path = WriteSample(test::TempDir());
  const std::string script = std::string(O4A_SOURCE_DIR) + "/tests/core/read_dataset_h5py.py";
  const std::string cmd = "/usr/bin/python3 " + script + " " + path;
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
}

}  // namespace
}  // namespace o4a
