#include "o4a/sim/simulator.h"

#include <gtest/gtest.h>

#include <cmath>

#include "o4a/core/collision_checker.h"
#include "o4a/core/config.h"
#include "o4a/core/errors.h"
#include "sim/sim_test_util.h"

namespace o4a::sim {
namespace {

TEST(Simulator, DefaultOptionsAreValidAndComeFromConfig) {
  std::string why;
  EXPECT_TRUE(SimulatorOptions{}.IsValid(&why)) << why;
  const Config c = Config::FromString("sim:\n  image_width: 96\n  forward_step_m: 0.5\n", "t");
  const auto o = SimulatorOptions::FromConfig(c);
  EXPECT_EQ(o.camera.width, 96);
  EXPECT_DOUBLE_EQ(o.forward_step_m, 0.5);
  EXPECT_THROW(SimulatorOptions::FromConfig(Config::FromString("sim:\n  agent_radius_m: -1\n", "t")),
               InputError);
}

TEST(Simulator, ActionsMoveAndTurnByThePaperSteps) {
  const World world(test::Room(6.0, 4.0), SimulatorOptions{}, "room");
  Simulator sim(world);
  sim.Teleport({2.0, 2.0, 0.0});
  EXPECT_FALSE(sim.Step(Action::kForward).collided);
  EXPECT_NEAR(sim.TruePose().x, 2.25, 1e-12);
  sim.Step(Action::kRotateLeft);
  EXPECT_NEAR(sim.TruePose().theta, DegToRad(15), 1e-12);
  sim.Step(Action::kRotateRight);
  sim.Step(Action::kRotateRight);
  EXPECT_NEAR(sim.TruePose().theta, DegToRad(-15), 1e-12);
  const Pose2 before = sim.TruePose();
  sim.Step(Action::kStop);
  EXPECT_EQ(sim.TruePose().x, before.x);
}

TEST(Simulator, ForwardIntoAWallDoesNotMoveAndCountsAsCollision) {
  const World world(test::Room(6.0, 4.0), SimulatorOptions{}, "room");
  Simulator sim(world);
  sim.Teleport({5.6, 2.0, 0.0});  // 0.4 m from the wall: 0.22 m of room for the disc
  EXPECT_TRUE(sim.Step(Action::kForward).collided);
  EXPECT_DOUBLE_EQ(sim.TruePose().x, 5.6);
  sim.Teleport({5.3, 2.0, 0.0});  // 0.7 m: two steps fit (the disc ends 0.02 m short of the wall)
  EXPECT_FALSE(sim.Step(Action::kForward).collided);
  EXPECT_FALSE(sim.Step(Action::kForward).collided);
  EXPECT_NEAR(sim.TruePose().x, 5.8, 1e-12);
  EXPECT_TRUE(sim.Step(Action::kForward).collided);
  EXPECT_NEAR(sim.TruePose().x, 5.8, 1e-12);
}

TEST(Simulator, ScanMeasuresWallsAndFeedsTheCollisionChecker) {
  const World world(test::Room(6.0, 4.0), SimulatorOptions{}, "room");
  Simulator sim(world);
  sim.Teleport({5.6, 2.0, 0.0});
  const Observation near = sim.Observe();
  ASSERT_EQ(near.scan.ranges.size(), 181u);
  EXPECT_NEAR(near.scan.ranges[90], 0.4, 0.051);   // beam 90 looks straight ahead
  EXPECT_NEAR(near.scan.ranges[180], 2.0, 0.051);  // beam 180 looks left (+y)
  const CollisionChecker checker;
  EXPECT_TRUE(checker.ForwardBlocked(near.scan));
  sim.Teleport({3.0, 2.0, 0.0});
  EXPECT_FALSE(checker.ForwardBlocked(sim.Observe().scan));
  EXPECT_EQ(near.front.width, 64);
  EXPECT_EQ(near.back.height, 64);
}

}  // namespace
}  // namespace o4a::sim
