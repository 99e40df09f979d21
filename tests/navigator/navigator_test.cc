// The O4A navigator, its baselines and the metrics, on a world with known answers. This
// target links the navigator without o4a_sim: the deployment API needs no simulator.
#include "o4a/navigator/navigator.h"

#include <gtest/gtest.h>

#include <cmath>

#include "fake_world.h"
#include "o4a/core/config.h"
#include "o4a/core/errors.h"
#include "o4a/navigator/baselines.h"
#include "o4a/navigator/calibration.h"
#include "o4a/navigator/evaluation.h"
#include "o4a/navigator/goal_coverage.h"
#include "o4a/navigator/graph_attractor.h"
#include "o4a/navigator/metrics.h"

namespace o4a::nav {
namespace {

using test::FakeWorld;
using test::PoseLatent;

NavigatorOptions MetricOptions() {  // thresholds in the fake model's units (metres)
  NavigatorOptions o;
  o.stop_threshold = 0.3;
  o.repulsor_radius = 0.3;
  return o;
}

TEST(Navigator, DefaultOptionsAreValidAndArePapers) {
  NavigatorOptions o;
  std::string why;
  EXPECT_TRUE(o.IsValid(&why)) << why;
  EXPECT_EQ(o.buffer_size, 500);
  EXPECT_DOUBLE_EQ(o.repulsor_radius, 2.5);
  EXPECT_DOUBLE_EQ(o.stop_threshold, 3.5);
  o.attractor = o.repulsor = false;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_TRUE(GraphPolicyOptions{}.IsValid(&why));
}

TEST(Navigator, StopsOnlyWithinTheThreshold) {
  auto model = std::make_shared<PoseLatent>();
  Navigator nav(model, MetricOptions());
  nav.ResetWithGoalEmbedding(model->FromPose({5, 5, 0}));
  const Decision near = nav.Decide(model->FromPose({5.2, 5, 0}), false);
  EXPECT_EQ(near.action, Action::kStop);
  EXPECT_EQ(near.status, NavStatus::kReached);
  EXPECT_NEAR(near.goal_distance, 0.2, 1e-6);
  const Decision far = nav.Decide(model->FromPose({6, 5, kPi}), false);
  EXPECT_NE(far.action, Action::kStop);
  EXPECT_EQ(far.status, NavStatus::kRunning);
  EXPECT_EQ(far.action, Action::kForward);  // facing the goal: forward lowers p+ by 0.25
  ASSERT_EQ(far.candidates.size(), 3u);
  EXPECT_NEAR(far.candidates[0].attractor, 0.75, 1e-5);
  EXPECT_NEAR(far.candidates[1].attractor, 1.0, 1e-5);
}

TEST(Navigator, StepUnitsScaleTheThresholdsByTheLearnedStep) {
  auto model = std::make_shared<PoseLatent>();
  NavigatorOptions o;
  o.distance_unit = DistanceUnit::kStep;
  o.margin_pos = 1.0;
  o.stop_threshold = 1.2;  // steps: 0.3 in this model, whose one step forward is 0.25
  o.repulsor_radius = 2.0;
  EXPECT_THROW(Navigator(model, o), InputError);  // no recorded step distance
  model->step_distance_ = 0.25;
  Navigator nav(model, o);
  EXPECT_NEAR(nav.stop_threshold(), 0.3, 1e-12);
  EXPECT_NEAR(nav.repulsor_radius(), 0.5, 1e-12);
  nav.ResetWithGoalEmbedding(model->FromPose({5, 5, 0}));
  EXPECT_EQ(nav.Decide(model->FromPose({5.2, 5, 0}), false).action, Action::kStop);
  EXPECT_NE(nav.Decide(model->FromPose({5.4, 5, 0}), false).action, Action::kStop);
  // Margin units (the paper) take the numbers as d_h whatever the model's step.
  o.distance_unit = DistanceUnit::kMargin;
  EXPECT_NEAR(Navigator(model, o).stop_threshold(), 1.2, 1e-12);
  EXPECT_EQ(NavigatorOptions::FromConfig(Config::FromString("nav:\n  distance_unit: step\n", "c.yaml"))
                .distance_unit,
            DistanceUnit::kStep);
  EXPECT_THROW(NavigatorOptions::FromConfig(Config::FromString("nav:\n  distance_unit: metres\n", "c.yaml")),
               InputError);
}

TEST(Navigator, TheIkStopRuleIsAnOption) {
  auto model = std::make_shared<PoseLatent>();
  NavigatorOptions o = MetricOptions();
  o.stop_threshold = 0.1;
  Navigator plain(model, o);
  o.stop_on_ik_connected = true;
  Navigator with_ik(model, o);
  for (Navigator* n : {&plain, &with_ik}) n->ResetWithGoalEmbedding(model->FromPose({5, 5, 0}));
  const auto x = model->FromPose({5.2, 5, 0});  // d_h 0.2 > 0.1, but f† says connected (< 0.3)
  EXPECT_NE(plain.Decide(x, false).action, Action::kStop);
  EXPECT_EQ(with_ik.Decide(x, false).action, Action::kStop);
}

TEST(Navigator, StopDescentStepsOnWhileAWaypointIsNearerTheGoal) {
  auto model = std::make_shared<PoseLatent>();
  NavigatorOptions o = MetricOptions();
  Navigator plain(model, o);
  o.stop_descent_steps = 1;
  o.stop_descent_margin = 0.1;
  Navigator descent(model, o);
  for (Navigator* n : {&plain, &descent}) n->ResetWithGoalEmbedding(model->FromPose({5, 5, 0}));
  const auto rim = model->FromPose({4.8, 5, 0});  // d_h 0.2 < 0.3; FORWARD's waypoint at 0.05
  EXPECT_EQ(plain.Decide(rim, false).action, Action::kStop);
  const Decision first = descent.Decide(rim, false);
  EXPECT_EQ(first.action, Action::kForward) << first.why;
  EXPECT_EQ(first.status, NavStatus::kRunning);
  EXPECT_NE(first.why.find("first"), std::string::npos) << first.why;
  const Decision spent = descent.Decide(rim, false);  // the episode's one step is taken
  EXPECT_EQ(spent.action, Action::kStop);
  EXPECT_NE(spent.why.find("after 1 step"), std::string::npos) << spent.why;

  descent.ResetWithGoalEmbedding(model->FromPose({5, 5, 0}));  // Reset restores the budget
  EXPECT_EQ(descent.Decide(rim, true).action, Action::kStop);  // FORWARD blocked; turns gain < 0.1
  EXPECT_EQ(descent.Decide(rim, false).action, Action::kForward);
  EXPECT_EQ(descent.Decide(model->FromPose({5.05, 5, 0}), false).action, Action::kStop);  // at the bottom

  o.stop_descent_steps = -1;
  std::string why;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("stop_descent_steps"), std::string::npos);
}

TEST(Navigator, StopsAtTheGoalSeenTheOtherWayRoundWhenAsked) {
  auto model = std::make_shared<PoseLatent>(/*heading_scale=*/1.0);
  FakeWorld world;
  world.Teleport({5, 5, 0});
  const Observation goal = world.Observe();
  NavigatorOptions o = MetricOptions();
  Navigator plain(model, o);
  o.stop_on_reversed_goal = true;
  Navigator reversed(model, o);
  for (Navigator* n : {&plain, &reversed}) n->Reset(goal.front, goal.back);
  const auto facing_back = model->FromPose({5.05, 5, kPi});  // d_h 2 to the goal, 0.05 to it reversed
  EXPECT_NE(plain.Decide(facing_back, false).action, Action::kStop);
  const Decision d = reversed.Decide(facing_back, false);
  EXPECT_EQ(d.action, Action::kStop);
  EXPECT_NE(d.why.find("other way round"), std::string::npos) << d.why;
  EXPECT_NE(reversed.Decide(model->FromPose({5.05, 5, kPi / 2}), false).action,
            Action::kStop);  // side-on: no
  // A goal given as an embedding has no views to swap: the plain rule only.
  reversed.ResetWithGoalEmbedding(model->FromPose({5, 5, 0}));
  EXPECT_NE(reversed.Decide(facing_back, false).action, Action::kStop);
}

TEST(Navigator, BufferHoldsVisitedOrPredictedStatesUpToItsSize) {
  auto model = std::make_shared<PoseLatent>();
  NavigatorOptions o = MetricOptions();
  o.buffer_size = 3;
  Navigator visited(model, o);
  o.buffer_predicted = true;
  Navigator predicted(model, o);
  for (Navigator* n : {&visited, &predicted}) n->ResetWithGoalEmbedding(model->FromPose({9, 5, 0}));
  for (int i = 0; i < 5; ++i) {
    const auto x = model->FromPose({1.0 + i, 5, 0});
    visited.Decide(x, false);
    predicted.Decide(x, false);
  }
  ASSERT_EQ(visited.buffer().size(), 3u);
  EXPECT_FLOAT_EQ(visited.buffer().back()[0], 5.0f);     // the last visited state
  EXPECT_FLOAT_EQ(visited.buffer().front()[0], 3.0f);    // the oldest ones dropped
  EXPECT_FLOAT_EQ(predicted.buffer().back()[0], 5.25f);  // f(x, FORWARD) of the last one
}

TEST(Navigator, RepulsorsPushAwayFromVisitedStates) {
  auto model = std::make_shared<PoseLatent>(0.0);  // heading-blind, as if rotations did not matter
  NavigatorOptions o = MetricOptions();
  o.attractor = false;  // only p−: the navigator should avoid where it has been
  o.repulsor_radius = 1.0;
  Navigator nav(model, o);
  nav.ResetWithGoalEmbedding(model->FromPose({9, 9, 0}));
  nav.Decide(model->FromPose({5.5, 5, 0}), false);  // visited just ahead
  nav.Decide(model->FromPose({5.25, 5, 0}), false);
  // From (5, 5): FORWARD lands on a visited state (repulsion 1 + 0.75 + 0.75, the current
  // state being in B as in Algorithm 1); turning stays put (0.5 + 0.75 + 1).
  const Decision d = nav.Decide(model->FromPose({5, 5, 0}), false);
  EXPECT_NEAR(d.candidates[0].repulsor, 2.5, 1e-5);
  EXPECT_NEAR(d.candidates[1].repulsor, 2.25, 1e-5);
  EXPECT_NE(d.action, Action::kForward);
  EXPECT_GT(d.candidates[0].repulsor, d.candidates[1].repulsor);
}

TEST(Navigator, CollisionMaskNeverDrivesIntoAWall) {
  auto model = std::make_shared<PoseLatent>();
  Navigator nav(model, MetricOptions());
  nav.ResetWithGoalEmbedding(model->FromPose({9, 5, 0}));
  const Decision d = nav.Decide(model->FromPose({5, 5, 0}), /*forward_blocked=*/true);
  EXPECT_NE(d.action, Action::kForward);
  EXPECT_TRUE(d.candidates[0].collides);
  EXPECT_TRUE(std::isinf(d.candidates[0].total));
  // Through the robot API: the laser decides.
  FakeWorld world;
  world.Teleport({9.7, 5, 0});  // facing the wall 0.3 m away
  const Observation obs = world.Observe();
  nav.Reset(test::EncodePose({9.9, 5, 0}), test::EncodePose({9.9, 5, 0}));
  EXPECT_NE(nav.Act(obs.front, obs.back, obs.scan).action, Action::kForward);
}

TEST(Navigator, ReportsBlockedAfterAFullTurnAgainstWalls) {
  auto model = std::make_shared<PoseLatent>();
  Navigator nav(model, MetricOptions());
  nav.ResetWithGoalEmbedding(model->FromPose({9, 5, 0}));
  NavStatus last = NavStatus::kRunning;
  for (int i = 0; i < 24; ++i) {
    EXPECT_EQ(last, NavStatus::kRunning) << i;
    last = nav.Decide(model->FromPose({5, 5, 0.1 * i}), true).status;
  }
  EXPECT_EQ(last, NavStatus::kBlocked);
  EXPECT_EQ(nav.Decide(model->FromPose({5, 5, 0}), false).status, NavStatus::kRunning);
}

TEST(Navigator, NanIsAnErrorNotAPick) {
  auto model = std::make_shared<PoseLatent>();
  Navigator nav(model, MetricOptions());
  Embedding bad = model->FromPose({1, 1, 0});
  bad[1] = std::nanf("");
  EXPECT_THROW(nav.ResetWithGoalEmbedding(bad), NumericalError);
  nav.ResetWithGoalEmbedding(model->FromPose({9, 9, 0}));
  EXPECT_THROW(nav.Decide(bad, false), NumericalError);
  model->attractor_nan_ = true;
  EXPECT_THROW(nav.Decide(model->FromPose({1, 1, 0}), false), NumericalError);
}

TEST(Metrics, HandMadeTrajectories) {
  // The shortest path walked and stopped on: SPL = 1.
  EpisodeMetrics m = ComputeMetrics({4.0, 4.0, 0.1, 0.1, true, 0});
  EXPECT_DOUBLE_EQ(m.success, 1.0);
  EXPECT_DOUBLE_EQ(m.spl, 1.0);
  EXPECT_DOUBLE_EQ(m.cft, 1.0);
  EXPECT_NEAR(m.soft_spl, 1.0 - 0.1 / 4.0, 1e-12);
  // Twice as long a path: SPL = 0.5.
  m = ComputeMetrics({4.0, 8.0, 0.5, 0.5, true, 2});
  EXPECT_DOUBLE_EQ(m.spl, 0.5);
  EXPECT_DOUBLE_EQ(m.collisions, 2.0);
  EXPECT_DOUBLE_EQ(m.cft, 0.0);
  // Passed by the goal but stopped 3 m away: a failure with SPL 0, yet SSR 1.
  m = ComputeMetrics({4.0, 6.0, 3.0, 0.5, true, 0});
  EXPECT_DOUBLE_EQ(m.success, 0.0);
  EXPECT_DOUBLE_EQ(m.spl, 0.0);
  EXPECT_DOUBLE_EQ(m.ssr, 1.0);
  EXPECT_NEAR(m.soft_spl, (1.0 - 3.0 / 4.0) * 4.0 / 6.0, 1e-12);
  EXPECT_DOUBLE_EQ(m.dtg, 3.0);
  // Near the goal but never called STOP: not a success.
  m = ComputeMetrics({4.0, 4.0, 0.2, 0.2, false, 0});
  EXPECT_DOUBLE_EQ(m.success, 0.0);
  EXPECT_DOUBLE_EQ(m.ssr, 1.0);
  const MetricSummary s =
      Summarise({ComputeMetrics({4, 4, 0.1, 0.1, true, 0}), ComputeMetrics({4, 4, 3, 3, true, 0})});
  EXPECT_EQ(s.episodes, 2);
  EXPECT_DOUBLE_EQ(s.sr.mean, 0.5);
  EXPECT_NEAR(s.sr.ci95, 1.96 * std::sqrt(0.5 / 2), 1e-12);
}

TEST(Metrics, EveryEpisodeEndsOneWay) {
  auto outcome = [](double final_m, double min_m, bool stopped) {
    EpisodeOutcome o{4.0, 5.0, final_m, min_m, stopped, 0};
    o.decisions = 10;
    o.turns = 4;
    return o;
  };
  struct Case {
    EpisodeOutcome o;
    double success, stop_near, stop_far, missed_stop, lost;
  };
  const std::vector<Case> cases = {
      {outcome(0.5, 0.5, true), 1, 0, 0, 0, 0},   // stopped at the goal
      {outcome(1.5, 0.5, true), 0, 1, 0, 0, 0},   // stopped a little short: the stop rule's near miss
      {outcome(2.0, 2.0, true), 0, 1, 0, 0, 0},   // 2 m is still near (twice the success distance)
      {outcome(3.0, 0.5, true), 0, 0, 1, 0, 0},   // stopped at a look-alike after passing the goal
      {outcome(3.0, 0.5, false), 0, 0, 0, 1, 0},  // passed within 1 m, never stopped
      {outcome(3.0, 3.0, false), 0, 0, 0, 0, 1},  // never near, never stopped
  };
  for (const auto& c : cases) {
    const EpisodeMetrics m = ComputeMetrics(c.o);
    EXPECT_DOUBLE_EQ(m.success, c.success);
    EXPECT_DOUBLE_EQ(m.stop_near, c.stop_near);
    EXPECT_DOUBLE_EQ(m.stop_far, c.stop_far);
    EXPECT_DOUBLE_EQ(m.missed_stop, c.missed_stop);
    EXPECT_DOUBLE_EQ(m.lost, c.lost);
    EXPECT_DOUBLE_EQ(m.turn_share, 0.4);
    EXPECT_TRUE(std::isnan(m.forward_masked_share));  // no candidates were scored
  }
  // The masked share averages only over the episodes that scored candidates.
  EpisodeOutcome scored = outcome(0.5, 0.5, true);
  scored.scored_decisions = 8;
  scored.forward_masked = 2;
  const MetricSummary s = Summarise({ComputeMetrics(scored), ComputeMetrics(outcome(3.0, 3.0, false))});
  EXPECT_DOUBLE_EQ(s.forward_masked_share.mean, 0.25);
  EXPECT_DOUBLE_EQ(s.lost.mean, 0.5);
  EXPECT_DOUBLE_EQ(s.turn_share.mean, 0.4);
  EXPECT_TRUE(std::isnan(Summarise({ComputeMetrics(outcome(0.5, 0.5, true))}).forward_masked_share.mean));
}

TEST(Evaluation, OracleFollowsTheShortestPathWithSplNearOne) {
  FakeWorld world;
  OraclePolicy oracle;
  const EpisodeSpec spec{"medium", {2, 2, 0}, {2, 6, 0}, 4.0};
  const EpisodeResult r = RunEpisode(world, oracle, spec, EpisodeOptions{});
  EXPECT_EQ(r.status, NavStatus::kReached);
  EXPECT_DOUBLE_EQ(r.metrics.success, 1.0);
  EXPECT_DOUBLE_EQ(r.metrics.spl, 1.0);  // 6 turns then 16 steps of exactly 0.25 m
  EXPECT_EQ(r.steps, 6 + 16);
  EXPECT_EQ(r.outcome.collisions, 0);
  EXPECT_EQ(r.outcome.decisions, 6 + 16 + 1);  // and the STOP
  EXPECT_EQ(r.outcome.turns, 6);
  EXPECT_EQ(r.outcome.scored_decisions, 0);  // the oracle scores no candidates
}

TEST(Evaluation, O4aReachesGoalsInTheFakeWorldAndTheAblationWithoutAttractorDoesNot) {
  // As in learned embeddings, a 15° turn moves the embedding about as far as a 0.25 m step
  // (heading scale 1); m_r is 2.5 steps, as the paper's 2.5 is 2.5 m+.
  auto model = std::make_shared<PoseLatent>(1.0, 0.25);
  NavigatorOptions options;
  options.stop_threshold = 1.0;
  options.repulsor_radius = 0.6;
  Navigator o4a(model, options);
  FakeWorld world;
  const EpisodeResult r =
      RunEpisode(world, o4a, {"hard", {1, 1, 0}, {8, 7, 0.7}, std::hypot(7, 6)}, EpisodeOptions{});
  EXPECT_DOUBLE_EQ(r.metrics.success, 1.0);
  EXPECT_GT(r.metrics.spl, 0.8);
  ASSERT_FALSE(r.trace.empty());
  EXPECT_EQ(r.trace.front().potentials.size(), 3u);
  ASSERT_EQ(r.trace.front().attractors.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) EXPECT_LE(r.trace.front().attractors[k], r.trace.front().potentials[k]);
  // The trace's d_h to the goal: above thresh at the start, below it at the STOP.
  EXPECT_GT(r.trace.front().goal_distance, options.stop_threshold);
  EXPECT_LT(r.trace.back().goal_distance, options.stop_threshold);
  EXPECT_EQ(r.trace.back().action, Action::kStop);
  EXPECT_EQ(r.outcome.scored_decisions,
            r.outcome.decisions - 1);  // every decision but the STOP scored F, L, R
  EXPECT_GT(r.outcome.decisions, r.outcome.turns);
  // Without p+, nothing pulls towards the goal: it wanders until the step limit.
  NavigatorOptions o = options;
  o.attractor = false;
  Navigator no_attractor(model, o);
  EpisodeOptions short_run;
  short_run.max_steps = 150;
  const EpisodeResult w =
      RunEpisode(world, no_attractor, {"hard", {1, 1, 0}, {8, 7, 0.7}, std::hypot(7, 6)}, short_run);
  EXPECT_EQ(w.status, NavStatus::kTimeout);
  EXPECT_DOUBLE_EQ(w.metrics.success, 0.0);
  EXPECT_DOUBLE_EQ(w.metrics.lost + w.metrics.missed_stop, 1.0);
}

// Nodes along y = 5 from x = 1 to x = 9, 0.25 m apart (33), and the chain edges i -> i + 1.
std::vector<GraphEdge> LineGraph(const PoseLatent& model, std::vector<float>* nodes) {
  std::vector<GraphEdge> edges;
  for (int i = 0; i <= 32; ++i) {
    const auto e = model.FromPose({1 + 0.25 * i, 5, 0});
    nodes->insert(nodes->end(), e.begin(), e.end());
    if (i > 0) edges.push_back({i - 1, i, 0.25f, 1, true});
  }
  return edges;
}

TEST(Baselines, RandomAgentStopsByOracleAndGraphPlannerFollowsItsGraph) {
  FakeWorld world;
  RandomPolicy random(3);
  const EpisodeResult r = RunEpisode(world, random, {"easy", {5, 5, 0}, {5.5, 5, 0}, 0.5}, EpisodeOptions{});
  EXPECT_EQ(r.status, NavStatus::kReached);  // already within 1 m: the oracle stop fires at once
  EXPECT_EQ(r.steps, 0);
  // A graph along the line y = 5 from x = 1 to x = 9 (0.25 m apart), both directions.
  auto model = std::make_shared<PoseLatent>();
  std::vector<float> nodes;
  std::vector<GraphEdge> edges = LineGraph(*model, &nodes);
  for (int i = 1; i <= 32; ++i) edges.push_back({i, i - 1, 0.25f, 1, false});
  auto graph = std::make_shared<ConnectivityGraph>(33, edges);
  GraphPolicyOptions options;
  options.weighted = true;
  GraphPolicy ving(model, MakePlanGraph(graph, nodes, model->dim()), options);
  EXPECT_EQ(ving.name(), "ving");
  ving.Reset(world.Observe(), {});
  EXPECT_EQ(ving.Localise(model->FromPose({3.01, 5.1, 0})), 8);
  // The waypoint (SPTM): the furthest node along the plan, within the hops, that f† calls
  // reachable — this fake f† connects poses within 0.3 m, so from node 8 (x = 3) towards the
  // goal at x = 9 that is node 9, not node 8 + 3.
  world.Teleport({9, 5, 0});
  ving.Reset(world.Observe(), {});
  world.Teleport({3, 5, 0});
  EXPECT_EQ(ving.Act(world.Observe()).why, "towards node 9");
  // Off the graph (1 m from the line), the nearest node is not one f† connects: the agent is
  // lost and explores instead of steering towards a node it cannot reach.
  world.Teleport({3, 6, 0});
  const Decision lost = ving.Act(world.Observe());
  EXPECT_EQ(lost.why.rfind("not localised", 0), 0u) << lost.why;
  EXPECT_THROW(MakePlanGraph(graph, std::vector<float>(7), model->dim()), InputError);
}

TEST(Baselines, PapersVingWalksToItsWaypointsByTheGroundTruthAndStopsByFDagger) {
  // The line graph of the test above, both ways, with its nodes' true positions. Start off the
  // line at (3, 6) facing away from the goal at (9, 5): the nearest node is 8 (x = 3), f† connects
  // none of the plan's nodes (the f†-steered ViNG is lost here), the oracle controller walks to the
  // node waypoint_hops on regardless, and f† calls STOP within 0.3 m of the goal.
  auto model = std::make_shared<PoseLatent>();
  std::vector<float> nodes;
  std::vector<GraphEdge> edges = LineGraph(*model, &nodes);
  for (int i = 1; i <= 32; ++i) edges.push_back({i, i - 1, 0.25f, 1, false});
  auto graph = std::make_shared<ConnectivityGraph>(33, edges);
  std::vector<Point2> positions;
  for (int i = 0; i <= 32; ++i) positions.push_back({1 + 0.25 * i, 5});
  GraphPolicyOptions options;
  options.weighted = true;
  options.oracle_controller = true;
  EXPECT_THROW(GraphPolicy(model, MakePlanGraph(graph, nodes, model->dim()), options),
               InputError);  // no positions
  EXPECT_THROW(MakePlanGraph(graph, nodes, model->dim(), std::vector<Point2>(5)), InputError);
  GraphPolicy ving(model, MakePlanGraph(graph, nodes, model->dim(), positions), options);
  EXPECT_EQ(ving.name(), "ving_oracle");
  FakeWorld world;
  const EpisodeSpec spec{"hard", {3, 6, kPi}, {9, 5, 0}, std::hypot(6, 1)};
  world.Teleport({9, 5, 0});
  const Observation goal = world.Observe();
  world.Teleport(spec.start);
  ving.Reset(goal, {&world, spec.goal});
  const Decision first = ving.Act(world.Observe());
  EXPECT_EQ(first.why, "oracle controller towards node 11");  // 8 + 3 hops
  EXPECT_NE(first.action, Action::kForward);                  // facing away: it turns first
  // The waypoint is kept until reached, wherever the view localises meanwhile (node 4 here).
  world.Teleport({2, 5.2, kPi});
  EXPECT_EQ(ving.Act(world.Observe()).why, "oracle controller towards node 11");
  world.Teleport({3.75, 5, 0});  // node 11 reached: chosen again, 3 hops on
  EXPECT_EQ(ving.Act(world.Observe()).why, "oracle controller towards node 14");
  world.Teleport(spec.start);
  const EpisodeResult r = RunEpisode(world, ving, spec, EpisodeOptions{});
  EXPECT_EQ(r.status, NavStatus::kReached);
  EXPECT_DOUBLE_EQ(r.metrics.success, 1.0);
  EXPECT_LT(r.metrics.dtg, 0.3);
  EXPECT_GT(r.metrics.spl, 0.7);  // the turn around and the walk to the line cost a little
}

TEST(GraphAttractor, ReadsDgOffTheGraphAndWeighsMotionClosures) {
  // A chain along y = 5 from x = 1 to x = 9 (nodes 0..32, 0.25 m apart) towards the goal at
  // node 32; a FORWARD closure from node 0 and a STOP closure from node 24 straight to it (d_h
  // 0.5 each); node 33 (off the line) reaches nothing.
  auto model = std::make_shared<PoseLatent>();
  std::vector<float> nodes;
  std::vector<GraphEdge> edges = LineGraph(*model, &nodes);
  const auto off = model->FromPose({1, 8, 0});
  nodes.insert(nodes.end(), off.begin(), off.end());
  edges.push_back({0, 32, 0.5f, 1, false});
  edges.push_back({24, 32, 0.5f, 0, false});
  const auto plan = MakePlanGraph(std::make_shared<ConnectivityGraph>(34, edges), nodes, model->dim());
  const Embedding goal = model->FromPose({9, 5, 0});
  const auto attractor_at = [&](double factor, const Pose2& p) {
    GraphAttractorModel m(model, MakeAttractorGraph(plan, factor));
    const Embedding x = model->FromPose(p);
    float out = 0;
    m.Attractor(x.data(), 1, goal, &out);
    return out;
  };
  EXPECT_FLOAT_EQ(attractor_at(1, {8.02, 5.05, 0}), 0.25f * 4);  // node 28: along the chain
  EXPECT_FLOAT_EQ(attractor_at(1, {1, 5, 0}), 0.5f);             // node 0: the closure
  EXPECT_FLOAT_EQ(attractor_at(8, {1, 5, 0}), 4.0f);             // … weighed 8 × d_h
  EXPECT_FLOAT_EQ(attractor_at(8, {6, 5, 0}), 1.5f);  // node 20: the chain, then a STOP closure at d_h
  EXPECT_FLOAT_EQ(attractor_at(8, {1, 8, 0}),
                  2 * 6.25f + 1);  // unreachable: 2 × the largest d_G (node 1) + 1
  // The rest of the model is the base's.
  GraphAttractorModel m(model, MakeAttractorGraph(plan, 8));
  EXPECT_EQ(m.dim(), model->dim());
  EXPECT_EQ(m.IkLogits(goal, goal), model->IkLogits(goal, goal));
  EXPECT_THROW(MakeAttractorGraph(plan, 0.5), InputError);
  // Averaged over the two nearest nodes (28 and 29: d_G 1.0 and 0.75).
  GraphAttractorModel pair(model, MakeAttractorGraph(plan, 1, /*neighbours=*/2));
  const Embedding x = model->FromPose({8.02, 5.05, 0});
  float mean = 0;
  pair.Attractor(x.data(), 1, goal, &mean);
  EXPECT_FLOAT_EQ(mean, 0.875f);
  EXPECT_THROW(MakeAttractorGraph(plan, 8, 0), InputError);
}

}  // namespace
}  // namespace o4a::nav

namespace o4a::nav {
namespace {

TEST(Calibration, FindsTheMaximumWithinTheBudgetAndRespectsBounds) {
  const std::vector<TunedParameter> params = {{"a", 0, 1, 0.5}, {"b", 0, 2, 1.0}};
  int calls = 0;
  const auto r = Calibrate(
      params,
      [&](const std::vector<double>& v) {
        ++calls;
        return -(v[0] - 0.3) * (v[0] - 0.3) - (v[1] - 1.7) * (v[1] - 1.7);
      },
      CalibrationOptions{30});
  EXPECT_LE(calls, 30);
  EXPECT_EQ(r.evaluations, calls);
  EXPECT_NEAR(r.best[0], 0.3, 0.02);
  EXPECT_NEAR(r.best[1], 1.7, 0.02);
  // The optimum outside the box: the answer sits on the bound.
  const auto b = Calibrate(
      {{"c", 0, 1, 0.5}}, [](const std::vector<double>& v) { return v[0]; }, CalibrationOptions{20});
  EXPECT_NEAR(b.best[0], 1.0, 1e-6);
  EXPECT_THROW(Calibrate(
                   {{"d", 1, 0, 0.5}}, [](const std::vector<double>&) { return 0.0; }, CalibrationOptions{}),
               InputError);
}

TEST(GoalCoverage, CountsFramesNearTheGoalLookingItsWay) {
  const std::vector<Pose2> frames{
      {1.0, 1.0, 0.0},             // at the goal, same heading
      {1.3, 1.0, DegToRad(25)},    // 0.3 m, 25 degrees: counts
      {1.0, 1.45, DegToRad(-29)},  // 0.45 m, -29 degrees: counts
      {1.6, 1.0, 0.0},             // 0.6 m: too far
      {1.0, 1.0, DegToRad(40)},    // 40 degrees: looks elsewhere
      {1.0, 1.0, kPi},             // the other way round
  };
  const std::vector<Pose2> goals{{1.0, 1.0, 0.0}, {1.0, 1.0, DegToRad(359)}, {5.0, 5.0, 0.0}};
  const auto n = CountCoveringFrames(frames, goals);
  ASSERT_EQ(n.size(), 3u);
  EXPECT_EQ(n[0], 3);
  EXPECT_EQ(n[1], 3);  // headings wrap: 359 degrees is -1
  EXPECT_EQ(n[2], 0);
  // Within 0.35 m and 45 degrees: the 0.45 m frame drops out, the 40-degree one comes in.
  EXPECT_EQ(CountCoveringFrames(frames, goals, {0.35, 45.0})[0], 3);
  EXPECT_EQ(CoverageBucket(0), "0");
  EXPECT_EQ(CoverageBucket(9), "1-9");
  EXPECT_EQ(CoverageBucket(10), "10-19");
  EXPECT_EQ(CoverageBucket(250), "20+");
  EXPECT_EQ(CoverageBucketNames().size(), 4u);
}

}  // namespace
}  // namespace o4a::nav
