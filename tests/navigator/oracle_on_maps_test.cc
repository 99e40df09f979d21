// The shortest-path oracle in the simulator, on a built-in map: where the geodesic, planned
// for the agent's disc, threads a gap the laser box never passes. This target links o4a_sim,
// which the navigator's own tests do without.
#include <gtest/gtest.h>

#include <string>

#include "o4a/navigator/baselines.h"
#include "o4a/navigator/evaluation.h"
#include "o4a/navigator/lattice_search.h"
#include "o4a/sim/map_loader.h"
#include "o4a/sim/simulator.h"

namespace o4a::nav {
namespace {

sim::SimulatorOptions SmallViews() {  // the oracle never looks at the images
  sim::SimulatorOptions o;
  o.camera.width = 16;
  o.camera.height = 16;
  return o;
}

// The simulator without its probes of other poses (as a real robot's bridge): the oracle has
// only its one-step detours.
class WithoutProbes : public Environment {
 public:
  explicit WithoutProbes(Environment& env) : env_(env) {}
  Observation Observe() const override { return env_.Observe(); }
  StepResult Step(Action a) override { return env_.Step(a); }
  Pose2 TruePose() const override { return env_.TruePose(); }
  void Teleport(const Pose2& p) override { env_.Teleport(p); }
  double GeodesicDistance(const Point2& a, const Point2& b) const override {
    return env_.GeodesicDistance(a, b);
  }
  Point2 NextWaypoint(const Point2& a, const Point2& b) const override { return env_.NextWaypoint(a, b); }

 private:
  Environment& env_;
};

// lab_scan, by its right-hand obstacle (x 7.2–7.75 m, y ≥ 1.2 m): a speck of unknown map at
// (7.95, 0.8) leaves a gap the geodesic takes and the 0.5 m box does not pass. The oracle's
// detours stepped to and fro between two spots there until the step limit (35 of its 49
// failures on seed 1000).
class LabScanGap : public ::testing::Test {
 protected:
  LabScanGap()
      : world_(sim::LoadMapServerYaml(std::string(O4A_SOURCE_DIR) + "/maps/lab_scan.yaml"), SmallViews(),
               "lab_scan") {}
  EpisodeSpec Spec() const {
    const Pose2 start{8.325, 1.075, -0.6688}, goal{5.875, 1.125, -1.6368};
    return {"easy", start, goal, world_.oracle().Distance(start.position(), goal.position())};
  }
  sim::World world_;
};

TEST_F(LabScanGap, TheOracleWalksRoundTheGapWithProbesOfOtherPoses) {
  sim::Simulator env(world_);
  OraclePolicy oracle;
  const EpisodeResult r = RunEpisode(env, oracle, Spec(), EpisodeOptions{});
  EXPECT_EQ(r.status, NavStatus::kReached);
  EXPECT_DOUBLE_EQ(r.metrics.success, 1.0);
  EXPECT_GT(r.metrics.spl, 0.8);  // one step into the gap, then round it: 3 m against the geodesic's 2.49
  EXPECT_LT(r.steps, 40);
  EXPECT_EQ(r.outcome.collisions, 0);
}

TEST_F(LabScanGap, WithoutThemItsDetoursCycleUntilTheStepLimit) {
  sim::Simulator sim(world_);
  WithoutProbes env(sim);
  OraclePolicy oracle;
  const EpisodeResult r = RunEpisode(env, oracle, Spec(), EpisodeOptions{});
  EXPECT_EQ(r.status, NavStatus::kTimeout);
  EXPECT_DOUBLE_EQ(r.metrics.success, 0.0);
}

// From a cell's centre the geodesic's next waypoint can be the point itself: lab_scan's seed
// 3000 has such a start, with the goal 2.98 m to the west and in sight. The oracle headed east
// (atan2(0, 0)), stepped, turned round, stepped back, until the step limit.
TEST(OracleOnMaps, AWaypointAtTheAgentsOwnPositionDoesNotSendItEast) {
  const sim::World world(sim::LoadMapServerYaml(std::string(O4A_SOURCE_DIR) + "/maps/lab_scan.yaml"),
                         SmallViews(), "lab_scan");
  sim::Simulator env(world);
  const Pose2 start{6.425, 4.125, -1.3032}, goal{3.475, 4.525, 3.1264};
  ASSERT_LT(Distance(env.NextWaypoint(start.position(), goal.position()), start.position()),
            1e-9);  // the case
  OraclePolicy oracle;
  const double d0 = world.oracle().Distance(start.position(), goal.position());
  const EpisodeResult r = RunEpisode(env, oracle, {"easy", start, goal, d0}, EpisodeOptions{});
  EXPECT_EQ(r.status, NavStatus::kReached);
  EXPECT_DOUBLE_EQ(r.metrics.success, 1.0);
  EXPECT_GT(r.metrics.spl, 0.95);  // straight there
  EXPECT_LT(r.steps, 40);  // 8 turns to face west, 12 steps, turns between the two headings either side
}

TEST_F(LabScanGap, TheLatticePathPassesOnlyWhereTheBoxIsFree) {
  sim::Simulator env(world_);
  const Pose2 start{8.209, 0.957, 2.996};  // one of the two spots, facing the gap
  const Point2 goal = Spec().goal.position();
  CollisionChecker box;
  PoseProbe probe;
  ASSERT_TRUE(env.ProbeAt(start, 4.0, &probe));
  ASSERT_TRUE(box.ForwardBlocked(probe.scan));
  const double g0 = env.GeodesicDistance(start.position(), goal);
  const LatticePath path = SearchLatticePath(env, box, start, goal, g0 - 1.0);
  ASSERT_FALSE(path.actions.empty());
  EXPECT_GT(path.expanded, 0);
  // Walked in the simulator, every FORWARD is free by the box and moves; it ends 1 m nearer.
  env.Teleport(start);
  double walked = 0;
  for (Action a : path.actions) {
    if (a == Action::kForward) {
      ASSERT_TRUE(env.ProbeAt(env.TruePose(), 4.0, &probe));
      ASSERT_FALSE(box.ForwardBlocked(probe.scan));
      walked += 0.25;
    }
    ASSERT_FALSE(env.Step(a).collided);
  }
  EXPECT_LE(env.GeodesicDistance(env.TruePose().position(), goal), g0 - 1.0 + 1e-9);
  EXPECT_LT(walked, 2.0);  // 1 m of progress round a speck, not a tour of the lab
}

}  // namespace
}  // namespace o4a::nav
