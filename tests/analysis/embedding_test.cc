// Isomap, embedding quality, alignment and stress refinement on inputs with known answers.
#include <gtest/gtest.h>

#include <cmath>

#include "floorplan_points.h"
#include "o4a/analysis/alignment.h"
#include "o4a/analysis/embedding_quality.h"
#include "o4a/analysis/isomap.h"
#include "o4a/analysis/pca.h"
#include "o4a/analysis/stress_refinement.h"
#include "o4a/core/errors.h"
#include "o4a/core/rng.h"

namespace o4a::analysis {
namespace {

PointTable Grid(int nx, int ny, double step) {
  PointTable t;
  t.cols = 2;
  for (int y = 0; y < ny; ++y)
    for (int x = 0; x < nx; ++x) {
      t.values.push_back(x * step);
      t.values.push_back(y * step);
    }
  t.rows = nx * ny;
  return t;
}

TEST(Isomap, DefaultOptionsAreValid) {
  std::string why;
  EXPECT_TRUE(IsomapOptions{}.IsValid(&why)) << why;
  EXPECT_TRUE(AlignmentOptions{}.IsValid(&why)) << why;
  EXPECT_TRUE(StressOptions{}.IsValid(&why)) << why;
  IsomapOptions bad;
  bad.dims = 0;
  EXPECT_FALSE(bad.IsValid(&why));
}

TEST(Isomap, GridMapsToItself) {
  const PointTable grid = Grid(20, 12, 0.5);
  IsomapOptions options;
  options.k = 8;
  const IsomapResult r = IsomapFromPoints(grid, options);
  ASSERT_EQ(r.embedding.rows, grid.rows);
  EXPECT_EQ(r.components, 1);
  EXPECT_EQ(r.dropped, 0);
  EXPECT_LT(ProcrustesDisparity(grid, r.embedding), 0.01);
  const AlignmentResult a = AlignToMap(r.embedding, grid, AlignmentOptions{});
  EXPECT_LT(a.rmse_m, 0.15);  // kNN geodesics on a grid are slightly longer than straight lines
  EXPECT_GT(Trustworthiness(grid, r.embedding, 5), 0.99);
}

TEST(Isomap, LandmarksAgreeWithFullIsomap) {
  const PointTable floor = test::FloorPlanPoints(1500);
  IsomapOptions full;
  full.landmarks = 0;
  IsomapOptions lm = full;
  lm.landmarks = 300;
  const IsomapResult a = IsomapFromPoints(floor, full), b = IsomapFromPoints(floor, lm);
  EXPECT_EQ(a.landmarks_used, 1500);
  EXPECT_EQ(b.landmarks_used, 300);
  EXPECT_LT(ProcrustesDisparity(a.embedding, b.embedding), 0.01);
  EXPECT_LT(ProcrustesDisparity(floor, b.embedding), 0.05);
}

TEST(Isomap, DisconnectedInputEmbedsTheLargestComponentAndSaysSo) {
  PointTable t = Grid(10, 10, 0.1);
  const PointTable far = Grid(4, 4, 0.1);
  for (std::int64_t i = 0; i < far.rows; ++i) {
    t.values.push_back(far.at(i, 0) + 100.0);
    t.values.push_back(far.at(i, 1));
  }
  t.rows += far.rows;
  IsomapOptions options;
  options.k = 4;
  const IsomapResult r = IsomapFromPoints(t, options);
  EXPECT_EQ(r.components, 2);
  EXPECT_EQ(r.dropped, 16);
  EXPECT_EQ(r.embedding.rows, 100);
  EXPECT_EQ(r.nodes.back(), 99);
  EXPECT_NE(r.BriefReport().find("dropped"), std::string::npos);
}

TEST(Isomap, FromAGraphUsesItsEdgeWeights) {
  // A ring of 60 nodes with unit edges: Isomap recovers a circle of circumference 60.
  ConnectivityGraph ring(60, [] {
    std::vector<GraphEdge> e;
    for (int i = 0; i < 60; ++i) e.push_back({i, (i + 1) % 60, 1.0f, 1, true});
    return e;
  }());
  const IsomapResult r = IsomapFromGraph(Undirected(ring), IsomapOptions{});
  double mean_radius = 0;
  for (int i = 0; i < 60; ++i) mean_radius += std::hypot(r.embedding.at(i, 0), r.embedding.at(i, 1)) / 60;
  // Classical MDS of a circle's geodesics shrinks it; the points still lie on a circle.
  for (int i = 0; i < 60; ++i)
    EXPECT_NEAR(std::hypot(r.embedding.at(i, 0), r.embedding.at(i, 1)), mean_radius, 0.05 * mean_radius);
}

TEST(Isomap, BadInputIsAnInputError) {
  EXPECT_THROW(IsomapFromPoints(Grid(2, 2, 1.0), IsomapOptions{}), InputError);  // k ≥ n
  PointTable a = Grid(3, 3, 1.0), b = Grid(2, 2, 1.0);
  EXPECT_THROW(ProcrustesDisparity(a, b), InputError);
  EXPECT_THROW(Trustworthiness(a, b, 2), InputError);
  EXPECT_THROW(AlignToMap(a, b, AlignmentOptions{}), InputError);
}

TEST(Isomap, CoincidentPointsAreAnErrorNotZeros) {
  PointTable same;
  same.cols = 2;
  same.rows = 50;
  for (int i = 0; i < 50; ++i) same.values.insert(same.values.end(), {1.0, 2.0});
  try {
    IsomapFromPoints(same, IsomapOptions{});
    FAIL() << "coincident points embedded";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("coincide"), std::string::npos) << e.what();
  }
}

TEST(Isomap, ScaleDoesNotChangeTheShape) {
  // The same cloud in nanometres and in gigametres: embeddings equal up to the scale (and the
  // eigenvectors' signs). Random points, so no ties in the kNN graph that rounding could break.
  Rng rng(2);
  PointTable small, large;
  small.cols = large.cols = 2;
  small.rows = large.rows = 150;
  for (int i = 0; i < 2 * 150; ++i) {
    const double v = rng.Uniform(0, i % 2 ? 5 : 8);
    small.values.push_back(v * 1e-9);
    large.values.push_back(v * 1e9);
  }
  IsomapOptions options;
  options.k = 8;
  const IsomapResult a = IsomapFromPoints(small, options), b = IsomapFromPoints(large, options);
  ASSERT_EQ(a.embedding.values.size(), b.embedding.values.size());
  for (int c = 0; c < 2; ++c) {
    double dot = 0;
    for (std::int64_t i = 0; i < a.embedding.rows; ++i)
      dot += a.embedding.values[2 * i + c] * b.embedding.values[2 * i + c];
    const double sign = dot < 0 ? -1 : 1;
    for (std::int64_t i = 0; i < a.embedding.rows; ++i)
      EXPECT_NEAR(sign * a.embedding.values[2 * i + c] * 1e18, b.embedding.values[2 * i + c], 1e-4 * 1e9)
          << i;
  }
}

TEST(EmbeddingQuality, KnownValues) {
  const PointTable grid = test::FloorPlanPoints(300);  // no distance ties, unlike a lattice
  PointTable moved = grid;                             // rotated 30°, scaled 2, shifted: same shape
  for (std::int64_t i = 0; i < grid.rows; ++i) {
    const double x = grid.at(i, 0), y = grid.at(i, 1), c = std::cos(0.5236), s = std::sin(0.5236);
    moved.values[2 * i] = 2 * (c * x - s * y) + 3;
    moved.values[2 * i + 1] = 2 * (s * x + c * y) - 1;
  }
  EXPECT_NEAR(ProcrustesDisparity(grid, moved), 0.0, 1e-12);
  EXPECT_NEAR(Trustworthiness(grid, moved, 5), 1.0, 1e-12);
  EXPECT_NEAR(DistanceSpearman(grid, moved, 5000), 1.0, 1e-9);
  PointTable shuffled = grid;  // a random permutation destroys every neighbourhood
  Rng rng(3);
  for (std::int64_t i = grid.rows - 1; i > 0; --i) {
    const auto j = static_cast<std::int64_t>(rng.UniformInt(static_cast<std::uint64_t>(i + 1)));
    std::swap(shuffled.values[2 * i], shuffled.values[2 * j]);
    std::swap(shuffled.values[2 * i + 1], shuffled.values[2 * j + 1]);
  }
  EXPECT_LT(Trustworthiness(grid, shuffled, 5), 0.7);
  EXPECT_GT(ProcrustesDisparity(grid, shuffled), 0.8);
  // Sub-sampled queries estimate the exact value.
  EXPECT_NEAR(Trustworthiness(grid, shuffled, 5, 100), Trustworthiness(grid, shuffled, 5), 0.05);
}

TEST(Alignment, RecoversAReflectedSimilarityDespiteOutliers) {
  const PointTable truth = Grid(12, 8, 0.5);
  PointTable learned = truth;
  for (std::int64_t i = 0; i < truth.rows; ++i) {  // mirror, rotate 70°, scale 0.3
    const double x = -truth.at(i, 0), y = truth.at(i, 1), c = std::cos(1.2217), s = std::sin(1.2217);
    learned.values[2 * i] = 0.3 * (c * x - s * y) + 5;
    learned.values[2 * i + 1] = 0.3 * (s * x + c * y);
  }
  for (std::int64_t i = 0; i < truth.rows; i += 20) learned.values[2 * i] += 3.0;  // 5 % outliers
  const AlignmentResult a = AlignToMap(learned, truth, AlignmentOptions{});
  EXPECT_TRUE(a.transform.reflect);
  // A robust M-estimate: the 10 m outliers bias it by well under 1 % (least squares: 2 m off).
  EXPECT_NEAR(a.transform.scale, 1.0 / 0.3, 0.01 / 0.3);
  EXPECT_LT(a.median_error_m, 0.02);
  EXPECT_GT(a.diameter_m, 6.0);
  AlignmentOptions no_mirror;
  no_mirror.allow_reflection = false;
  EXPECT_GT(AlignToMap(learned, truth, no_mirror).median_error_m, 0.5);
}

TEST(StressRefinement, LowersTheStressOfANoisyStart) {
  const PointTable grid = Grid(15, 10, 0.5);
  const NeighborGraph graph = BuildKnnGraph(grid, 8);
  PointTable y = grid;
  Rng rng(1);
  for (double& v : y.values) v += 0.3 * rng.Normal();
  const StressSummary s = RefineStress(graph, &y, StressOptions{});
  EXPECT_LT(s.final_stress, 0.5 * s.initial_stress) << s.BriefReport();
  EXPECT_LT(AlignToMap(y, grid, AlignmentOptions{}).rmse_m, 0.1);
}

TEST(Pca, FindsTheMainAxisOfAStretchedCloud) {
  PointTable t;
  t.cols = 3;
  Rng rng(2);
  for (int i = 0; i < 2000; ++i) {
    const double a = 5 * rng.Normal(), b = rng.Normal(), c = 0.1 * rng.Normal();
    t.values.insert(t.values.end(), {a + b, a - b, c});
  }
  t.rows = 2000;
  const PcaResult p = Pca(t, 2);
  EXPECT_NEAR(p.explained_ratio[0], 50.0 / 52.01, 0.02);
  EXPECT_NEAR(p.explained_ratio[1], 2.0 / 52.01, 0.01);
  EXPECT_THROW(Pca(t, 4), InputError);
}

}  // namespace
}  // namespace o4a::analysis
