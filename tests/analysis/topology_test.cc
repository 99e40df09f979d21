// Alpha persistence and the topology check on shapes with a known number of holes.
#include <gtest/gtest.h>

#include <cmath>

#include "floorplan_points.h"
#include "o4a/analysis/alpha_persistence.h"
#include "o4a/analysis/topology_check.h"
#include "o4a/core/errors.h"
#include "o4a/core/rng.h"

namespace o4a::analysis {
namespace {

PointTable Annulus(int n, double r_in, double r_out, unsigned seed) {
  Rng rng(seed);
  PointTable t;
  t.cols = 2;
  t.rows = n;
  for (int i = 0; i < n; ++i) {
    const double r = std::sqrt(r_in * r_in + rng.Uniform() * (r_out * r_out - r_in * r_in)),
                 a = 2 * kPi * rng.Uniform();
    t.values.push_back(r * std::cos(a));
    t.values.push_back(r * std::sin(a));
  }
  return t;
}

int SignificantHoles(const PersistenceDiagram& d, double min_persistence) {
  int n = 0;
  for (const auto& b : d.Holes()) n += b.Persistence() >= min_persistence;
  return n;
}

TEST(AlphaPersistence, CircleHasOneHole) {
  const PersistenceDiagram d = AlphaPersistence2D(Annulus(800, 0.9, 1.0, 1));
  ASSERT_EQ(SignificantHoles(d, 0.3), 1) << d.BriefReport();
  const PersistenceBar hole = d.Holes()[0];
  EXPECT_NEAR(hole.death, 0.9, 0.08);  // filled when the alpha disc covers the inner circle
  EXPECT_LT(hole.birth, 0.15);
  EXPECT_LT(std::hypot(hole.x, hole.y), 0.2);  // its centre is the circle's centre
  // One essential component; H0 deaths are all small (the sampling is dense).
  EXPECT_EQ(d.BettiAt(0, 0.2), 1);
  EXPECT_EQ(d.BettiAt(1, 0.5), 1);
  EXPECT_EQ(d.BettiAt(1, 1.0), 0);
}

TEST(AlphaPersistence, FloorPlanHasTwoHolesWhereTheObstaclesAre) {
  const PersistenceDiagram d = AlphaPersistence2D(test::FloorPlanPoints(3000));
  ASSERT_EQ(SignificantHoles(d, 0.8), 2) << d.BriefReport();
  const auto holes = d.Holes();
  for (int i = 0; i < 2; ++i) {
    bool inside = false;
    for (const auto& h : test::kFloorHoles)
      inside |= holes[i].x > h.x0 && holes[i].x < h.x1 && holes[i].y > h.y0 && holes[i].y < h.y1;
    EXPECT_TRUE(inside) << holes[i].x << " " << holes[i].y;
  }
  EXPECT_NEAR(holes[0].death, 2.0, 0.25);   // the 4 m × 4 m hole
  EXPECT_NEAR(holes[1].death, 1.55, 0.25);  // the 5 m × 3 m hole
}

TEST(AlphaPersistence, RejectsBadInput) {
  PointTable line;
  line.cols = 2;
  for (int i = 0; i < 10; ++i) line.values.insert(line.values.end(), {1.0 * i, 2.0 * i});
  line.rows = 10;
  EXPECT_THROW(AlphaPersistence2D(line), InputError);
  PointTable three_d;
  three_d.cols = 3;
  three_d.rows = 3;
  three_d.values.assign(9, 0.0);
  EXPECT_THROW(AlphaPersistence2D(three_d), InputError);
}

TEST(AlphaPersistence, NearlyCollinearAndDuplicatePointsGiveSaneBars) {
  // A line with 1e-13 m of noise across it: no hole, every bar within the points' extent.
  Rng rng(5);
  PointTable line;
  line.cols = 2;
  line.rows = 300;
  for (int i = 0; i < 300; ++i)
    line.values.insert(line.values.end(), {rng.Uniform(0, 10), 1e-13 * rng.Normal()});
  const PersistenceDiagram d = AlphaPersistence2D(line);
  for (const auto& b : d.bars) {
    EXPECT_EQ(b.dim, 0) << "a hole in a line, born at " << b.birth;
    EXPECT_LE(b.birth, 10.0);
    if (!std::isinf(b.death)) EXPECT_LE(b.death, 10.0);
  }
  // Every point twice: the bars of the points once.
  PointTable twice = line;
  twice.values.insert(twice.values.end(), line.values.begin(), line.values.end());
  twice.rows = 600;
  EXPECT_EQ(AlphaPersistence2D(twice).bars.size(), d.bars.size());
}

// A free-space mask with k rectangular obstacles inside a walled room.
std::vector<std::uint8_t> RoomWithObstacles(const GridGeometry& g, int k) {
  std::vector<std::uint8_t> free(static_cast<std::size_t>(g.width) * g.height, 0);
  for (int y = 2; y < g.height - 2; ++y)
    for (int x = 2; x < g.width - 2; ++x) free[g.Index(x, y)] = 1;
  for (int i = 0; i < k; ++i)
    for (int y = 20; y < 40; ++y)
      for (int x = 15 + 40 * i; x < 35 + 40 * i; ++x) free[g.Index(x, y)] = 0;
  return free;
}

TEST(TopologyCheck, MapWithKObstaclesHasKHoles) {
  GridGeometry g;
  g.width = 180;
  g.height = 60;
  g.resolution = 0.05;
  for (int k = 0; k <= 4; ++k) {
    const MapHoles holes = FindMapHoles(RoomWithObstacles(g, k), g, 0.25);
    EXPECT_EQ(static_cast<int>(holes.holes.size()), k);
    EXPECT_EQ(holes.free_components, 1);
    for (const auto& h : holes.holes) EXPECT_NEAR(h.area_m2, 1.0, 1e-9);
  }
  // An obstacle below the minimum area is speckle, not a hole.
  EXPECT_EQ(FindMapHoles(RoomWithObstacles(g, 2), g, 2.0).holes.size(), 0u);
}

TEST(TopologyCheck, PassesOnPointsSampledFromTheFreeSpaceAndFailsWhenAHoleIsFilled) {
  GridGeometry g;
  g.width = 180;
  g.height = 60;
  g.resolution = 0.05;
  const auto free = RoomWithObstacles(g, 3);
  const MapHoles map = FindMapHoles(free, g, 0.25);
  auto sample = [&](bool fill_first) {
    PointTable t;
    t.cols = 2;
    Rng rng(4);
    while (t.rows < 2500) {
      const int x = static_cast<int>(rng.UniformInt(g.width)), y = static_cast<int>(rng.UniformInt(g.height));
      const bool in_first = x >= 15 && x < 35 && y >= 20 && y < 40;
      if (!free[g.Index(x, y)] && !(fill_first && in_first)) continue;
      if (free[g.Index(x, y)] == 0 && !in_first) continue;
      const Point2 c = g.CellCenter(x, y);
      t.values.insert(t.values.end(), {c.x, c.y});
      ++t.rows;
    }
    return t;
  };
  const PointTable good = sample(false);
  const TopologyCheck pass = CheckTopology(map, good, AlphaPersistence2D(good), TopologyCheckOptions{});
  EXPECT_TRUE(pass.pass) << pass.BriefReport();
  EXPECT_EQ(pass.found_b1, 3);
  EXPECT_EQ(pass.matched_obstacles, 3);
  const PointTable filled = sample(true);
  const TopologyCheck fail = CheckTopology(map, filled, AlphaPersistence2D(filled), TopologyCheckOptions{});
  EXPECT_FALSE(fail.pass) << fail.BriefReport();
  EXPECT_EQ(fail.found_b1, 2);
  for (const auto& h : fail.holes) EXPECT_NE(h.matched_hole, -1);
}

}  // namespace
}  // namespace o4a::analysis
