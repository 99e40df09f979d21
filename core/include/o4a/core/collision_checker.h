#pragma once
// Collision detection from the front laser scan (paper §III-D, the authors' box):
// FORWARD is blocked when any scan return falls inside a box in front of the robot.
// Rotations happen in place and never collide.
#include <string>

#include "o4a/core/observation.h"
#include "o4a/core/pose.h"

namespace o4a {

class CollisionChecker {
 public:
  struct Options {
    double half_width_m = 0.17;  // |y| < half_width (authors' code)
    double length_m = 0.5;       // 0 < x < length (authors' code)
    bool IsValid(std::string* why) const;
  };

  CollisionChecker() = default;
  explicit CollisionChecker(Options options);

  bool IsBlocked(const LaserScan& scan, Action action) const;
  bool ForwardBlocked(const LaserScan& scan) const;
  // A scan out to this range decides ForwardBlocked: the box's far corner, and a margin so a
  // return there is not cut off as none.
  double Reach() const;

 private:
  Options options_;
};

}  // namespace o4a
