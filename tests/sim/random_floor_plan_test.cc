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
