#include "o4a/navigator/calibration.h"

#include <limits>
#include <nlopt.hpp>
#include <sstream>

#include "o4a/core/errors.h"

namespace o4a::nav {

bool CalibrationOptions::IsValid(std::string* why) const {
  if (budget < 2) {
    if (why) *why = "the calibration budget must be at least 2 evaluations";
    return false;
  }
  return true;
}

std::string CalibrationResult::BriefReport(const std::vector<TunedParameter>& parameters) const {
  std::ostringstream s;
  s << "calibration: best " << best_value << " after " << evaluations << " evaluations at";
  for (std::size_t i = 0; i < parameters.size(); ++i) s << " " << parameters[i].key << "=" << best[i];
  return s.str();
}

CalibrationResult Calibrate(const std::vector<TunedParameter>& parameters,
                            const std::function<double(const std::vector<double>&)>& objective,
                            const CalibrationOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("calibration options", "budget", why);
  if (parameters.empty()) throw InputError("calibration", "", "no parameters to tune");
  for (const auto& p : parameters)
    if (!(p.lower < p.upper) || p.initial < p.lower || p.initial > p.upper)
      throw InputError("calibration", p.key,
                       "bounds must satisfy lower < upper and contain the initial value");
  CalibrationResult result;
  const unsigned n = static_cast<unsigned>(parameters.size());
  // BOBYQA models the objective with a quadratic and needs two or more parameters; COBYLA
  // (also bounded and derivative-free) takes one.
  nlopt::opt opt(n >= 2 ? nlopt::LN_BOBYQA : nlopt::LN_COBYLA, n);
  std::vector<double> lo, hi, x;
  for (const auto& p : parameters) {
    lo.push_back(p.lower);
    hi.push_back(p.upper);
    x.push_back(p.initial);
  }
  opt.set_lower_bounds(lo);
  opt.set_upper_bounds(hi);
  opt.set_maxeval(options.budget);
  std::vector<double> step;
  for (const auto& p : parameters) step.push_back(0.25 * (p.upper - p.lower));
  opt.set_initial_step(step);
  result.best_value = -std::numeric_limits<double>::infinity();
  struct State {
    const std::function<double(const std::vector<double>&)>* objective;
    CalibrationResult* result;
  } state{&objective, &result};
  opt.set_max_objective(
      [](unsigned dims, const double* v, double*, void* data) {
        auto& st = *static_cast<State*>(data);
        const std::vector<double> point(v, v + dims);
        const double value = (*st.objective)(point);
        st.result->tried.push_back(point);
        st.result->values.push_back(value);
        ++st.result->evaluations;
        if (value > st.result->best_value) {
          st.result->best_value = value;
          st.result->best = point;
        }
        return value;
      },
      &state);
  try {
    double value = 0;
    opt.optimize(x, value);
  } catch (const nlopt::roundoff_limited&) {
    // the best point found so far stands
  } catch (const std::runtime_error&) {
    // NLopt stops with "failure" on flat objectives (e.g. SPL 0 everywhere): keep the best seen
  }
  return result;
}

}  // namespace o4a::nav
