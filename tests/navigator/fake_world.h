#pragma once
// A test world without the simulator: an empty 10 m × 10 m room whose "images" carry the
// pose in their bytes, and a latent model that reads it back. Embeddings are positions in
// metres, f is the exact kinematics and p+ the straight-line distance, so every navigation
// rule can be checked against numbers worked out by hand.
#include <cmath>
#include <cstring>

#include "o4a/core/environment.h"
#include "o4a/navigator/latent_model.h"

namespace o4a::nav::test {

constexpr double kRoom = 10.0;

inline Image EncodePose(const Pose2& p) {
  Image im(3, 2);
  const float v[3] = {static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.theta)};
  std::memcpy(im.rgb.data(), v, sizeof v);
  return im;
}

inline Pose2 DecodePose(const Image& im) {
  float v[3];
  std::memcpy(v, im.rgb.data(), sizeof v);
  return {v[0], v[1], v[2]};
}

class FakeWorld : public Environment {
 public:
  Observation Observe() const override {
    Observation o;
    o.front = EncodePose(pose_);
    o.back = EncodePose({pose_.x, pose_.y, pose_.theta + kPi});  // the camera looking back
    o.scan.angle_min = 0;
    o.scan.angle_increment = 0;
    o.scan.range_max = 4.0;
    o.scan.ranges = {static_cast<float>(std::min(4.0, WallAhead()))};
    return o;
  }
  StepResult Step(Action a) override {
    StepResult r;
    if (a == Action::kForward) {
      const Pose2 next{pose_.x + 0.25 * std::cos(pose_.theta), pose_.y + 0.25 * std::sin(pose_.theta),
                       pose_.theta};
      if (Inside(next))
        pose_ = next;
      else
        r.collided = true;
    } else if (a == Action::kRotateLeft) {
      pose_.theta = WrapAngle(pose_.theta + DegToRad(15));
    } else if (a == Action::kRotateRight) {
      pose_.theta = WrapAngle(pose_.theta - DegToRad(15));
    }
    return r;
  }
  Pose2 TruePose() const override { return pose_; }
  void Teleport(const Pose2& p) override { pose_ = p; }
  double GeodesicDistance(const Point2& a, const Point2& b) const override {
    if (!Inside({a.x, a.y, 0}) || !Inside({b.x, b.y, 0})) return std::numeric_limits<double>::infinity();
    return Distance(a, b);
  }

 private:
  static bool Inside(const Pose2& p) { return p.x > 0 && p.y > 0 && p.x < kRoom && p.y < kRoom; }
  double WallAhead() const {  // distance along the heading to the room's edge
    double best = 1e9;
    const double c = std::cos(pose_.theta), s = std::sin(pose_.theta);
    if (c > 1e-9) best = std::min(best, (kRoom - pose_.x) / c);
    if (c < -1e-9) best = std::min(best, -pose_.x / c);
    if (s > 1e-9) best = std::min(best, (kRoom - pose_.y) / s);
    if (s < -1e-9) best = std::min(best, -pose_.y / s);
    return best;
  }
  Pose2 pose_{5, 5, 0};
};

// x = (px, py, heading_scale·cos θ, heading_scale·sin θ). p+ counts what a graph distance
// counts: metres to the goal plus `turn_cost` metres per 15° of turning needed to face it.
class PoseLatent : public LatentModel {
 public:
  explicit PoseLatent(double heading_scale = 0.1, double turn_cost = 0.0)
      : heading_scale_(heading_scale), turn_cost_(turn_cost) {}
  int dim() const override { return 4; }
  Embedding Embed(const Image& front, const Image&) const override {
    if (nan_) return Embedding(4, std::nanf(""));
    return FromPose(DecodePose(front));
  }
  Embedding FromPose(const Pose2& p) const {
    return {static_cast<float>(p.x), static_cast<float>(p.y),
            static_cast<float>(heading_scale_ * std::cos(p.theta)),
            static_cast<float>(heading_scale_ * std::sin(p.theta))};
  }
  void Forward(const Embedding& x, const std::vector<std::int8_t>& actions,
               std::vector<float>* out) const override {
    out->clear();
    const double theta = std::atan2(x[3], x[2]);
    for (auto a : actions) {
      Pose2 p{x[0], x[1], theta};
      if (a == 1) p.x += 0.25 * std::cos(theta), p.y += 0.25 * std::sin(theta);
      if (a == 2) p.theta += DegToRad(15);
      if (a == 3) p.theta -= DegToRad(15);
      const auto e = FromPose(p);
      out->insert(out->end(), e.begin(), e.end());
    }
  }
  void Attractor(const float* xs, int count, const Embedding& goal, float* out) const override {
    for (int k = 0; k < count; ++k) {
      const double theta = std::atan2(xs[4 * k + 3], xs[4 * k + 2]);
      const double dx = goal[0] - xs[4 * k], dy = goal[1] - xs[4 * k + 1], d = std::hypot(dx, dy);
      const double turn = d > 0.25 ? std::abs(WrapAngle(std::atan2(dy, dx) - theta)) / DegToRad(15) : 0.0;
      out[k] = attractor_nan_ ? std::nanf("") : static_cast<float>(d + turn_cost_ * turn);
    }
  }
  std::vector<float> IkLogits(const Embedding& x, const Embedding& y) const override {
    const bool near = std::hypot(x[0] - y[0], x[1] - y[1]) < 0.3;
    return {near ? 0.0f : 5.0f, near ? 5.0f : 0.0f, 0.0f, 0.0f, 0.0f};
  }
  double StepDistance() const override { return step_distance_; }
  bool nan_ = false;
  bool attractor_nan_ = false;
  double step_distance_ = 0.0;  // unknown unless a test sets it

 private:
  double heading_scale_;
  double turn_cost_;
};

}  // namespace o4a::nav::test
