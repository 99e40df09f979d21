#pragma once
// Small statistics shared by the audits and the evaluation: rank correlation,
// quantiles, least-squares fits and confidence intervals.
#include <cstdint>
#include <vector>

namespace o4a {

// Spearman rank correlation (ties get their average rank); NaN when either side is constant
// or there are fewer than 2 values.
double SpearmanRho(const std::vector<double>& a, const std::vector<double>& b);
double PearsonR(const std::vector<double>& a, const std::vector<double>& b);

// Linear-interpolated quantile (numpy's default), q in [0, 1]; NaN for an empty input.
double Quantile(std::vector<double> values, double q);

struct AffineFit {
  double slope = 0.0;
  double intercept = 0.0;
  double rms_residual = 0.0;  // root mean square of y - (slope x + intercept)
};
// Least squares y ≈ slope · x + intercept.
AffineFit FitAffine(const std::vector<double>& x, const std::vector<double>& y);

struct MeanCi {
  double mean = 0.0;
  double ci95 = 0.0;  // half-width: 1.96 · standard error (normal approximation)
};
MeanCi MeanWithCi95(const std::vector<double>& values);

}  // namespace o4a
