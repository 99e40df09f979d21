#include "o4a/core/collision_checker.h"

#include <gtest/gtest.h>

#include <cmath>

namespace o4a {
namespace {

LaserScan SingleReturn(double angle, double range) {
  LaserScan s;
  s.angle_min = -kPi / 2;
  s.angle_increment = kPi / 180;
  s.range_max = 4.0;
  s.ranges.assign(181, 4.0f);
  const int k = static_cast<int>(std::lround((angle - s.angle_min) / s.angle_increment));
  s.ranges[k] = static_cast<float>(range);
  return s;
}

TEST(CollisionChecker, DefaultOptionsAreValid) {
  std::string why;
  EXPECT_TRUE(CollisionChecker::Options{}.IsValid(&why)) << why;
}

TEST(CollisionChecker, BoxInFrontBlocksForwardOnly) {
  const CollisionChecker checker;
  const LaserScan ahead = SingleReturn(0.0, 0.4);
  EXPECT_TRUE(checker.ForwardBlocked(ahead));
  EXPECT_TRUE(checker.IsBlocked(ahead, Action::kForward));
  EXPECT_FALSE(checker.IsBlocked(ahead, Action::kRotateLeft));
  EXPECT_FALSE(checker.IsBlocked(ahead, Action::kStop));
}

TEST(CollisionChecker, BoxEdges) {
  const CollisionChecker checker;
  EXPECT_FALSE(checker.ForwardBlocked(SingleReturn(0.0, 0.55)));           // beyond 0.5 m
  EXPECT_FALSE(checker.ForwardBlocked(SingleReturn(DegToRad(60), 0.3)));   // y = 0.26: beside the box
  EXPECT_TRUE(checker.ForwardBlocked(SingleReturn(DegToRad(20), 0.45)));   // y = 0.154
  EXPECT_FALSE(checker.ForwardBlocked(SingleReturn(DegToRad(25), 0.45)));  // y = 0.19
  EXPECT_FALSE(checker.ForwardBlocked(SingleReturn(0.0, 4.0)));            // no return
}

}  // namespace
}  // namespace o4a
