#pragma once
// How well the learned heads match the ground truth on frames they never trained on (`o4a audit
// model`): f†'s action for consecutive frames, f's prediction error, p+'s rank correlation with
// the true geodesics, and whether p+ falls along a step that nears a goal. Loop closures are the
// graph audit's (graph_audit.h). The heads come as functions of embeddings, so that analysis
// needs no learning library.
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "o4a/core/ik_class.h"
#include "o4a/core/pose.h"

namespace o4a::analysis {

struct LearnedHeads {
  int dim = 0;
  // f†: kNumIkClasses logits of the pair (x, y).
  std::function<void(const float* x, const float* y, float* logits)> inverse_kinematics;
  // f: the embedding one action on from x; empty when the bundle has no f.
  std::function<void(const float* x, Action a, float* next)> forward_kinematics;
  // p+: the learned geodesic from x to the goal; empty when the bundle has none for the map.
  std::function<float(const float* x, const float* goal)> geodesic;
};

struct ModelAuditOptions {
  int geodesic_pairs = 2000;        // random frame pairs for p+'s Spearman
  int step_pairs = 2000;            // FORWARD steps towards or away from a random goal frame
  double min_step_change_m = 0.15;  // steps that change the true distance to the goal less are left out
  std::uint64_t seed = 7;
  bool IsValid(std::string* why) const;
};

struct ModelAudit {
  std::int64_t frames = 0;
  // f† on consecutive frames: the share given the recorded action, and the share it calls
  // NOT_CONNECTED. Confusion rows: the recorded FORWARD, LEFT, RIGHT; columns: f†'s class.
  std::int64_t consecutive_pairs = 0;
  double ik_action_accuracy = 0.0;
  double ik_consecutive_rejected = 0.0;
  std::array<std::array<std::int64_t, kNumIkClasses>, 3> ik_confusion{};
  // f, medians over FORWARD / LEFT / RIGHT steps, in units of the step ‖x_t − x_{t+1}‖: how far
  // f(x_t, a_t) lands from x_{t+1} (1 = no better than staying put), and how far apart its LEFT
  // and RIGHT predictions are.
  bool has_forward_kinematics = false;
  double fk_error_per_step = 0.0;
  double fk_left_right_spread_per_step = 0.0;
  // p+: Spearman's rho with the true geodesics over random pairs, and over FORWARD steps whose
  // true distance to a random goal changes by ≥ min_step_change_m, the share where p+ moves the
  // same way: on the observed next frame, and on f's prediction of it. 0.5 is a coin.
  bool has_geodesic = false;
  std::int64_t geodesic_pairs = 0;
  double geodesic_spearman = 0.0;
  std::int64_t step_pairs = 0;
  double step_agreement = 0.0;
  double step_agreement_through_f = 0.0;
  std::string BriefReport() const;
};

// `x`: the embeddings of `frames` consecutive dataset frames, `dim` floats each; `actions` and
// `poses` per frame (kNoAction at a trajectory's end). `true_geodesic(a, b)`: the map's
// geodesic distance, +inf when unreachable.
ModelAudit AuditModel(const LearnedHeads& heads, const std::vector<float>& x,
                      const std::vector<std::int8_t>& actions, const std::vector<Pose2>& poses,
                      const std::function<double(Point2, Point2)>& true_geodesic,
                      const ModelAuditOptions& options);

}  // namespace o4a::analysis
