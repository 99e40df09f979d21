#pragma once
// The built-in simulator: a disc-shaped agent on an occupancy map with two cameras and
// a laser scanner, the paper's discrete actions, and ground-truth geodesics.
#include <memory>
#include <string>

#include "o4a/core/environment.h"
#include "o4a/core/rng.h"
#include "o4a/sim/geodesic.h"
#include "o4a/sim/laser_scanner.h"
#include "o4a/sim/occupancy_map.h"
#include "o4a/sim/renderer.h"

namespace o4a {
class Config;
}

namespace o4a::sim {

struct SimulatorOptions {
  Renderer::Options camera;
  LaserScanner::Options scan;
  double forward_step_m = 0.25;   // paper §IV-A
  double rotate_step_deg = 15.0;  // paper §IV-A
  double agent_radius_m = 0.18;
  // Each action's executed motion drawn around its nominal one (actuation_noise.h; 0: exact).
  // Datasets still record the commanded action; the true pose follows the executed motion.
  double actuation_noise_scale = 0.0;
  // The laser: Gaussian range noise (σ, m) on each return, and beams that return nothing (read
  // as range_max, REP 117's "no return") with this probability. 0: exact.
  // A FORWARD into a wall at an angle moves along it (Habitat's allow_sliding, which the
  // authors' config turns on); it still counts as a collision. Off: it does not move at all.
  bool allow_sliding = false;
  double scan_range_noise_m = 0.0;
  double scan_dropout_prob = 0.0;
  // The cameras, per frame and camera: exposure (a gain e^(σ N)), white balance (a gain per
  // channel, e^(σ N) each), sensor noise (σ in grey levels), and motion blur (a share of each
  // pixel mixed with its row neighbours). 0: the exact render.
  double camera_exposure_sigma = 0.0;
  double camera_white_balance_sigma = 0.0;
  double camera_noise_sigma = 0.0;
  double camera_blur = 0.0;
  bool HasNoise() const {
    return actuation_noise_scale > 0 || scan_range_noise_m > 0 || scan_dropout_prob > 0 || !CameraIsExact();
  }
  bool CameraIsExact() const {
    return camera_exposure_sigma == 0 && camera_white_balance_sigma == 0 && camera_noise_sigma == 0 &&
           camera_blur == 0;
  }
  bool IsValid(std::string* why) const;
  // Which light the cameras see: the collection's (sim.light_*), or the navigation's, another time
  // of day (sim.light_* with sim.navigation_light_gain and sim.navigation_light_turn_deg applied).
  enum class Phase { kCollection, kNavigation };
  // Reads the sim.* keys of a config (defaults are the paper's values).
  static SimulatorOptions FromConfig(const Config& config, Phase phase = Phase::kCollection);
};

// Everything derived from one map that simulators on it share (read-only, thread-safe).
class World {
 public:
  // rooms_of: the building as collected when `map` has furniture moved since (Renderer).
  World(OccupancyMap map, const SimulatorOptions& options, const std::string& source,
        std::shared_ptr<const OccupancyMap> rooms_of = nullptr);
  const OccupancyMap& map() const { return *map_; }
  std::shared_ptr<const OccupancyMap> map_ptr() const { return map_; }
  const NavigableSpace& space() const { return space_; }
  const NavigableReport& report() const { return report_; }
  const Renderer& renderer() const { return renderer_; }
  const LaserScanner& scanner() const { return scanner_; }
  const GeodesicOracle& oracle() const { return oracle_; }
  const SimulatorOptions& options() const { return options_; }

 private:
  std::shared_ptr<const OccupancyMap> map_;
  SimulatorOptions options_;
  NavigableReport report_;
  NavigableSpace space_;
  Renderer renderer_;
  LaserScanner scanner_;
  GeodesicOracle oracle_;
};

class Simulator : public Environment {
 public:
  explicit Simulator(const World& world) : world_(world) {}

  Observation Observe() const override;
  void Observe(Observation* out) const;  // reuses the buffers
  StepResult Step(Action action) override;
  Pose2 TruePose() const override { return pose_; }
  void Teleport(const Pose2& pose) override { pose_ = pose; }
  void BeginEpisode(std::uint64_t seed) override {
    SeedActuationNoise(Rng(seed).Derive(kActuationStream).NextU64());
  }
  double GeodesicDistance(const Point2& from, const Point2& to) const override {
    return world_.oracle().Distance(from, to);
  }
  Point2 NextWaypoint(const Point2& from, const Point2& to) const override {
    return world_.oracle().NextWaypoint(from, to);
  }
  bool ProbeAt(const Pose2& pose, double range_m, PoseProbe* probe) const override {
    probe->scan = world_.scanner().Scan(pose, range_m);
    probe->forward_collides = ForwardCollides(pose);
    return true;
  }
  // Would a FORWARD from `pose` hit a wall (the agent's disc, not the scan box)?
  bool ForwardCollides(const Pose2& pose) const;
  const World& world() const { return world_; }
  // The draws of the actuation noise (when on): one seed per trajectory or episode, so that
  // runs are reproducible whatever the threads.
  void SeedActuationNoise(std::uint64_t seed) { noise_ = Rng(seed), sensor_noise_ = Rng(seed).Derive(1); }
  static constexpr std::uint64_t kActuationStream = 0x6e6f697379ULL;  // "noisy"

 private:
  // Does the agent's disc fit all along the straight path from `from` to `to`?
  bool PathFits(const Point2& from, const Point2& to) const;
  StepResult NoisyStep(Action action);
  // A FORWARD's translation to `to` that hit a wall: with sliding, as far as the disc fits and
  // then along the wall for the rest; without, none.
  void SlideToward(const Point2& to);

  const World& world_;
  Pose2 pose_;
  Rng noise_{0};
  mutable Rng sensor_noise_{1};  // the laser's noise: drawn by Observe, which is const to callers
};

}  // namespace o4a::sim
