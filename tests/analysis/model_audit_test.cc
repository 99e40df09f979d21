// The model audit against heads whose answers are known: exact heads score perfectly, heads
// that are wrong in a known way score what they should.
#include "o4a/analysis/model_audit.h"

#include <gtest/gtest.h>

#include <cmath>

#include "o4a/core/rng.h"

namespace o4a::analysis {
namespace {

constexpr double kStep = 0.25, kTurn = 0.2617993877991494;

// A random walk of FORWARD / LEFT / RIGHT steps; each frame's "embedding" is its pose.
struct Walk {
  std::vector<Pose2> poses;
  std::vector<std::int8_t> actions;
  std::vector<float> x;
};

Walk RandomWalk(int n) {
  Walk w;
  Rng rng(3);
  Pose2 p{0, 0, 0};
  for (int t = 0; t < n; ++t) {
    w.poses.push_back(p);
    w.x.insert(w.x.end(), {static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.theta)});
    const auto a = static_cast<Action>(1 + rng.UniformInt(3));
    w.actions.push_back(t + 1 < n ? static_cast<std::int8_t>(a) : kNoAction);
    if (a == Action::kForward)
      p = {p.x + kStep * std::cos(p.theta), p.y + kStep * std::sin(p.theta), p.theta};
    else
      p.theta = WrapAngle(p.theta + (a == Action::kRotateLeft ? kTurn : -kTurn));
  }
  return w;
}

void ExactMotion(const float* x, Action a, float* next) {
  next[0] = x[0], next[1] = x[1], next[2] = x[2];
  if (a == Action::kForward) next[0] += kStep * std::cos(x[2]), next[1] += kStep * std::sin(x[2]);
  if (a == Action::kRotateLeft) next[2] = static_cast<float>(WrapAngle(x[2] + kTurn));
  if (a == Action::kRotateRight) next[2] = static_cast<float>(WrapAngle(x[2] - kTurn));
}

LearnedHeads ExactHeads() {
  LearnedHeads h;
  h.dim = 3;
  h.inverse_kinematics = [](const float* x, const float* y, float* logits) {
    std::fill(logits, logits + kNumIkClasses, 0.0f);
    int best = ToInt(IkClass::kNotConnected);
    for (const Action a : {Action::kForward, Action::kRotateLeft, Action::kRotateRight}) {
      float next[3];
      ExactMotion(x, a, next);
      if (std::hypot(next[0] - y[0], next[1] - y[1]) < 1e-4 && std::abs(WrapAngle(next[2] - y[2])) < 1e-4)
        best = IkClassOfAction(static_cast<int>(a));
    }
    logits[best] = 1.0f;
  };
  h.forward_kinematics = ExactMotion;
  h.geodesic = [](const float* x, const float* goal) { return std::hypot(x[0] - goal[0], x[1] - goal[1]); };
  return h;
}

double Straight(Point2 a, Point2 b) { return Distance(a, b); }

TEST(ModelAudit, DefaultOptionsAreValid) {
  std::string why;
  EXPECT_TRUE(ModelAuditOptions{}.IsValid(&why)) << why;
  ModelAuditOptions bad;
  bad.step_pairs = 0;
  EXPECT_FALSE(bad.IsValid(&why));
}

TEST(ModelAudit, ExactHeadsScorePerfectly) {
  const Walk w = RandomWalk(600);
  const ModelAudit a = AuditModel(ExactHeads(), w.x, w.actions, w.poses, Straight, {});
  EXPECT_EQ(a.frames, 600);
  EXPECT_EQ(a.consecutive_pairs, 599);
  EXPECT_DOUBLE_EQ(a.ik_action_accuracy, 1.0);
  EXPECT_DOUBLE_EQ(a.ik_consecutive_rejected, 0.0);
  std::int64_t diagonal = 0;
  for (int r = 0; r < 3; ++r) diagonal += a.ik_confusion[r][ToInt(IkClass::kForward) + r];
  EXPECT_EQ(diagonal, 599);
  EXPECT_LT(a.fk_error_per_step, 1e-3);
  EXPECT_GT(a.fk_left_right_spread_per_step, 0.5);  // two turns apart, a step being one
  EXPECT_GT(a.geodesic_pairs, 1900);
  EXPECT_NEAR(a.geodesic_spearman, 1.0, 1e-4);  // float embeddings: a few near ties swap
  EXPECT_GT(a.step_pairs, 100);
  EXPECT_DOUBLE_EQ(a.step_agreement, 1.0);
  EXPECT_DOUBLE_EQ(a.step_agreement_through_f, 1.0);
}

TEST(ModelAudit, WrongHeadsScoreWhatTheyShould) {
  const Walk w = RandomWalk(600);
  LearnedHeads h = ExactHeads();
  h.inverse_kinematics = [](const float*, const float*, float* logits) {  // never connected
    std::fill(logits, logits + kNumIkClasses, 0.0f);
    logits[ToInt(IkClass::kNotConnected)] = 1.0f;
  };
  h.forward_kinematics = nullptr;
  h.geodesic = [](const float* x, const float* goal) { return -std::hypot(x[0] - goal[0], x[1] - goal[1]); };
  const ModelAudit a = AuditModel(h, w.x, w.actions, w.poses, Straight, {});
  EXPECT_DOUBLE_EQ(a.ik_action_accuracy, 0.0);
  EXPECT_DOUBLE_EQ(a.ik_consecutive_rejected, 1.0);
  EXPECT_FALSE(a.has_forward_kinematics);
  EXPECT_NEAR(a.geodesic_spearman, -1.0, 1e-4);
  EXPECT_DOUBLE_EQ(a.step_agreement, 0.0);
}

}  // namespace
}  // namespace o4a::analysis
