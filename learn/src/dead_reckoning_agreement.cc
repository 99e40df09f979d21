#include "dead_reckoning_agreement.h"

#include <cmath>
#include <sstream>

#include "o4a/core/pose.h"

namespace o4a::learn {

namespace {
constexpr int kFirstBin = 8;
constexpr std::int64_t kMinClosures = 50;
}  // namespace

DeadReckoningAgreement MeasureDeadReckoningAgreement(const Chains& chains, const StepSizes& steps,
                                                     const std::vector<std::int64_t>& from,
                                                     const std::vector<std::int64_t>& to,
                                                     const std::vector<int>& ik_class,
                                                     const MotionTolerance& tolerance) {
  DeadReckoningAgreement out;
  for (size_t k = 0; k < from.size(); ++k) {
    const std::int64_t a = std::min(from[k], to[k]), b = std::max(from[k], to[k]);
    if (ik_class[k] == 0 || chains.trajectory[a] != chains.trajectory[b] || b - a <= kFirstBin) continue;
    size_t bin = 0;
    for (std::int64_t upper = 2 * kFirstBin; b - a > upper; upper *= 2) ++bin;
    while (out.bins.size() <= bin) {
      const int lower = kFirstBin << out.bins.size();
      out.bins.push_back({lower, 2 * lower, 0, 0});
    }
    Motion dr = IntegrateActions(chains.actions, a, b, steps);
    if (from[k] > to[k]) dr = dr.Inverse();
    const Motion expected = MotionOfClass(ik_class[k], steps);
    const bool agrees = std::hypot(dr.x - expected.x, dr.y - expected.y) <= tolerance.position_m &&
                        std::abs(WrapAngle(dr.theta - expected.theta)) <= tolerance.heading_rad;
    ++out.bins[bin].closures;
    out.bins[bin].agreeing += agrees ? 1 : 0;
  }
  double reference = -1;
  for (const SpanBin& bin : out.bins) {
    if (bin.closures < kMinClosures) continue;
    if (reference < 0) {
      reference = bin.share();
      continue;
    }
    if (bin.share() < 0.5 * reference) {
      out.holding_span = bin.min_actions;
      break;
    }
  }
  return out;
}

std::string DeadReckoningAgreement::BriefReport() const {
  std::ostringstream s;
  s.precision(2);
  s << "dead reckoning agrees with f†'s closures within trajectories on";
  for (size_t k = 0; k < bins.size(); ++k)
    s << (k ? "," : "") << " " << std::fixed << bins[k].share() << " (" << bins[k].min_actions << "-"
      << bins[k].max_actions << " actions, " << bins[k].closures << ")";
  if (bins.empty()) s << " no closure";
  s << ": "
    << (holding_span > 0 ? "holds over " + std::to_string(holding_span) + " actions"
                         : "holds over every span");
  return s.str();
}

}  // namespace o4a::learn
