// The consensus that graph.cycle_check drops registrations by (learn/src/motion_consensus.h).
#include "../../learn/src/motion_consensus.h"  // internal: the placement of registered trajectories

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace o4a::learn
