// The ROS nodes' master-free logic: twists <-> discrete steps, the sensor watchdog, message
// conversions and the decision image.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "o4a/core/rng.h"
#include "o4a/ros/conversions.h"
#include "o4a/ros/decision_image.h"
#include "o4a/ros/motion.h"
#include "o4a/ros/motion_discretisation.h"
#include "o4a/ros/sensor_watchdog.h"

namespace o4a::ros1 {
namespace {

TEST(MotionOptions, DefaultsAreValid) {
  std::string why;
  EXPECT_TRUE(MotionOptions{}.IsValid(&why)) << why;
  MotionOptions bad;
  bad.linear_speed = 0;
  EXPECT_FALSE(bad.IsValid(&why));
  EXPECT_NE(why.find("linear_speed"), std::string::npos);
}

TEST(ActionTwist, MovesOneStepAtTheConfiguredSpeeds) {
  MotionOptions o;
  o.linear_speed = 0.5, o.angular_speed = 1.0;
  const TimedTwist f = ActionTwist(Action::kForward, o);
  EXPECT_DOUBLE_EQ(f.linear, 0.5);
  EXPECT_DOUBLE_EQ(f.angular, 0.0);
  EXPECT_DOUBLE_EQ(f.linear * f.duration_s, 0.25);
  const TimedTwist l = ActionTwist(Action::kRotateLeft, o), r = ActionTwist(Action::kRotateRight, o);
  EXPECT_NEAR(l.angular * l.duration_s, DegToRad(15.0), 1e-12);
  EXPECT_NEAR(r.angular * r.duration_s, -DegToRad(15.0), 1e-12);
  EXPECT_DOUBLE_EQ(ActionTwist(Action::kStop, o).duration_s, 0.0);
}

// Drives `action` as the navigator does (timed twist, then a stop) through the integrator at
// `rate` Hz, the twist lasting `stretch` times its nominal duration (delivery jitter).
std::vector<Action> Integrate(Action action, double rate, double stretch) {
  const MotionOptions o;
  TwistIntegrator integrator(o);
  const TimedTwist t = ActionTwist(action, o);
  std::vector<Action> steps;
  const int ticks = static_cast<int>(std::lround(t.duration_s * stretch * rate));
  for (int k = 0; k < ticks; ++k) integrator.Feed(t.linear, t.angular, 1.0 / rate, &steps);
  integrator.Feed(0, 0, 1.0 / rate, &steps);
  return steps;
}

TEST(TwistIntegrator, ATimedTwistIsExactlyOneStepDespiteJitter) {
  for (const Action a : {Action::kForward, Action::kRotateLeft, Action::kRotateRight})
    for (const double stretch : {0.6, 0.9, 1.0, 1.1, 1.4})
      for (const double rate : {30.0, 100.0}) {
        const std::vector<Action> steps = Integrate(a, rate, stretch);
        ASSERT_EQ(steps.size(), 1u) << ActionName(a) << " stretch " << stretch << " rate " << rate;
        EXPECT_EQ(steps[0], a);
      }
}

TEST(TwistIntegrator, LongMotionsAreSeveralStepsAndSmallOnesNone) {
  const MotionOptions o;
  TwistIntegrator integrator(o);
  std::vector<Action> steps;
  integrator.Feed(0.5, 0.0, 1.1, &steps);  // 0.55 m: two steps done, 0.05 m pending
  EXPECT_EQ(steps, (std::vector<Action>{Action::kForward, Action::kForward}));
  EXPECT_NEAR(integrator.pending_distance(), 0.05, 1e-9);
  integrator.Feed(0, 0, 0.01, &steps);  // under half a step: dropped at the stop
  EXPECT_EQ(steps.size(), 2u);
  EXPECT_EQ(integrator.pending_distance(), 0.0);
  integrator.Feed(-0.5, 0.0, 1.0, &steps);  // backwards has no discrete action
  integrator.Feed(0, 0, 0.01, &steps);
  EXPECT_EQ(steps.size(), 2u);
}

TEST(SensorWatchdog, NamesTheSilentStreams) {
  SensorWatchdog w({"front", "back", "scan"}, 1.0);
  std::string why;
  w.Arm(10.0);
  EXPECT_TRUE(w.AllFresh(10.5, &why)) << why;  // within the grace after Arm
  EXPECT_FALSE(w.AllFresh(11.5, &why));
  EXPECT_NE(why.find("front never received"), std::string::npos) << why;
  w.Heard(0, 11.0), w.Heard(1, 11.0), w.Heard(2, 11.0);
  EXPECT_TRUE(w.AllFresh(11.9, &why)) << why;
  w.Heard(0, 12.5), w.Heard(2, 12.5);
  EXPECT_FALSE(w.AllFresh(12.6, &why));
  EXPECT_EQ(why.find("front"), std::string::npos) << why;
  EXPECT_NE(why.find("back silent for 1.60 s"), std::string::npos) << why;
}

TEST(Conversions, ImagesRoundTripAndBgrIsSwapped) {
  Image img(4, 3);
  for (size_t i = 0; i < img.rgb.size(); ++i) img.rgb[i] = static_cast<std::uint8_t>(i * 7);
  std_msgs::Header h;
  h.frame_id = "cam";
  sensor_msgs::Image msg = ToRosImage(img, h);
  EXPECT_EQ(msg.encoding, "rgb8");
  EXPECT_EQ(msg.step, 12u);
  Image back;
  std::string why;
  ASSERT_TRUE(FromRosImage(msg, 0, 0, &back, &why)) << why;
  EXPECT_EQ(back.rgb, img.rgb);
  msg.encoding = "bgr8";
  ASSERT_TRUE(FromRosImage(msg, 4, 3, &back, &why)) << why;
  EXPECT_EQ(back.pixel(1, 2)[0], img.pixel(1, 2)[2]);
  EXPECT_EQ(back.pixel(1, 2)[2], img.pixel(1, 2)[0]);
  msg.encoding = "16UC1";
  EXPECT_FALSE(FromRosImage(msg, 0, 0, &back, &why));
  EXPECT_NE(why.find("16UC1"), std::string::npos);
  msg.encoding = "rgb8";
  msg.data.resize(20);
  EXPECT_FALSE(FromRosImage(msg, 0, 0, &back, &why));
}

TEST(Conversions, ImagesAreResizedByAreaAveraging) {
  sensor_msgs::Image msg;
  msg.width = 4, msg.height = 4, msg.encoding = "mono8", msg.step = 4;
  msg.data = {0, 100, 0, 0, 100, 200, 0, 0, 50, 50, 10, 10, 50, 50, 10, 10};
  Image out;
  std::string why;
  ASSERT_TRUE(FromRosImage(msg, 2, 2, &out, &why)) << why;
  ASSERT_EQ(out.width, 2);
  EXPECT_EQ(out.pixel(0, 0)[0], 100);  // (0 + 100 + 100 + 200) / 4
  EXPECT_EQ(out.pixel(0, 0)[1], 100);  // mono: every channel
  EXPECT_EQ(out.pixel(1, 1)[2], 10);
  EXPECT_EQ(out.pixel(0, 1)[0], 50);
}

TEST(Conversions, InvalidRangesAreNoReturn) {
  sensor_msgs::LaserScan msg;
  msg.angle_min = -1.0f, msg.angle_increment = 0.5f, msg.range_min = 0.1f, msg.range_max = 4.0f;
  msg.ranges = {1.5f, std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(), 0.0f,
                9.0f};
  const LaserScan s = FromRosScan(msg);
  EXPECT_EQ(s.ranges, (std::vector<float>{1.5f, 4.0f, 4.0f, 4.0f, 4.0f}));
  EXPECT_DOUBLE_EQ(s.angle_min, -1.0);
  const sensor_msgs::LaserScan again = ToRosScan(s, {});
  EXPECT_FLOAT_EQ(again.angle_max, 1.0f);
  EXPECT_EQ(again.ranges, s.ranges);
}

nav::Decision SampleDecision() {
  nav::Decision d;
  d.action = Action::kRotateLeft;
  d.goal_distance = 4.25;
  d.why = "test";
  const double inf = std::numeric_limits<double>::infinity();
  d.candidates = {{Action::kForward, true, 0, 0, inf},
                  {Action::kRotateLeft, false, 2.0, 0.5, 2.5},
                  {Action::kRotateRight, false, 4.0, 1.0, 5.0}};
  return d;
}

TEST(Conversions, FeedbackCarriesEveryCandidate) {
  const auto f = ToFeedback(SampleDecision(), 7);
  EXPECT_EQ(f.steps, 7);
  EXPECT_EQ(f.action, 2);
  EXPECT_EQ(f.action_name, std::string(ActionName(Action::kRotateLeft)));
  ASSERT_EQ(f.candidate_potentials.size(), 3u);
  EXPECT_TRUE(std::isinf(f.candidate_potentials[0]));
  EXPECT_DOUBLE_EQ(f.candidate_potentials[1], 2.5);
  EXPECT_DOUBLE_EQ(f.candidate_attractor[2], 4.0);
  EXPECT_DOUBLE_EQ(f.candidate_repulsor[2], 1.0);
  EXPECT_EQ(f.candidate_actions[2], 3);
}

TEST(DecisionImage, ViewsInTheirTilesAndBarsByPotential) {
  Image red(8, 8), blue(8, 8);
  for (int v = 0; v < 8; ++v)
    for (int u = 0; u < 8; ++u) red.pixel(u, v)[0] = 255, blue.pixel(u, v)[2] = 255;
  const Image out = RenderDecision(red, blue, blue, red, SampleDecision(), 30);
  ASSERT_EQ(out.width, 90);
  ASSERT_EQ(out.height, 60);
  EXPECT_EQ(out.pixel(5, 5)[0], 255);    // current front
  EXPECT_EQ(out.pixel(35, 5)[2], 255);   // current back
  EXPECT_EQ(out.pixel(5, 35)[2], 255);   // goal front
  EXPECT_EQ(out.pixel(35, 35)[0], 255);  // goal back
  // Bars 10 px wide from x = 60: the masked FORWARD full and red, the chosen LEFT green at
  // half the height of RIGHT's (2.5 vs 5.0).
  const auto column_height = [&](int x) {
    int h = 0;
    for (int y = 0; y < 60; ++y) h += out.pixel(x, y)[0] + out.pixel(x, y)[1] + out.pixel(x, y)[2] > 0;
    return h;
  };
  EXPECT_EQ(out.pixel(65, 10)[0], 210);
  EXPECT_EQ(column_height(65), 56);
  EXPECT_EQ(out.pixel(75, 59)[1], 200);
  EXPECT_EQ(column_height(75), 28);
  EXPECT_EQ(column_height(85), 56);
}

// A recording of `actions` driven as the navigator and o4a_wander_node drive them: each a
// timed twist, a stop, a pause. Commands as (time, twist); the true step times in `ends`.
std::vector<TwistSample> DriveCommands(const std::vector<Action>& actions, const MotionOptions& o,
                                       double pause, std::vector<double>* ends) {
  std::vector<TwistSample> commands;
  double t = 1.0;
  for (const Action a : actions) {
    const TimedTwist tw = ActionTwist(a, o);
    commands.push_back({t, tw.linear, tw.angular});
    t += tw.duration_s * 1.03;  // delivery jitter: the stop comes a little late
    commands.push_back({t, 0.0, 0.0});
    ends->push_back(t);
    t += pause;
  }
  return commands;
}

const std::vector<Action> kDriven = {Action::kForward,    Action::kForward,     Action::kRotateLeft,
                                     Action::kRotateLeft, Action::kForward,     Action::kRotateRight,
                                     Action::kForward,    Action::kRotateRight, Action::kForward};

TEST(StepsFromCommands, RecoversTheDrivenActionsAtTheirTimes) {
  MotionOptions o;
  std::vector<double> ends;
  const auto steps = StepsFromCommands(DriveCommands(kDriven, o, 0.3, &ends), o, 0.5);
  ASSERT_EQ(steps.size(), kDriven.size());
  for (size_t k = 0; k < steps.size(); ++k) {
    EXPECT_EQ(steps[k].action, kDriven[k]) << k;
    EXPECT_NEAR(steps[k].t, ends[k], 0.05) << k;  // near the end of its twist, not in the pause
  }
}

TEST(StepsFromCommands, AStaleCommandIsAStop) {
  MotionOptions o;
  // One FORWARD command and nothing after it: the robot moves for the timeout only (0.2 s at
  // 0.5 m/s = 0.1 m, under half a step), so no step is taken.
  EXPECT_TRUE(StepsFromCommands({{0.0, 0.5, 0.0}}, o, 0.2).empty());
  // Held 0.6 s: one whole step (0.25 m) and 0.05 m dropped at the stop.
  const auto steps = StepsFromCommands({{0.0, 0.5, 0.0}}, o, 0.6);
  ASSERT_EQ(steps.size(), 1u);
  EXPECT_EQ(steps[0].action, Action::kForward);
}

// Odometry of the driven actions: the exact jumps of o4a_sim_node, or continuous motion with
// jitter sampled at 30 Hz.
std::vector<OdometrySample> Odometry(const std::vector<Action>& actions, bool continuous, Rng* rng) {
  const MotionOptions o;
  std::vector<OdometrySample> odom;
  Pose2 p{2.0, -1.0, 3.0};
  double t = 0.0;
  odom.push_back({t, p});
  for (const Action a : actions) {
    const int samples = continuous ? 15 : 1;
    const Pose2 from = p;
    for (int i = 1; i <= samples; ++i) {
      const double f = static_cast<double>(i) / samples;
      Pose2 q = from;
      if (a == Action::kForward) {
        q.x += f * o.forward_step_m * std::cos(from.theta);
        q.y += f * o.forward_step_m * std::sin(from.theta);
      } else {
        q.theta =
            WrapAngle(from.theta + (a == Action::kRotateLeft ? 1 : -1) * f * DegToRad(o.rotate_step_deg));
      }
      if (continuous)
        q.x += 0.003 * rng->Normal(), q.y += 0.003 * rng->Normal(), q.theta += 0.005 * rng->Normal();
      t += 1.0 / 30;
      odom.push_back({t, q});
      if (i == samples) p = q;
    }
    for (int i = 0; i < 10; ++i) odom.push_back({t += 1.0 / 30, p});  // standing still: no step
  }
  return odom;
}

TEST(StepsFromOdometry, RecoversTheDrivenActionsFromJumpsAndFromContinuousMotion) {
  Rng rng(3);
  for (const bool continuous : {false, true}) {
    const auto steps = StepsFromOdometry(Odometry(kDriven, continuous, &rng), MotionOptions{});
    ASSERT_EQ(steps.size(), kDriven.size()) << continuous;
    for (size_t k = 0; k < steps.size(); ++k)
      EXPECT_EQ(steps[k].action, kDriven[k]) << k << " " << continuous;
  }
}

TEST(StepsFromOdometry, BackingUpIsUndoneBeforeForwardCounts) {
  // 0.25 m back, then 0.5 m forward: one FORWARD (back to the start, then one step on).
  std::vector<OdometrySample> odom;
  for (int i = 0; i <= 10; ++i) odom.push_back({0.1 * i, {-0.025 * i, 0.0, 0.0}});
  for (int i = 1; i <= 20; ++i) odom.push_back({1.0 + 0.1 * i, {-0.25 + 0.025 * i, 0.0, 0.0}});
  const auto steps = StepsFromOdometry(odom, MotionOptions{});
  ASSERT_EQ(steps.size(), 1u);
  EXPECT_EQ(steps[0].action, Action::kForward);
}

TEST(PairStepsWithFrames, TakesTheFrameMidwayBetweenStepsAndCutsWhereNoneIs) {
  std::vector<double> frames;
  for (int i = 0; i <= 100; ++i) frames.push_back(0.05 * i);  // 20 Hz over 5 s
  // Steps at 1.0, 2.0 and 2.02 s (no frame between the last two), 3.0 s.
  const std::vector<TimedStep> steps = {{1.0, Action::kForward},
                                        {2.0, Action::kRotateLeft},
                                        {2.02, Action::kForward},
                                        {3.0, Action::kRotateRight}};
  const auto trajectories = PairStepsWithFrames(steps, frames, 0.0, 5.0);
  ASSERT_EQ(trajectories.size(), 2u);
  // Before the first step (mid 0.5 s), between 1 and 2 (1.5 s); then cut.
  EXPECT_EQ(trajectories[0].frames, (std::vector<std::int64_t>{10, 30}));
  EXPECT_EQ(trajectories[0].actions, (std::vector<std::int8_t>{1, kNoAction}));
  EXPECT_EQ(trajectories[0].states, (std::vector<std::int64_t>{0, 1}));
  // After 2.02 (mid 2.51 s: frame 50 at 2.50), after 3.0 (mid 4.0 s).
  EXPECT_EQ(trajectories[1].frames, (std::vector<std::int64_t>{50, 80}));
  EXPECT_EQ(trajectories[1].actions, (std::vector<std::int8_t>{3, kNoAction}));
  EXPECT_EQ(trajectories[1].states, (std::vector<std::int64_t>{3, 4}));
  // No step: one state, a trajectory of one frame, dropped.
  EXPECT_TRUE(PairStepsWithFrames({}, frames, 0.0, 5.0).empty());
}

}  // namespace
}  // namespace o4a::ros1
