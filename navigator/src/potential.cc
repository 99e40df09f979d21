#include "o4a/navigator/potential.h"

#include <cmath>
#include <limits>
#include <string>

namespace o4a::nav {

double LatentDistance(const float* a, const float* b, int dim) {
  double s = 0;
  for (int i = 0; i < dim; ++i) {
    const double d = static_cast<double>(a[i]) - b[i];
    s += d * d;
  }
  return std::sqrt(s);
}

void AttractorTerm::Score(const CandidateBatch& batch, std::vector<double>* scores) const {
  std::vector<float> out(batch.actions.size());
  model_.Attractor(batch.next.data(), static_cast<int>(batch.actions.size()), goal_, out.data());
  scores->assign(out.begin(), out.end());
}

void RepulsorTerm::Score(const CandidateBatch& batch, std::vector<double>* scores) const {
  scores->assign(batch.actions.size(), 0.0);
  for (std::size_t k = 0; k < batch.actions.size(); ++k) {
    double sum = 0;
    for (const auto& b : buffer_)
      sum += std::max(0.0, radius_ - LatentDistance(batch.row(k), b.data(), batch.dim));
    (*scores)[k] = sum;
  }
}

std::vector<CandidateScore> ScoreCandidates(const std::vector<std::unique_ptr<PotentialTerm>>& terms,
                                            const CandidateBatch& batch) {
  std::vector<CandidateScore> out(batch.actions.size());
  for (std::size_t k = 0; k < batch.actions.size(); ++k) {
    out[k].action = batch.actions[k];
    out[k].collides = batch.collides[k];
  }
  std::vector<double> scores;
  for (const auto& term : terms) {
    if (!term->enabled()) continue;
    term->Score(batch, &scores);
    for (std::size_t k = 0; k < scores.size(); ++k) {
      const double s = scores[k];
      if (std::isnan(s) || (std::isinf(s) && term->name() != "collision_mask"))
        throw NumericalError("the " + term->name() + " term is " + std::to_string(s) + " for " +
                             std::string(ActionName(batch.actions[k])));
      if (term->name() == "attractor") out[k].attractor = s;
      if (term->name() == "repulsor") out[k].repulsor = s;
      out[k].total += term->weight() * s;
    }
  }
  return out;
}

void CollisionMaskTerm::Score(const CandidateBatch& batch, std::vector<double>* scores) const {
  scores->assign(batch.actions.size(), 0.0);
  for (std::size_t k = 0; k < batch.actions.size(); ++k)
    if (batch.collides[k]) (*scores)[k] = std::numeric_limits<double>::infinity();
}

}  // namespace o4a::nav
