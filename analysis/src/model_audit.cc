#include "o4a/analysis/model_audit.h"

#include <cmath>
#include <sstream>

#include "o4a/core/errors.h"
#include "o4a/core/rng.h"
#include "o4a/core/statistics.h"

namespace o4a::analysis {

bool ModelAuditOptions::IsValid(std::string* why) const {
  const auto fail = [why](const char* text) {
    if (why) *why = text;
    return false;
  };
  if (geodesic_pairs < 1 || step_pairs < 1) return fail("geodesic_pairs and step_pairs must be positive");
  if (!(min_step_change_m >= 0)) return fail("min_step_change_m must be >= 0");
  return true;
}

std::string ModelAudit::BriefReport() const {
  std::ostringstream s;
  s.precision(3);
  s << frames << " frames: f† action accuracy " << ik_action_accuracy << " (" << consecutive_pairs
    << " consecutive pairs, " << ik_consecutive_rejected << " called NOT_CONNECTED)";
  if (has_forward_kinematics) s << ", f's error " << fk_error_per_step << " of a step";
  if (has_geodesic) {
    s << ", p+ Spearman " << geodesic_spearman << " (" << geodesic_pairs << " pairs), step agreement "
      << step_agreement;
    if (has_forward_kinematics) s << " (through f " << step_agreement_through_f << ")";
  }
  return s.str();
}

namespace {

double SquaredDistance(const float* a, const float* b, int dim) {
  double d = 0;
  for (int k = 0; k < dim; ++k) d += (a[k] - b[k]) * (a[k] - b[k]);
  return d;
}

}  // namespace

ModelAudit AuditModel(const LearnedHeads& heads, const std::vector<float>& x,
                      const std::vector<std::int8_t>& actions, const std::vector<Pose2>& poses,
                      const std::function<double(Point2, Point2)>& true_geodesic,
                      const ModelAuditOptions& options) {
  std::string why;
  O4A_CHECK(options.IsValid(&why), why);
  const int dim = heads.dim;
  const auto n = static_cast<std::int64_t>(actions.size());
  O4A_CHECK(dim > 0 && static_cast<std::int64_t>(x.size()) == n * dim && poses.size() == actions.size(),
            "embeddings, actions and poses of different frame counts");
  const auto at = [&](std::int64_t t) { return &x[static_cast<size_t>(t * dim)]; };
  ModelAudit a;
  a.frames = n;

  std::int64_t correct = 0, rejected = 0;
  float logits[kNumIkClasses];
  for (std::int64_t t = 0; t + 1 < n; ++t) {
    if (actions[t] < 0) continue;
    heads.inverse_kinematics(at(t), at(t + 1), logits);
    const int best = IkArgMax(logits), recorded = IkClassOfAction(actions[t]);
    correct += best == recorded;
    rejected += best == ToInt(IkClass::kNotConnected);
    if (recorded >= ToInt(IkClass::kForward)) ++a.ik_confusion[recorded - ToInt(IkClass::kForward)][best];
    ++a.consecutive_pairs;
  }
  if (a.consecutive_pairs > 0) {
    a.ik_action_accuracy = static_cast<double>(correct) / a.consecutive_pairs;
    a.ik_consecutive_rejected = static_cast<double>(rejected) / a.consecutive_pairs;
  }

  a.has_forward_kinematics = static_cast<bool>(heads.forward_kinematics);
  if (a.has_forward_kinematics) {
    std::vector<double> error, spread;
    std::vector<float> next(dim), left(dim), right(dim);
    for (std::int64_t t = 0; t + 1 < n; ++t) {
      if (actions[t] < static_cast<int>(Action::kForward)) continue;
      heads.forward_kinematics(at(t), static_cast<Action>(actions[t]), next.data());
      heads.forward_kinematics(at(t), Action::kRotateLeft, left.data());
      heads.forward_kinematics(at(t), Action::kRotateRight, right.data());
      const double step = SquaredDistance(at(t), at(t + 1), dim);
      if (step > 0) {
        error.push_back(std::sqrt(SquaredDistance(next.data(), at(t + 1), dim) / step));
        spread.push_back(std::sqrt(SquaredDistance(left.data(), right.data(), dim) / step));
      }
    }
    a.fk_error_per_step = Quantile(error, 0.5);
    a.fk_left_right_spread_per_step = Quantile(spread, 0.5);
  }

  a.has_geodesic = static_cast<bool>(heads.geodesic);
  if (!a.has_geodesic || n < 2) return a;
  Rng rng(options.seed);
  std::vector<double> predicted, truth;
  for (int k = 0; k < options.geodesic_pairs; ++k) {
    const auto s = static_cast<std::int64_t>(rng.UniformInt(n)),
               t = static_cast<std::int64_t>(rng.UniformInt(n));
    const double d = true_geodesic(poses[s].position(), poses[t].position());
    if (!std::isfinite(d)) continue;
    predicted.push_back(heads.geodesic(at(s), at(t)));
    truth.push_back(d);
  }
  a.geodesic_pairs = static_cast<std::int64_t>(truth.size());
  a.geodesic_spearman = SpearmanRho(predicted, truth);

  int agree = 0, agree_f = 0;
  std::vector<float> next(dim);
  for (int k = 0; k < 10 * options.step_pairs && a.step_pairs < options.step_pairs; ++k) {
    const auto t = static_cast<std::int64_t>(rng.UniformInt(n - 1)),
               goal = static_cast<std::int64_t>(rng.UniformInt(n));
    if (actions[t] != static_cast<int>(Action::kForward)) continue;
    const double before = true_geodesic(poses[t].position(), poses[goal].position());
    const double after = true_geodesic(poses[t + 1].position(), poses[goal].position());
    if (!std::isfinite(before) || !std::isfinite(after) ||
        std::abs(after - before) < options.min_step_change_m)
      continue;
    const float p_now = heads.geodesic(at(t), at(goal)), p_next = heads.geodesic(at(t + 1), at(goal));
    agree += (p_next < p_now) == (after < before);
    if (a.has_forward_kinematics) {
      heads.forward_kinematics(at(t), Action::kForward, next.data());
      agree_f += (heads.geodesic(next.data(), at(goal)) < p_now) == (after < before);
    }
    ++a.step_pairs;
  }
  if (a.step_pairs > 0) {
    a.step_agreement = static_cast<double>(agree) / a.step_pairs;
    a.step_agreement_through_f = static_cast<double>(agree_f) / a.step_pairs;
  }
  return a;
}

}  // namespace o4a::analysis
