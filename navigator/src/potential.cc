#include "o4a/navigator/potential.h"

#include <cmath>
#include <limits>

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
    for (const auto& b : buffer_) sum += std::max(0.0, radius_ - LatentDistance(batch.row(k), b.data(), batch.dim));
    (*scores)[k] = sum;
  }
}

void CollisionMaskTerm::Score(const CandidateBatch& batch, std::vector<double>* scores) const {
  scores->assign(batch.actions.size(), 0.0);
  for (std::size_t k = 0; k < batch.actions.size(); ++k)
    if (batch.collides[k]) (*scores)[k] = std::numeric_limits<double>::infinity();
}

}  // namespace o4a::nav
