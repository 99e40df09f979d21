#include "o4a/sim/random_floor_plan.h"

#include <gtest/gtest.h>

#include "o4a/core/errors.h"

namespace o4a::sim {
namespace {

TEST(RandomFloorPlan, DefaultSpecIsValidAndParses) {
  std::string why;
  EXPECT_TRUE(RandomFloorPlanSpec{}.IsValid(&why)) << why;
  const auto s = ParseRandomFloorPlanSpec("random:seed=42,area=75");
  EXPECT_EQ(s.seed, 42u);
  EXPECT_DOUBLE_EQ(s.area_m2, 75.0);
  EXPECT_EQ(ParseRandomFloorPlanSpec("random").seed, 0u);
  EXPECT_THROW(ParseRandomFloorPlanSpec("random:seed=x"), InputError);
  EXPECT_THROW(ParseRandomFloorPlanSpec("random:colour=3"), InputError);
  EXPECT_THROW(ParseRandomFloorPlanSpec("random:area=5"), InputError);
  const auto open = ParseRandomFloorPlanSpec("random:seed=3,layout=open,loops=no");
  EXPECT_EQ(open.layout, RandomLayout::kOpen);
  EXPECT_FALSE(open.loops);
  EXPECT_THROW(ParseRandomFloorPlanSpec("random:layout=maze"), InputError);
  EXPECT_THROW(ParseRandomFloorPlanSpec("random:loops=maybe"), InputError);
}

// Free area, holes and the share of walls of a plan.
struct PlanFacts {
  double free_m2 = 0, dropped_m2 = 0;
  int holes = 0;
  std::int64_t occupied = 0;
};
PlanFacts Facts(const RandomFloorPlanSpec& spec) {
  const OccupancyMap m = GenerateRandomFloorPlan(spec);
  NavigableReport report;
  ComputeNavigableSpace(m, 0.18, m.name(), &report);
  PlanFacts f{report.free_area_m2, report.dropped_area_m2, report.holes, 0};
  for (const auto c : m.cells()) f.occupied += c == Cell::kOccupied;
  return f;
}

TEST(RandomFloorPlan, LayoutsAndLoopsDoWhatTheySay) {
  int open_has_fewer_walls = 0, rooms_with_holes = 0;
  for (std::uint64_t seed = 0; seed < 8; ++seed) {
    RandomFloorPlanSpec rooms, open, tree;
    rooms.seed = open.seed = tree.seed = seed;
    rooms.area_m2 = open.area_m2 = tree.area_m2 = 150.0;
    open.layout = RandomLayout::kOpen;
    tree.loops = false;
    const PlanFacts r = Facts(rooms), o = Facts(open), t = Facts(tree);
    for (const PlanFacts& f : {r, o, t}) {
      EXPECT_NEAR(f.free_m2, 150.0, 35.0) << seed;
      EXPECT_LT(f.dropped_m2, 3.0) << seed;  // every room reachable
    }
    EXPECT_EQ(t.holes, 0) << "loops=no, seed " << seed;
    rooms_with_holes += r.holes > 0;
    open_has_fewer_walls += o.occupied < r.occupied;
  }
  EXPECT_GE(rooms_with_holes, 5);
  EXPECT_GE(open_has_fewer_walls, 6);
}

TEST(RandomFloorPlan, ReproducibleConnectedAndNearTheTargetArea) {
  int with_holes = 0;
  for (std::uint64_t seed = 0; seed < 8; ++seed) {
    RandomFloorPlanSpec spec;
    spec.seed = seed;
    spec.area_m2 = 90.0;
    const OccupancyMap a = GenerateRandomFloorPlan(spec), b = GenerateRandomFloorPlan(spec);
    EXPECT_EQ(a.cells(), b.cells());
    NavigableReport report;
    ComputeNavigableSpace(a, 0.18, a.name(), &report);
    EXPECT_NEAR(report.free_area_m2, 90.0, 20.0) << seed;
    // Every room is reachable through its doors: almost all free space is kept.
    EXPECT_LT(report.dropped_area_m2, 2.0) << seed;
    with_holes += report.holes > 0;
  }
  EXPECT_GE(with_holes, 4);
  RandomFloorPlanSpec other;
  other.seed = 1;
  EXPECT_NE(GenerateRandomFloorPlan(RandomFloorPlanSpec{}).cells(), GenerateRandomFloorPlan(other).cells());
}

}  // namespace
}  // namespace o4a::sim
