#include "o4a/core/connectivity_graph.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "o4a/core/embeddings_file.h"
#include "o4a/core/errors.h"
#include "o4a/core/hdf5_file.h"
#include "test_util.h"

namespace o4a {
namespace {

ConnectivityGraph Sample() {
  // 0 → 1 → 2 → 3 chain, a shortcut 0 → 3, and a second component {4, 5}.
  return ConnectivityGraph(6, {{0, 1, 1.0f, 1, true},
                               {1, 2, 1.0f, 1, true},
                               {2, 3, 1.0f, 2, true},
                               {0, 3, 2.5f, 1, false},
                               {0, 1, 9.0f, 3, false},  // duplicate of a chain edge: dropped
                               {4, 5, 1.0f, 1, true}});
}

TEST(ConnectivityGraph, CsrDeduplicatesKeepingTheChainEdge) {
  const auto g = Sample();
  EXPECT_EQ(g.num_nodes(), 6);
  EXPECT_EQ(g.num_edges(), 5);
  EXPECT_EQ(g.num_chain_edges(), 4);
  const auto edges = g.Edges();
  EXPECT_EQ(edges[0].target, 1);
  EXPECT_TRUE(edges[0].chain);
  EXPECT_FLOAT_EQ(edges[0].weight, 1.0f);
}

TEST(ConnectivityGraph, DijkstraFollowsDirectedEdges) {
  const auto g = Sample();
  const auto d = g.Dijkstra(0);
  EXPECT_FLOAT_EQ(d[3], 2.5f);  // the shortcut beats the chain's 3
  EXPECT_FLOAT_EQ(d[2], 2.0f);
  EXPECT_TRUE(std::isinf(d[4]));
  EXPECT_TRUE(std::isinf(g.Dijkstra(3)[0]));  // no edge back
  std::int32_t n = 0;
  const auto labels = g.WeakComponents(&n);
  EXPECT_EQ(n, 2);
  EXPECT_EQ(labels[0], labels[3]);
  EXPECT_NE(labels[0], labels[4]);
}

TEST(ConnectivityGraph, MotionClosuresWeighedLeaveChainAndStopClosures) {
  // The shortcut 0 → 3 stands for a FORWARD: weighed 2 × it loses to the chain; a STOP closure keeps its
  // weight.
  const auto g = ConnectivityGraph(5, {{0, 1, 1.0f, 1, true},
                                       {1, 2, 1.0f, 1, true},
                                       {2, 3, 1.0f, 2, true},
                                       {0, 3, 2.5f, 1, false},
                                       {3, 4, 0.5f, 0, false}});
  const auto w = g.WithMotionClosuresWeighed(2.0);
  ASSERT_EQ(w.num_edges(), g.num_edges());
  const auto d = w.Dijkstra(0);
  EXPECT_FLOAT_EQ(d[3], 3.0f);  // the chain now (the shortcut weighs 5)
  EXPECT_FLOAT_EQ(d[4], 3.5f);  // the STOP closure's 0.5 unchanged
  EXPECT_FLOAT_EQ(g.Dijkstra(0)[3], 2.5f);
}

TEST(ConnectivityGraph, NextEdgeTowardsFollowsTheShortestPathAndEnds) {
  const auto g = Sample();
  const auto to_3 = g.Reversed().Dijkstra(3);  // every node's distance to node 3
  const auto edge = [&](std::int64_t k) { return std::make_pair(g.targets()[k], g.weights()[k]); };
  EXPECT_EQ(edge(g.NextEdgeTowards(to_3, 0)), std::make_pair(3, 2.5f));  // the shortcut (2.5 < 3)
  EXPECT_EQ(g.targets()[g.NextEdgeTowards(to_3, 0, true)], 3);           // in hops too
  EXPECT_EQ(g.targets()[g.NextEdgeTowards(to_3, 1)], 2);
  EXPECT_EQ(g.NextEdgeTowards(to_3, 3), -1);  // at the end
  EXPECT_EQ(g.NextEdgeTowards(to_3, 4), -1);  // no path
  const auto hops_to_2 = g.Reversed(true).Dijkstra(2);
  EXPECT_EQ(g.targets()[g.NextEdgeTowards(hops_to_2, 0, true)], 1);
}

TEST(ConnectivityGraph, H5RoundTripAndGraphML) {
  const std::string dir = test::TempDir();
  const auto g = Sample();
  WriteGraphH5(g, dir + "/g.h5", "x: 1\n");
  const auto back = ReadGraphH5(dir + "/g.h5");
  EXPECT_EQ(back.num_edges(), g.num_edges());
  EXPECT_EQ(back.targets(), g.targets());
  EXPECT_EQ(back.actions(), g.actions());
  WriteGraphML(g, dir + "/g.graphml");
  std::ifstream in(dir + "/g.graphml");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("edgedefault=\"directed\""), std::string::npos);
  EXPECT_NE(text.find("<data key=\"frame\">5</data>"), std::string::npos);
  EXPECT_NE(text.find("<data key=\"weight\">2.5</data>"), std::string::npos);
}

// Each byte of a graph.h5 flipped in turn, in place: HDF5 refuses it (metadata checksums, Fletcher-32
// on the arrays) or the graph reads back the same; never another graph. A flip in the config text
// (HDF5's global heap carries no checksum) can read as other text, which is not the graph.
TEST(ConnectivityGraph, EveryFlippedByteOfAGraphFileIsRefusedOrLeavesTheGraph) {
  const std::string path = test::TempDir() + "/flip.h5";
  const auto g = Sample();
  WriteGraphH5(g, path, "x: 1\n");
  std::ifstream in(path, std::ios::binary);
  const std::string original((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  int refused = 0, same = 0;
  test::BytePatcher file(path);
  for (std::size_t at = 0; at < original.size(); ++at) {
    file.Put(static_cast<std::int64_t>(at), static_cast<char>(original[at] ^ 0x10));
    try {
      const auto back = ReadGraphH5(path);
      ASSERT_EQ(back.offsets(), g.offsets()) << "byte " << at;
      ASSERT_EQ(back.targets(), g.targets()) << "byte " << at;
      ASSERT_EQ(back.weights(), g.weights()) << "byte " << at;
      ASSERT_EQ(back.actions(), g.actions()) << "byte " << at;
      ASSERT_EQ(back.chain(), g.chain()) << "byte " << at;
      ++same;
    } catch (const InputError& error) {
      EXPECT_EQ(error.source(), path);
      ++refused;
    }
    file.Put(static_cast<std::int64_t>(at), original[at]);
  }
  std::printf("%zu bytes: %d refused, %d read the same graph\n", original.size(), refused, same);
  EXPECT_GT(refused, static_cast<int>(original.size()) / 10);
}

TEST(ConnectivityGraph, BadGraphFilesAreRejected) {
  const std::string dir = test::TempDir();
  H5File f = H5File::Create(dir + "/bad.h5");
  f.WriteAttribute("/", "format", std::string("o4a.graph"));
  f.WriteAttribute("/", "format_version", std::int64_t{1});
  f.WriteAttribute("/", "num_nodes", std::int64_t{3});
  f.Write<std::int32_t>("/edges", {1, 2}, std::vector<std::int32_t>{0, 7});
  f.Write<float>("/weight", {1}, std::vector<float>{1.0f});
  f.Write<std::int8_t>("/action", {1}, std::vector<std::int8_t>{1});
  f.Write<std::int8_t>("/chain", {1}, std::vector<std::int8_t>{1});
  f.Close();
  try {
    ReadGraphH5(dir + "/bad.h5");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown node id"), std::string::npos);
  }
}

TEST(Embeddings, RoundTripAndNaNRejection) {
  const std::string dir = test::TempDir();
  Embeddings e;
  e.num = 3;
  e.dim = 2;
  e.values = {0, 1, 2, 3, 4, 5};
  e.env_names = {"a", "b"};
  e.env_offsets = {0, 2, 3};
  WriteEmbeddings(e, dir + "/e.h5", "");
  const auto back = ReadEmbeddings(dir + "/e.h5");
  EXPECT_EQ(back.values, e.values);
  EXPECT_EQ(back.env_names, e.env_names);
  e.values[3] = std::nanf("");
  WriteEmbeddings(e, dir + "/nan.h5", "");
  EXPECT_THROW(ReadEmbeddings(dir + "/nan.h5"), InputError);
}

// A num_nodes of 2^31 - 1 in a 20 kB file made the CSR arrays take 16 GB (tests/fuzz/graph_h5_fuzz).
TEST(ConnectivityGraph, ANodeCountBeyondAnyDatasetIsRejected) {
  const std::string dir = test::TempDir();
  WriteGraphH5(ConnectivityGraph(2, {{0, 1, 1.0f, 1, true}}), dir + "/g.h5", "");
  {
    H5File f = H5File::Create(dir + "/huge.h5");
    f.WriteAttribute("/", "format", std::string("o4a.graph"));
    f.WriteAttribute("/", "format_version", std::int64_t{1});
    f.WriteAttribute("/", "num_nodes", std::int64_t{2147483647});
    f.Write<std::int32_t>("/edges", {1, 2}, std::vector<std::int32_t>{0, 1});
    f.Write<float>("/weight", {1}, std::vector<float>{1.0f});
    f.Write<std::int8_t>("/action", {1}, std::vector<std::int8_t>{1});
    f.Write<std::int8_t>("/chain", {1}, std::vector<std::int8_t>{1});
    f.Close();
  }
  EXPECT_EQ(ReadGraphH5(dir + "/g.h5").num_nodes(), 2);
  try {
    ReadGraphH5(dir + "/huge.h5");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "/@num_nodes");
  }
}

}  // namespace
}  // namespace o4a
