// The consensus that graph.cycle_check drops registrations by (learn/src/motion_consensus.h), and
// its refinement by robust least squares (learn/src/placement_refinement.h).
#include "../../learn/src/motion_consensus.h"  // internal: the placement of registered trajectories

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "o4a/core/pose.h"

namespace o4a::learn {
namespace {

using Pair = std::pair<int, int>;
const MotionTolerance kCycleTolerance{1.0, DegToRad(15)};

// Trajectory t's first frame in the world, spread over a 14 × 4 m floor.
Motion TrueStart(int t) { return {2.0 * t, static_cast<double>(t % 3), 0.3 * t}; }

Motion Registration(const Motion& a, const Motion& b) { return a.Inverse().Then(b); }

TEST(MotionConsensus, ModeIsTheMeanOfTheLargestAgreeingGroup) {
  const std::vector<Motion> motions{{1.0, 0, 0}, {1.1, 0, 0.02}, {0.9, 0.1, -0.02}, {5, 5, 1}, {-3, 0, 0}};
  const auto mode = ModeOfMotions(motions, {}, 3);
  ASSERT_TRUE(mode.has_value());
  EXPECT_NEAR(mode->x, 1.0, 1e-9);
  EXPECT_NEAR(mode->y, 0.1 / 3, 1e-9);
  EXPECT_NEAR(mode->theta, 0.0, 1e-3);
  EXPECT_FALSE(ModeOfMotions(motions, {}, 4).has_value());
  EXPECT_FALSE(ModeOfMotions({}, {}, 1).has_value());
}

TEST(MotionConsensus, DropsAChordThatNoTriangleChecks) {
  // Six trajectories in a ring of true registrations, and a chord 0–3 shifted 2 m: no trajectory
  // is registered to both 0 and 3, so no triangle can contradict it; the ring's two ways round do.
  std::map<Pair, Motion> registrations;
  for (int t = 0; t < 6; ++t) {
    const int u = (t + 1) % 6;
    registrations[{std::min(t, u), std::max(t, u)}] =
        Registration(TrueStart(std::min(t, u)), TrueStart(std::max(t, u)));
  }
  registrations[{0, 3}] = Registration(TrueStart(0), TrueStart(3)).Then({2.0, 0, 0});
  const auto against = RegistrationsAgainstConsensus(registrations, std::vector<Motion>(6), kCycleTolerance);
  EXPECT_EQ(against, (std::vector<Pair>{{0, 3}}));
}

TEST(MotionConsensus, DropsWrongRegistrationsThatConfirmOneAnother) {
  // Trajectory 7 is truly registered to 0–3 and, through look-alike places, wrongly to 4, 5 and 6
  // by one half turn of the floor; 4–6 are registered to one another and each to one of 0–2.
  // Each wrong pair (k, 7) has two triangles that confirm it (through the other two wrong ones)
  // and one that does not, so a vote of triangles keeps it; the placement drops all three.
  const Motion half_turn{10.0, 2.0, kPi};  // about (5, 1)
  std::map<Pair, Motion> registrations;
  const auto add = [&](int a, int b, bool wrong) {
    const Motion seen_b = wrong ? half_turn.Then(TrueStart(b)) : TrueStart(b);
    registrations[{a, b}] = Registration(TrueStart(a), seen_b);
  };
  for (int a = 0; a < 4; ++a)
    for (int b = a + 1; b < 4; ++b) add(a, b, false);
  for (int a = 0; a < 4; ++a) add(a, 7, false);
  add(4, 5, false);
  add(4, 6, false);
  add(5, 6, false);
  add(0, 4, false);
  add(1, 5, false);
  add(2, 6, false);
  for (int k = 4; k < 7; ++k) add(k, 7, true);
  const auto against = RegistrationsAgainstConsensus(registrations, std::vector<Motion>(8), kCycleTolerance);
  EXPECT_EQ(against, (std::vector<Pair>{{4, 7}, {5, 7}, {6, 7}}));
}

TEST(MotionConsensus, JoinsPlacePiecesButAreNeitherDroppedNorVoted) {
  // Trajectories 0, 1, 2 are consecutive pieces of one recorded trajectory, joined by dead
  // reckoning; 3 is registered truly to 0 and 2 and, through a look-alike, 2 m off to 1. Alone the
  // wrong registration is 1's only link and nothing contradicts it; the joins place 1 and drop it.
  std::map<Pair, Motion> registrations{{{0, 3}, Registration(TrueStart(0), TrueStart(3))},
                                       {{2, 3}, Registration(TrueStart(2), TrueStart(3))},
                                       {{1, 3}, Registration(TrueStart(1), TrueStart(3)).Then({2.0, 0, 0})}};
  const std::map<Pair, Motion> joins{{{0, 1}, Registration(TrueStart(0), TrueStart(1))},
                                     {{1, 2}, Registration(TrueStart(1), TrueStart(2))}};
  const std::vector<Motion> anchors(4);
  EXPECT_TRUE(RegistrationsAgainstConsensus(registrations, anchors, kCycleTolerance).empty());
  EXPECT_EQ(RegistrationsAgainstConsensus(registrations, anchors, kCycleTolerance, joins),
            (std::vector<Pair>{{1, 3}}));
  // A join that disagrees with the registrations is outvoted in the placement, never returned.
  const std::map<Pair, Motion> bent{{{0, 1}, Registration(TrueStart(0), TrueStart(1)).Then({0, 3.0, 1.0})},
                                    {{1, 2}, Registration(TrueStart(1), TrueStart(2))}};
  registrations[{1, 3}] = Registration(TrueStart(1), TrueStart(3));
  EXPECT_TRUE(RegistrationsAgainstConsensus(registrations, anchors, kCycleTolerance, bent).empty());
}

TEST(MotionConsensus, ComparesRegistrationsAtTheAnchors) {
  // Three trajectories whose frames lie 20 m from their first frames. Registration 1–2 is 5° off
  // the other two composed, turned about the point where the trajectories are: there it is
  // consistent, yet it puts 2's first frame 1.7 m away, beyond the tolerance.
  const Motion to_centroid{20, 0, 0};
  const Motion turn_there = to_centroid.Then({0, 0, DegToRad(5)}).Then(to_centroid.Inverse());
  const std::map<Pair, Motion> registrations{{{0, 1}, Motion{}}, {{0, 2}, Motion{}}, {{1, 2}, turn_there}};
  EXPECT_EQ(RegistrationsAgainstConsensus(registrations, std::vector<Motion>(3, to_centroid), kCycleTolerance)
                .size(),
            0u);
  EXPECT_EQ(RegistrationsAgainstConsensus(registrations, std::vector<Motion>(3), kCycleTolerance).size(), 1u);
}

// Errors of a few centimetres and about a degree, as registrations through noisy dead reckoning show.
Motion Noisy(const Motion& m, int k) {
  return m.Then({0.06 * std::sin(1.3 * k), 0.06 * std::cos(2.1 * k), DegToRad(1.0) * std::sin(0.7 * k)});
}

// Trajectory b's anchor in a's, by a placement.
Motion Between(const std::vector<PlacedAnchor>& placed, int a, int b) {
  return placed[a].pose.Inverse().Then(placed[b].pose);
}

TEST(MotionConsensus, TheRefinedPlacementRelatesTrajectoriesAsTheTrueRegistrationsAgree) {
  // Twelve trajectories, each registered to the three after it with small errors, and 2–5
  // registered 0.7 m off: within the consensus's tolerance of 1 m, so the cycle check keeps it.
  // The refined placement relates 2 and 5 nearly as the true registrations around them do (the
  // Cauchy loss still gives the outlier a sixth of a true one's weight), and 0 and 11,
  // never registered to each other, as the chain of registrations between them does.
  std::map<Pair, Motion> registrations;
  int k = 0;
  for (int a = 0; a < 12; ++a)
    for (int b = a + 1; b < std::min(12, a + 4); ++b)
      registrations[{a, b}] = Noisy(Registration(TrueStart(a), TrueStart(b)), k++);
  registrations[{2, 5}] = Registration(TrueStart(2), TrueStart(5)).Then({0.7, 0, 0});
  const std::vector<Motion> anchors(12);
  EXPECT_TRUE(RegistrationsAgainstConsensus(registrations, anchors, kCycleTolerance).empty());
  const auto placed = RefinedPlacement(registrations, anchors, kCycleTolerance, {}, {});
  for (int t = 0; t < 12; ++t) EXPECT_EQ(placed[t].set, 0) << t;
  for (const auto& [a, b] : std::vector<Pair>{{2, 5}, {0, 11}}) {
    const Motion truth = Registration(TrueStart(a), TrueStart(b)), got = Between(placed, a, b);
    EXPECT_LT(std::hypot(got.x - truth.x, got.y - truth.y), a == 2 ? 0.3 : 0.5)
        << a << "-" << b;  // 0–11: 22 m
    EXPECT_LT(std::abs(WrapAngle(got.theta - truth.theta)), DegToRad(3)) << a << "-" << b;
  }
  // A trajectory with neither registration nor join is not placed.
  EXPECT_EQ(RefinedPlacement(registrations, std::vector<Motion>(13), kCycleTolerance, {}, {})[12].set, -1);
}

TEST(PlacementRefinement, RecoversThePlacementTheMotionsMakeDespiteAnOutlier) {
  // Exact motions among five trajectories, one 3 m off (robust), from a placement 0.4 m and
  // 10° off the truth; trajectory 0 fixes the frame.
  std::vector<RelativeMotion> motions;
  for (int a = 0; a < 5; ++a)
    for (int b = a + 1; b < 5; ++b) motions.push_back({a, b, Registration(TrueStart(a), TrueStart(b)), true});
  motions.push_back({1, 3, Registration(TrueStart(1), TrueStart(3)).Then({3.0, 0, 0}), true});
  std::vector<Motion> poses;
  for (int t = 0; t < 5; ++t)
    poses.push_back(t == 0 ? TrueStart(0) : TrueStart(t).Then({0.4, -0.4, DegToRad(10)}));
  RefinePlacement(motions, 0, {}, &poses);
  for (int t = 0; t < 5; ++t) {
    EXPECT_NEAR(poses[t].x, TrueStart(t).x, 0.02) << t;
    EXPECT_NEAR(poses[t].y, TrueStart(t).y, 0.02) << t;
    EXPECT_NEAR(WrapAngle(poses[t].theta - TrueStart(t).theta), 0.0, 0.01) << t;
  }
  const Motion outlier = poses[1].Inverse().Then(poses[3]);
  EXPECT_NEAR(std::hypot(outlier.x - motions.back().b_in_a.x, outlier.y - motions.back().b_in_a.y), 3.0,
              0.05);
}

}  // namespace
}  // namespace o4a::learn
