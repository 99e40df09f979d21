#pragma once
// The navigation report (the paper's Table I layout) as a value: what `o4a navigate eval`
// measured per method and difficulty bin, how the episodes ended, and success by how well the
// dataset covers the goal; written as navigation_report.json, goal_coverage.json and
// navigation_report.md, and read back from the JSON by a pipeline that keeps a finished stage.
#include <cstdint>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "o4a/core/observation.h"

namespace o4a::viz {

// A metric's mean over a group of episodes and its 95 % confidence half-width (NaN: none).
struct MeanAndCi {
  double mean = std::numeric_limits<double>::quiet_NaN();
  double ci95 = std::numeric_limits<double>::quiet_NaN();
};

// A group of episodes (a method's bin, or its goals of one coverage bucket): every metric by
// its JSON name (sr, spl, …, as the navigator's metric columns list them).
struct EpisodeGroup {
  int episodes = 0;
  std::vector<std::pair<std::string, MeanAndCi>> metrics;
  const MeanAndCi* Find(const std::string& metric) const;  // null when absent
};

struct NavigationReport {
  std::string bundle;
  std::vector<std::string> maps;
  int episodes_per_bin = 0;
  int max_steps = 0;
  std::uint64_t seed = 0;
  std::string tuned;                 // tuned.yaml the thresholds came from; empty for none
  std::vector<std::string> methods;  // as evaluated, in order
  std::map<std::string, std::map<std::string, EpisodeGroup>> bins;  // method → bin, and "overall"
  // With --data: the metrics by how many frames of the dataset cover the goal.
  bool has_coverage = false;
  std::string coverage_dataset;
  double coverage_radius_m = 0, coverage_heading_deg = 0;
  std::vector<std::string> coverage_buckets;                            // in their order ("0", "1-9", …)
  std::map<std::string, std::map<std::string, EpisodeGroup>> coverage;  // method → bucket

  // The mean of `metric` over `group` ("overall", a bin) of `method`; NaN when absent.
  double Mean(const std::string& method, const std::string& group, const std::string& metric) const;
};

// navigation_report.json: method → bin → {episodes, metric, metric_ci95, …}.
nlohmann::json NavigationReportJson(const NavigationReport& report);
// goal_coverage.json: {dataset, radius_m, heading_deg, methods: method → bucket → the same}.
nlohmann::json GoalCoverageJson(const NavigationReport& report);
// The table of SR and SPL per bin and the overall metrics (also printed by the command).
std::string NavigationTableMarkdown(const NavigationReport& report);
// navigation_report.md; its figure is navigation_endings.png beside it.
std::string NavigationReportMarkdown(const NavigationReport& report);
// The reverse of the two JSON writers (`coverage` may be null): methods come in the JSON's key
// order, and the Markdown's header fields (bundle, maps, …) stay empty.
NavigationReport ReadNavigationReport(const nlohmann::json& report, const nlohmann::json& coverage);

// A mean to three significant digits (two showed 0.895 as 0.9, across a target) and its
// interval to two: "0.9 ± 0.13", "–" when absent.
std::string MeanCell(const EpisodeGroup& group, const std::string& metric);

// One stacked bar per method: its episodes' shares of each ending (navigation_endings.png).
Image NavigationEndingsFigure(const NavigationReport& report);

}  // namespace o4a::viz
