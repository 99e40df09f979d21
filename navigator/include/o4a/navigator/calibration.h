#pragma once
// Threshold tuning with NLopt's bounded derivative-free optimiser (BOBYQA): maximise a
// method's mean SPL on validation episodes under a fixed budget of evaluations, the same
// budget for every method (the paper tuned its baselines by hand).
#include <functional>
#include <string>
#include <vector>

namespace o4a::nav {

struct TunedParameter {
  std::string key;  // the config key it sets, e.g. nav.stop_threshold
  double lower = 0, upper = 1, initial = 0.5;
};

struct CalibrationOptions {
  int budget = 20;  // objective evaluations
  bool IsValid(std::string* why) const;
};

struct CalibrationResult {
  std::vector<double> best;  // per parameter
  double best_value = 0;     // the objective there
  int evaluations = 0;
  std::vector<std::vector<double>> tried;  // every evaluated point, in order
  std::vector<double> values;
  std::string BriefReport(const std::vector<TunedParameter>& parameters) const;
};

// Maximises `objective` (e.g. mean SPL) within the bounds; each call is one evaluation.
CalibrationResult Calibrate(const std::vector<TunedParameter>& parameters,
                            const std::function<double(const std::vector<double>&)>& objective,
                            const CalibrationOptions& options);

}  // namespace o4a::nav
