#include "o4a/core/environment_slice.h"

#include <gtest/gtest.h>

#include "o4a/core/errors.h"
#include "test_util.h"

namespace o4a {
namespace {

// Two environments: "a" with nodes 0-2, "b" with nodes 3-6; embeddings of dim 2 whose first
// value is the node's number.
Embeddings TwoEnvironments() {
  Embeddings e;
  e.num = 7;
  e.dim = 2;
  for (int i = 0; i < 7; ++i) e.values.insert(e.values.end(), {static_cast<float>(i), -1.0f});
  e.env_names = {"a", "b"};
  e.env_offsets = {0, 3, 7};
  return e;
}

TEST(EnvironmentSlice, RangesFollowTheOffsets) {
  const Embeddings e = TwoEnvironments();
  const NodeRange a = EnvironmentRange(e, std::size_t{0});
  EXPECT_EQ(a.begin, 0);
  EXPECT_EQ(a.end, 3);
  const NodeRange b = EnvironmentRange(e, "b", "emb.h5");
  EXPECT_EQ(b.begin, 3);
  EXPECT_EQ(b.end, 7);
  EXPECT_EQ(b.size(), 4);
  EXPECT_TRUE(b.Contains(3));
  EXPECT_TRUE(b.Contains(6));
  EXPECT_FALSE(b.Contains(7));
  EXPECT_FALSE(b.Contains(2));
}

TEST(EnvironmentSlice, AnUnknownEnvironmentIsAnInputErrorNamingTheFile) {
  const Embeddings e = TwoEnvironments();
  try {
    EnvironmentRange(e, "c", "emb.h5");
    FAIL() << "no InputError";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("emb.h5"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("'c'"), std::string::npos) << error.what();
  }
}

TEST(EnvironmentSlice, DatasetRangesAreTheGlobalOffsets) {
  const std::string path = test::TempDir() + "/data.h5";
  {
    DatasetWriter w(path, "");
    for (const char* name : {"alpha", "beta"}) {
      EnvironmentInfo info;
      info.name = name;
      info.image_width = 4;
      info.image_height = 3;
      w.BeginEnvironment(info);
      TrajectoryRecord t;
      const int frames = name[0] == 'a' ? 5 : 2;
      for (int i = 0; i < frames; ++i) {
        t.front.emplace_back(4, 3);
        t.back.emplace_back(4, 3);
        t.actions.push_back(i + 1 < frames ? 1 : kNoAction);
        t.poses.push_back({0.25 * i, 0, 0});
      }
      w.Append(t);
      w.EndEnvironment();
    }
    w.Finish();
  }
  const DatasetReader data = DatasetReader::Open(path);
  const NodeRange beta = EnvironmentRange(data, 1);
  EXPECT_EQ(beta.begin, 5);
  EXPECT_EQ(beta.end, 7);
}

TEST(EnvironmentSlice, SliceGraphKeepsTheEdgesWithinAndRenumbersThem) {
  const ConnectivityGraph g(7, {{0, 1, 1.0f, 1, true},
                                {2, 3, 0.5f, 2, false},  // across the environments: dropped
                                {3, 4, 1.0f, 1, true},
                                {4, 5, 1.0f, 1, true},
                                {6, 3, 2.5f, 3, false},
                                {5, 1, 0.7f, 1, false}});  // across: dropped
  const ConnectivityGraph b = SliceGraph(g, {3, 7});
  EXPECT_EQ(b.num_nodes(), 4);
  const auto edges = b.Edges();
  ASSERT_EQ(edges.size(), 3u);
  EXPECT_EQ(edges[0].source, 0);
  EXPECT_EQ(edges[0].target, 1);
  EXPECT_TRUE(edges[0].chain);
  EXPECT_EQ(edges[1].source, 1);
  EXPECT_EQ(edges[1].target, 2);
  EXPECT_EQ(edges[2].source, 3);
  EXPECT_EQ(edges[2].target, 0);
  EXPECT_FLOAT_EQ(edges[2].weight, 2.5f);
  EXPECT_EQ(edges[2].action, 3);
  EXPECT_FALSE(edges[2].chain);
  EXPECT_EQ(SliceGraph(g, {0, 3}).num_edges(), 1);
}

TEST(EnvironmentSlice, SliceRowsCopiesTheEnvironmentsEmbeddings) {
  const Embeddings e = TwoEnvironments();
  const std::vector<float> rows = SliceRows(e, EnvironmentRange(e, std::size_t{1}));
  ASSERT_EQ(rows.size(), 8u);
  EXPECT_FLOAT_EQ(rows[0], 3.0f);
  EXPECT_FLOAT_EQ(rows[6], 6.0f);
  EXPECT_FLOAT_EQ(rows[7], -1.0f);
  EXPECT_TRUE(SliceRows(e, {2, 2}).empty());
}

}  // namespace
}  // namespace o4a
