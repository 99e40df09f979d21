#include "o4a/navigator/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace o4a::nav {

EpisodeMetrics ComputeMetrics(const EpisodeOutcome& o, double success_distance) {
  EpisodeMetrics m;
  const double d0 = o.start_geodesic;
  const double efficiency = d0 > 0 ? d0 / std::max(d0, o.path_length) : 1.0;
  m.success = o.stopped && o.final_geodesic <= success_distance ? 1.0 : 0.0;
  m.ssr = std::min(o.min_geodesic, o.final_geodesic) <= success_distance ? 1.0 : 0.0;
  m.spl = m.success * efficiency;
  m.soft_spl = d0 > 0 ? std::max(0.0, 1.0 - o.final_geodesic / d0) * efficiency : 1.0;
  m.dtg = o.final_geodesic;
  m.collisions = o.collisions;
  m.cft = o.collisions == 0 ? 1.0 : 0.0;
  const bool near = o.final_geodesic <= 2 * success_distance;
  m.stop_near = o.stopped && !m.success && near ? 1.0 : 0.0;
  m.stop_far = o.stopped && !near ? 1.0 : 0.0;
  m.missed_stop = !o.stopped && m.ssr ? 1.0 : 0.0;
  m.lost = !o.stopped && !m.ssr ? 1.0 : 0.0;
  m.turn_share = o.decisions > 0 ? static_cast<double>(o.turns) / o.decisions : 0.0;
  m.forward_masked_share = o.scored_decisions > 0 ? static_cast<double>(o.forward_masked) / o.scored_decisions
                                                  : std::numeric_limits<double>::quiet_NaN();
  return m;
}

const std::vector<MetricColumn> kMetricColumns = {
    {"sr", &EpisodeMetrics::success, &MetricSummary::sr},
    {"ssr", &EpisodeMetrics::ssr, &MetricSummary::ssr},
    {"spl", &EpisodeMetrics::spl, &MetricSummary::spl},
    {"soft_spl", &EpisodeMetrics::soft_spl, &MetricSummary::soft_spl},
    {"dtg", &EpisodeMetrics::dtg, &MetricSummary::dtg},
    {"collisions", &EpisodeMetrics::collisions, &MetricSummary::collisions},
    {"cft", &EpisodeMetrics::cft, &MetricSummary::cft},
    {"stop_near", &EpisodeMetrics::stop_near, &MetricSummary::stop_near},
    {"stop_far", &EpisodeMetrics::stop_far, &MetricSummary::stop_far},
    {"missed_stop", &EpisodeMetrics::missed_stop, &MetricSummary::missed_stop},
    {"lost", &EpisodeMetrics::lost, &MetricSummary::lost},
    {"turn_share", &EpisodeMetrics::turn_share, &MetricSummary::turn_share},
    {"forward_masked_share", &EpisodeMetrics::forward_masked_share, &MetricSummary::forward_masked_share},
};

MetricSummary Summarise(const std::vector<EpisodeMetrics>& episodes) {
  MetricSummary s;
  s.episodes = static_cast<int>(episodes.size());
  for (const auto& c : kMetricColumns) {
    std::vector<double> v;
    v.reserve(episodes.size());
    for (const auto& e : episodes)
      if (!std::isnan(e.*c.episode)) v.push_back(e.*c.episode);  // only forward_masked_share is ever NaN
    s.*c.summary = MeanWithCi95(v);
  }
  return s;
}

}  // namespace o4a::nav
