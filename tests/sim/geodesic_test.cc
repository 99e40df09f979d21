#include "o4a/sim/geodesic.h"

#include <gtest/gtest.h>

#include <cmath>

#include "o4a/sim/map_loader.h"
#include "o4a/sim/simulator.h"
#include "sim/sim_test_util.h"

namespace o4a::sim {
namespace {

NavigableSpace Space(const OccupancyMap& map) {
  NavigableReport report;
  return ComputeNavigableSpace(map, 0.18, map.name(), &report);
}

TEST(Geodesic, DefaultOptionsAreValid) {
  std::string why;
  EXPECT_TRUE(GeodesicOracle::Options{}.IsValid(&why)) << why;
}

TEST(Geodesic, StraightLinesAreEuclideanInEveryDirection) {
  const OccupancyMap map = test::Room(8.0, 6.0);
  const NavigableSpace space = Space(map);
  const GeodesicOracle oracle(space);
  const Point2 a{1.0, 1.0};
  // An 8-connected grid would over-estimate (4,1) by 6% and (3,2) by 5%.
  for (Point2 b : {Point2{5.0, 1.0}, Point2{5.0, 2.0}, Point2{4.0, 3.0}, Point2{7.0, 5.0}, Point2{1.3, 4.9}})
    EXPECT_NEAR(oracle.Distance(a, b), Distance(a, b), 0.02) << b.x << "," << b.y;
  EXPECT_NEAR(oracle.Distance(a, a), 0.0, 1e-9);
}

// Length of the shortest path from a to b over the top of a thin vertical wall
// [x0, x1] × [0, top] inflated by r: tangents to two arcs joined by a segment.
double AroundWallTop(Point2 a, Point2 b, double x0, double x1, double top, double r) {
  auto leg = [&](Point2 p, Point2 c, bool left) {
    const double d = Distance(p, c);
    const double tangent = std::sqrt(d * d - r * r);
    const double to_p = std::atan2(p.y - c.y, p.x - c.x);
    const double beta = std::acos(r / d);
    const double touch = left ? to_p - beta : to_p + beta;  // towards the top (pi/2)
    const double arc = std::abs(WrapAngle(touch - kPi / 2));
    return tangent + r * arc;
  };
  return leg(a, {x0, top}, true) + (x1 - x0) + leg(b, {x1, top}, false);
}

TEST(Geodesic, AroundAWallMatchesTheHandComputedPath) {
  OccupancyMap map = test::Room(6.0, 4.0);
  test::FillRect(&map, 2.95, -1.0, 3.05, 3.0, Cell::kOccupied);
  const NavigableSpace space = Space(map);
  const GeodesicOracle oracle(space);
  const Point2 a{1.0, 1.0}, b{5.0, 1.0};
  const double expected = AroundWallTop(a, b, 2.95, 3.05, 3.0, 0.18);
  EXPECT_NEAR(expected, 5.99, 0.01);  // sanity of the hand computation
  EXPECT_NEAR(oracle.Distance(a, b), expected, 0.1);
  EXPECT_NEAR(oracle.Distance(b, a), expected, 0.1);
  // The path goes over the wall, never through it.
  const DistanceField field = oracle.FieldFrom(b);
  double max_y = 0;
  for (const auto& p : field.PathFrom(a)) max_y = std::max(max_y, p.y);
  EXPECT_GT(max_y, 3.0);
}

TEST(Geodesic, UnreachableAndOffMapPointsAreInfinite) {
  OccupancyMap map = test::Room(6.0, 4.0);
  test::FillRect(&map, 2.5, -1.0, 3.5, 5.0, Cell::kOccupied);  // splits the room in two
  const NavigableSpace space = Space(map);
  const GeodesicOracle oracle(space);
  EXPECT_TRUE(std::isinf(oracle.Distance({1.0, 1.0}, {3.0, 1.0})));  // deep inside the wall
  EXPECT_TRUE(std::isinf(oracle.Distance({1.0, 1.0}, {5.0, 1.0})));  // the other side
  EXPECT_NEAR(oracle.Distance({1.0, 1.0}, {2.2, 1.0}), 1.2, 0.02);   // the near side
  EXPECT_TRUE(std::isinf(oracle.Distance({1.0, 1.0}, {40.0, 1.0})));
}

TEST(Geodesic, OfficeLoopHasGeodesicsBeyondFifteenMetres) {
  const World world(LoadMapServerYaml(std::string(O4A_SOURCE_DIR) + "/maps/office_loop.yaml"),
                    SimulatorOptions{}, "office_loop");
  const DistanceField field = world.oracle().FieldFrom({0.7, 0.7});
  EXPECT_GT(field.max_reached(), 15.0);
}

}  // namespace
}  // namespace o4a::sim
