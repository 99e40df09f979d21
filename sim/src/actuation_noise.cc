#include "o4a/sim/actuation_noise.h"

#include <algorithm>
#include <cmath>

namespace o4a::sim {

namespace {

// A normal (mean, variance) truncated to [mean - 3σ, mean + 3σ] ∩ [lower, ∞), by rejection.
double TruncatedNormal(double mean, double variance, double lower, Rng& rng) {
  const double sigma = std::sqrt(variance);
  const double lo = std::max(mean - 3 * sigma, lower), hi = mean + 3 * sigma;
  if (!(lo < hi)) return lo;
  for (;;) {
    const double x = mean + sigma * rng.Normal();
    if (x >= lo && x <= hi) return x;
  }
}

constexpr double kNoLower = -1e300;

}  // namespace

ExecutedMotion DrawExecutedMotion(Action action, double step_m, double step_rad, double scale, Rng& rng) {
  using N = LocobotNoise;
  ExecutedMotion m;
  if (action == Action::kStop) return m;
  if (action == Action::kForward) {
    // The noise is drawn unscaled, its truncation in unscaled units, then scaled (as the model does).
    m.along =
        step_m + scale * TruncatedNormal(N::kForwardAlongMean, N::kForwardAlongVar, -0.95 * step_m, rng);
    m.across = scale * TruncatedNormal(N::kForwardAcrossMean, N::kForwardAcrossVar, kNoLower, rng);
    m.turn = scale * TruncatedNormal(N::kForwardTurnMean, N::kForwardTurnVar, kNoLower, rng);
    return m;
  }
  const double sign = action == Action::kRotateLeft ? 1.0 : -1.0;
  m.along = scale * TruncatedNormal(N::kTurnAlongMean, N::kTurnAlongVar, kNoLower, rng);
  m.across = scale * TruncatedNormal(N::kTurnAcrossMean, N::kTurnAcrossVar, kNoLower, rng);
  m.turn =
      sign * (step_rad + scale * TruncatedNormal(N::kTurnTurnMean, N::kTurnTurnVar, -0.95 * step_rad, rng));
  return m;
}

}  // namespace o4a::sim
