// The graph audit on hand-made graphs: classes, a planted wormhole, precision and recall.
#include "o4a/analysis/graph_audit.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "o4a/core/errors.h"

namespace o4a::analysis {
namespace {

// A U-shaped corridor walked once: 0..19 up the left side (x = 0), 20..39 down the right side
// (x = 1.5), the two legs separated by a wall, so their straight-line distance is short and
// their geodesic long. Frame 40, a trajectory of its own, revisits frame 5's pose.
struct UCorridor {
  NodeTruth truth;
  std::vector<GraphEdge> chain;
  GeodesicFunction geodesic;
  UCorridor() {
    for (int i = 0; i < 20; ++i) truth.poses.push_back({0.0, 0.25 * i, kPi / 2});
    for (int i = 0; i < 20; ++i) truth.poses.push_back({1.5, 0.25 * (19 - i), -kPi / 2});
    truth.poses.push_back({0.0, 1.25 + 0.02, kPi / 2 + 0.05});
    truth.env.assign(truth.poses.size(), 0);
    for (int i = 0; i + 1 < 40; ++i) chain.push_back({i, i + 1, 1.0f, 1, true});
    // Around the top of the wall (y = 5): down one leg, across, up the other.
    geodesic = [](int, const Point2& a, const Point2& b, double) {
      if ((a.x < 0.75) == (b.x < 0.75)) return std::abs(a.y - b.y);
      return (5.0 - a.y) + 1.5 + (5.0 - b.y);
    };
  }
};

TEST(GraphAudit, DefaultOptionsAreValid) {
  std::string why;
  EXPECT_TRUE(GraphAuditOptions{}.IsValid(&why)) << why;
}

TEST(GraphAudit, FlagsAPlantedWormholeAndCountsTrueClosures) {
  UCorridor u;
  std::vector<GraphEdge> edges = u.chain;
  edges.push_back({40, 5, 0.5f, 0, false});   // true loop closure (same place, STOP)
  edges.push_back({5, 40, 0.5f, 0, false});   // and back
  edges.push_back({3, 36, 0.3f, 0, false});   // wormhole through the wall: 1.5 m apart, ~9 m around
  edges.push_back({10, 12, 0.8f, 1, false});  // near miss: 0.5 m along the leg
  const ConnectivityGraph graph(41, edges);
  const GraphAudit a = AuditGraph(graph, u.truth, u.geodesic, GraphAuditOptions{});
  EXPECT_EQ(a.class_counts[static_cast<int>(EdgeClass::kChain)], 39);
  EXPECT_EQ(a.class_counts[static_cast<int>(EdgeClass::kClosure)], 2);
  EXPECT_EQ(a.class_counts[static_cast<int>(EdgeClass::kNearMiss)], 1);
  EXPECT_EQ(a.class_counts[static_cast<int>(EdgeClass::kWormhole)], 1);
  ASSERT_FALSE(a.worst_edges.empty());
  EXPECT_EQ(a.worst_edges[0].source, 3);
  EXPECT_EQ(a.worst_edges[0].target, 36);
  EXPECT_NEAR(a.worst_edges[0].geodesic_m, (5 - 0.75) + 1.5 + (5 - 0.75), 1e-9);
  EXPECT_DOUBLE_EQ(a.precision, 2.0 / 4.0);
  // Truth: 40 <-> 4, 5, 6 (within 0.3 m and 17°: six ordered pairs) and the reverse chain
  // pairs i+1 -> i of each leg (19 + 19), which the graph misses.
  EXPECT_EQ(a.true_pairs, 6 + 38);
  EXPECT_NEAR(a.recall, 2.0 / 44.0, 1e-12);
  EXPECT_EQ(a.weak_components, 1);
  EXPECT_TRUE(a.geodesic_from_map);
}

TEST(GraphAudit, WithoutAMapTheWormholeIsStillFlaggedByStraightLineDistance) {
  UCorridor u;
  std::vector<GraphEdge> edges = u.chain;
  edges.push_back({3, 36, 0.3f, 0, false});
  const GraphAudit a = AuditGraph(ConnectivityGraph(41, edges), u.truth, nullptr, GraphAuditOptions{});
  EXPECT_EQ(a.class_counts[static_cast<int>(EdgeClass::kWormhole)], 1);
  EXPECT_FALSE(a.geodesic_from_map);
}

TEST(GraphAudit, ShortestPathDistortionSeesTheWormhole) {
  UCorridor u;
  GraphAuditOptions options;
  options.distortion_sources = 41;
  options.distortion_pairs_per_source = 100;
  std::vector<GraphEdge> both = u.chain;
  for (int i = 0; i + 1 < 40; ++i) both.push_back({i + 1, i, 1.0f, 1, true});
  const GraphAudit clean = AuditGraph(ConnectivityGraph(41, both), u.truth, u.geodesic, options);
  both.push_back({3, 36, 0.3f, 0, false});
  both.push_back({36, 3, 0.3f, 0, false});
  const GraphAudit broken = AuditGraph(ConnectivityGraph(41, both), u.truth, u.geodesic, options);
  EXPECT_GT(clean.spearman, 0.95);
  EXPECT_LT(broken.spearman, clean.spearman - 0.1);
  EXPECT_GT(broken.fit_rms, clean.fit_rms);
  // Without its wormhole edges the broken graph is the clean one: the same ρ on the same pairs.
  EXPECT_DOUBLE_EQ(broken.spearman_without_false_edges, clean.spearman);
  EXPECT_DOUBLE_EQ(clean.spearman_without_false_edges, clean.spearman);
}

TEST(GraphAudit, TheDistortionSampleIsThePairsItsNumbersAreOver) {
  UCorridor u;
  std::vector<GraphEdge> both = u.chain;
  for (int i = 0; i + 1 < 40; ++i) both.push_back({i + 1, i, 1.0f, 1, true});
  both.push_back({3, 36, 0.3f, 0, false});
  const GraphAudit a = AuditGraph(ConnectivityGraph(41, both), u.truth, u.geodesic, GraphAuditOptions{});
  ASSERT_EQ(static_cast<std::int64_t>(a.distortion_sample.size()), a.distortion_pairs);
  ASSERT_FALSE(a.worst_pairs.empty());
  double largest = 0;
  for (const auto& p : a.distortion_sample) {
    EXPECT_NEAR(p.residual, p.graph_distance - (a.fit_slope * p.true_distance + a.fit_intercept), 1e-9);
    largest = std::max(largest, std::abs(p.residual));
  }
  EXPECT_DOUBLE_EQ(std::abs(a.worst_pairs[0].residual), largest);
}

TEST(GraphAudit, StructureOfAGraphWithTwoCyclesAndAnIsolatedNode) {
  // 0→1→2→0 and 3→4→3, joined by 2→3; node 5 alone.
  const ConnectivityGraph g(6, {{0, 1, 1, 1, true},
                                {1, 2, 1, 1, true},
                                {2, 0, 1, 1, false},
                                {2, 3, 1, 1, false},
                                {3, 4, 1, 1, true},
                                {4, 3, 1, 1, false}});
  std::int32_t count = 0;
  const auto label = StrongComponents(g, &count);
  EXPECT_EQ(count, 3);
  EXPECT_EQ(label[0], label[1]);
  EXPECT_EQ(label[1], label[2]);
  EXPECT_EQ(label[3], label[4]);
  EXPECT_NE(label[0], label[3]);
  NodeTruth truth;
  for (int i = 0; i < 6; ++i) truth.poses.push_back({10.0 * i, 0, 0});
  truth.env.assign(6, 0);
  const GraphAudit a = AuditGraph(g, truth, nullptr, GraphAuditOptions{});
  EXPECT_EQ(a.isolated_nodes, 1);
  EXPECT_EQ(a.weak_components, 2);
  EXPECT_EQ(a.strong_components, 3);
  EXPECT_EQ(a.largest_strong, 3);
  EXPECT_DOUBLE_EQ(a.out_degree.max, 2.0);
}

TEST(GraphAudit, BadInputIsAnInputError) {
  UCorridor u;
  const ConnectivityGraph g(41, u.chain);
  NodeTruth short_truth = u.truth;
  short_truth.poses.pop_back();
  short_truth.env.pop_back();
  EXPECT_THROW(AuditGraph(g, short_truth, nullptr, GraphAuditOptions{}), InputError);
  NodeTruth nan_truth = u.truth;
  nan_truth.poses[3].x = std::nan("");
  EXPECT_THROW(AuditGraph(g, nan_truth, nullptr, GraphAuditOptions{}), InputError);
  EXPECT_THROW(AuditGraph(ConnectivityGraph(), u.truth, nullptr, GraphAuditOptions{}), InputError);
}

}  // namespace
}  // namespace o4a::analysis
