#include "o4a/sim/simulator.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "o4a/core/config.h"
#include "o4a/core/errors.h"
#include "o4a/sim/actuation_noise.h"

namespace o4a::sim {

bool SimulatorOptions::IsValid(std::string* why) const {
  if (!camera.IsValid(why) || !scan.IsValid(why)) return false;
  if (!(forward_step_m > 0 && forward_step_m < 2) || !(rotate_step_deg > 0 && rotate_step_deg < 180) ||
      !(agent_radius_m > 0 && agent_radius_m < 1)) {
    if (why) *why = "forward_step_m in (0,2), rotate_step_deg in (0,180), agent_radius_m in (0,1)";
    return false;
  }
  if (!(actuation_noise_scale >= 0 && actuation_noise_scale <= 10)) {
    if (why) *why = "actuation_noise_scale in [0, 10]";
    return false;
  }
  if (!(scan_range_noise_m >= 0 && scan_range_noise_m <= 1) ||
      !(scan_dropout_prob >= 0 && scan_dropout_prob <= 1)) {
    if (why) *why = "scan_range_noise_m in [0, 1] m, scan_dropout_prob in [0, 1]";
    return false;
  }
  return true;
}

SimulatorOptions SimulatorOptions::FromConfig(const Config& c, Phase phase) {
  SimulatorOptions o;
  o.camera.width = static_cast<int>(c.GetInt("sim.image_width", o.camera.width));
  o.camera.height = static_cast<int>(c.GetInt("sim.image_height", o.camera.height));
  o.camera.hfov_deg = c.GetDouble("sim.hfov_deg", o.camera.hfov_deg);
  o.camera.camera_height_m = c.GetDouble("sim.camera_height_m", o.camera.camera_height_m);
  o.camera.wall_height_m = c.GetDouble("sim.wall_height_m", o.camera.wall_height_m);
  o.camera.texture_seed = static_cast<std::uint64_t>(c.GetInt("sim.texture_seed", 0));
  o.scan.beams = static_cast<int>(c.GetInt("sim.scan_beams", o.scan.beams));
  o.scan.fov_deg = c.GetDouble("sim.scan_fov_deg", o.scan.fov_deg);
  o.scan.range_max_m = c.GetDouble("sim.scan_range_m", o.scan.range_max_m);
  o.forward_step_m = c.GetDouble("sim.forward_step_m", o.forward_step_m);
  o.rotate_step_deg = c.GetDouble("sim.rotate_step_deg", o.rotate_step_deg);
  o.agent_radius_m = c.GetDouble("sim.agent_radius_m", o.agent_radius_m);
  o.actuation_noise_scale = c.GetDouble("sim.actuation_noise_scale", o.actuation_noise_scale);
  o.allow_sliding = c.GetBool("sim.allow_sliding", o.allow_sliding);
  o.scan_range_noise_m = c.GetDouble("sim.scan_range_noise_m", o.scan_range_noise_m);
  o.scan_dropout_prob = c.GetDouble("sim.scan_dropout_prob", o.scan_dropout_prob);
  o.camera.light_intensity = c.GetDouble("sim.light_intensity", o.camera.light_intensity);
  o.camera.light_direction_deg = c.GetDouble("sim.light_direction_deg", o.camera.light_direction_deg);
  o.camera_exposure_sigma = c.GetDouble("sim.camera_exposure_sigma", o.camera_exposure_sigma);
  o.camera_white_balance_sigma = c.GetDouble("sim.camera_white_balance_sigma", o.camera_white_balance_sigma);
  o.camera_noise_sigma = c.GetDouble("sim.camera_noise_sigma", o.camera_noise_sigma);
  o.camera_blur = c.GetDouble("sim.camera_blur", o.camera_blur);
  const double gain = c.GetDouble("sim.navigation_light_gain", 1.0);
  const double turn_deg = c.GetDouble("sim.navigation_light_turn_deg", 0.0);
  if (!(gain > 0) || !std::isfinite(turn_deg))
    throw InputError(c.source(), "sim",
                     "navigation_light_gain must be > 0, navigation_light_turn_deg finite");
  if (phase == Phase::kNavigation) {
    o.camera.light_intensity *= gain;
    o.camera.light_direction_deg += turn_deg;
  }
  std::string why;
  if (!o.IsValid(&why)) throw InputError(c.source(), "sim", why);
  return o;
}

World::World(OccupancyMap map, const SimulatorOptions& options, const std::string& source,
             std::shared_ptr<const OccupancyMap> rooms_of)
    : map_(std::make_shared<const OccupancyMap>(std::move(map))),
      options_(options),
      space_(ComputeNavigableSpace(*map_, options.agent_radius_m, source, &report_)),
      renderer_(map_, options.camera, std::move(rooms_of)),
      scanner_(*map_, options.scan),
      oracle_(space_) {}

Observation Simulator::Observe() const {
  Observation obs;
  Observe(&obs);
  return obs;
}

namespace {

// One camera's frame as a real camera would give it (SimulatorOptions' camera_* keys).
void ApplyCameraEffects(const SimulatorOptions& o, Rng& rng, Image* image) {
  const float exposure = static_cast<float>(std::exp(o.camera_exposure_sigma * rng.Normal()));
  float gain[3];
  for (float& g : gain)
    g = exposure * static_cast<float>(std::exp(o.camera_white_balance_sigma * rng.Normal()));
  const int w = image->width, h = image->height;
  std::vector<float> row(static_cast<size_t>(3 * w));
  for (int v = 0; v < h; ++v) {
    std::uint8_t* px = image->pixel(0, v);
    for (int i = 0; i < 3 * w; ++i) row[i] = px[i];
    for (int u = 0; u < w; ++u)
      for (int k = 0; k < 3; ++k) {
        float x = row[3 * u + k];
        if (o.camera_blur > 0) {  // smeared along the row, as a turn smears it
          const float left = row[3 * std::max(0, u - 1) + k], right = row[3 * std::min(w - 1, u + 1) + k];
          x = (1 - static_cast<float>(o.camera_blur)) * x +
              static_cast<float>(o.camera_blur) * 0.5f * (left + right);
        }
        x *= gain[k];
        if (o.camera_noise_sigma > 0) x += static_cast<float>(o.camera_noise_sigma * rng.Normal());
        px[3 * u + k] = static_cast<std::uint8_t>(std::clamp(std::lround(x), 0L, 255L));
      }
  }
}

}  // namespace

void Simulator::Observe(Observation* out) const {
  world_.renderer().Render(pose_, &out->front);
  world_.renderer().Render({pose_.x, pose_.y, WrapAngle(pose_.theta + kPi)}, &out->back);
  if (!world_.options().CameraIsExact()) {
    ApplyCameraEffects(world_.options(), sensor_noise_, &out->front);
    ApplyCameraEffects(world_.options(), sensor_noise_, &out->back);
  }
  out->scan = world_.scanner().Scan(pose_);
  const SimulatorOptions& o = world_.options();
  if (o.scan_range_noise_m > 0 || o.scan_dropout_prob > 0)
    for (float& r : out->scan.ranges) {
      if (o.scan_dropout_prob > 0 && sensor_noise_.Bernoulli(o.scan_dropout_prob)) {
        r = static_cast<float>(out->scan.range_max);
        continue;
      }
      if (o.scan_range_noise_m > 0 && r < out->scan.range_max)
        r = static_cast<float>(
            std::clamp(r + o.scan_range_noise_m * sensor_noise_.Normal(), 0.0, out->scan.range_max));
    }
}

bool Simulator::ForwardCollides(const Pose2& pose) const {
  const double step = world_.options().forward_step_m;
  const double res = world_.space().geometry.resolution;
  const int samples = static_cast<int>(std::ceil(step / (0.5 * res)));
  for (int i = 1; i <= samples; ++i) {
    const double t = step * i / samples;
    if (!world_.space().Fits({pose.x + t * std::cos(pose.theta), pose.y + t * std::sin(pose.theta)}))
      return true;
  }
  return false;
}

bool Simulator::PathFits(const Point2& from, const Point2& to) const {
  const double length = Distance(from, to);
  const int samples =
      std::max(1, static_cast<int>(std::ceil(length / (0.5 * world_.space().geometry.resolution))));
  for (int i = 1; i <= samples; ++i) {
    const double t = static_cast<double>(i) / samples;
    if (!world_.space().Fits({from.x + t * (to.x - from.x), from.y + t * (to.y - from.y)})) return false;
  }
  return true;
}

namespace {

// The largest t in [0, 1] such that `fits(t)`, given fits(0) (bisection: the walls are thin
// compared with a step, so the first contact is what matters).
template <typename Fits>
double LargestFitting(Fits fits) {
  if (fits(1.0)) return 1.0;
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 14; ++i) {
    const double mid = 0.5 * (lo + hi);
    (fits(mid) ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace

void Simulator::SlideToward(const Point2& to) {
  if (!world_.options().allow_sliding) return;
  const Point2 from = pose_.position();
  const Point2 d{to.x - from.x, to.y - from.y};
  const auto along = [&](const Point2& start, const Point2& v) {
    return [&, start, v](double t) { return PathFits(start, {start.x + t * v.x, start.y + t * v.y}); };
  };
  const double t = LargestFitting(along(from, d));
  const Point2 contact{from.x + t * d.x, from.y + t * d.y};
  // The wall's normal: the clearance's gradient at the contact (it grows away from walls).
  const NavigableSpace& space = world_.space();
  const double h = space.geometry.resolution;
  const auto clearance = [&](double x, double y) {
    int cx, cy;
    space.geometry.ToCell({x, y}, &cx, &cy);
    return space.geometry.Contains(cx, cy)
               ? static_cast<double>(space.clearance[space.geometry.Index(cx, cy)])
               : 0.0;
  };
  Point2 n{clearance(contact.x + h, contact.y) - clearance(contact.x - h, contact.y),
           clearance(contact.x, contact.y + h) - clearance(contact.x, contact.y - h)};
  const double norm = std::hypot(n.x, n.y);
  Point2 rest{(1 - t) * d.x, (1 - t) * d.y};
  if (norm > 0) {
    n = {n.x / norm, n.y / norm};
    const double into = rest.x * n.x + rest.y * n.y;
    if (into < 0) rest = {rest.x - into * n.x, rest.y - into * n.y};  // keep the part along the wall
  }
  const double u = LargestFitting(along(contact, rest));
  pose_.x = contact.x + u * rest.x;
  pose_.y = contact.y + u * rest.y;
}

// The executed motion instead of the nominal one. A FORWARD whose path hits a wall does not
// move (a collision, as without noise); a turn's small translation is dropped where it would.
StepResult Simulator::NoisyStep(Action action) {
  StepResult result;
  if (action == Action::kStop) return result;
  const ExecutedMotion m =
      DrawExecutedMotion(action, world_.options().forward_step_m, DegToRad(world_.options().rotate_step_deg),
                         world_.options().actuation_noise_scale, noise_);
  const double c = std::cos(pose_.theta), s = std::sin(pose_.theta);
  const Point2 to{pose_.x + m.along * c + m.across * s, pose_.y + m.along * s - m.across * c};
  const bool fits = PathFits(pose_.position(), to);
  if (action == Action::kForward && !fits) {
    result.collided = true;
    SlideToward(to);
    pose_.theta = WrapAngle(pose_.theta + m.turn);
    return result;
  }
  if (fits) pose_.x = to.x, pose_.y = to.y;
  pose_.theta = WrapAngle(pose_.theta + m.turn);
  return result;
}

StepResult Simulator::Step(Action action) {
  if (world_.options().actuation_noise_scale > 0) return NoisyStep(action);
  StepResult result;
  const double rot = DegToRad(world_.options().rotate_step_deg);
  switch (action) {
    case Action::kStop:
      break;
    case Action::kForward:
      if (ForwardCollides(pose_)) {
        result.collided = true;
        const double step = world_.options().forward_step_m;
        SlideToward({pose_.x + step * std::cos(pose_.theta), pose_.y + step * std::sin(pose_.theta)});
      } else {
        pose_.x += world_.options().forward_step_m * std::cos(pose_.theta);
        pose_.y += world_.options().forward_step_m * std::sin(pose_.theta);
      }
      break;
    case Action::kRotateLeft:
      pose_.theta = WrapAngle(pose_.theta + rot);
      break;
    case Action::kRotateRight:
      pose_.theta = WrapAngle(pose_.theta - rot);
      break;
  }
  return result;
}

}  // namespace o4a::sim
