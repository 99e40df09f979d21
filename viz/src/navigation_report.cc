#include "o4a/viz/navigation_report.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "o4a/viz/plot_figure.h"
#include "o4a/viz/report_format.h"

namespace o4a::viz {

namespace {

const std::vector<std::string> kBinNames = {"easy", "medium", "hard", "very_hard"};

// How the episodes end (the shares sum to 1), and how the agent moved (thrashing shows as
// turns; walls as FORWARD masked).
struct EndingColumn {
  const char* metric;
  const char* label;
  Rgb colour;
};
const EndingColumn kEndings[] = {{"sr", "success", {46, 160, 67}},
                                 {"stop_near", "STOP 1-2 m away", {240, 190, 60}},
                                 {"stop_far", "STOP > 2 m away", {214, 96, 40}},
                                 {"missed_stop", "out of steps, passed the goal", {140, 90, 200}},
                                 {"lost", "out of steps, never near", {150, 150, 150}}};

const EpisodeGroup kEmpty;

const EpisodeGroup& GroupOf(const std::map<std::string, std::map<std::string, EpisodeGroup>>& groups,
                            const std::string& method, const std::string& group) {
  const auto m = groups.find(method);
  if (m == groups.end()) return kEmpty;
  const auto g = m->second.find(group);
  return g == m->second.end() ? kEmpty : g->second;
}

bool Has(const std::map<std::string, std::map<std::string, EpisodeGroup>>& groups, const std::string& method,
         const std::string& group) {
  const auto m = groups.find(method);
  return m != groups.end() && m->second.count(group) > 0;
}

nlohmann::json GroupJson(const EpisodeGroup& g) {
  nlohmann::json j;
  j["episodes"] = g.episodes;
  for (const auto& [name, v] : g.metrics) {
    j[name] = Number(v.mean);
    j[name + "_ci95"] = Number(v.ci95);
  }
  return j;
}

double JsonDouble(const nlohmann::json& j) {
  return j.is_number() ? j.get<double>() : std::numeric_limits<double>::quiet_NaN();
}

EpisodeGroup ReadGroup(const nlohmann::json& j) {
  EpisodeGroup g;
  for (const auto& [key, value] : j.items()) {
    if (key == "episodes") {
      g.episodes = value.get<int>();
    } else if (key.size() < 5 || key.compare(key.size() - 5, 5, "_ci95") != 0) {
      MeanAndCi v;
      v.mean = JsonDouble(value);
      if (j.contains(key + "_ci95")) v.ci95 = JsonDouble(j[key + "_ci95"]);
      g.metrics.push_back({key, v});
    }
  }
  return g;
}

std::string EndingsMarkdown(const NavigationReport& r) {
  std::ostringstream md;
  md << "| method |";
  for (const auto& e : kEndings) md << " " << e.label << " |";
  md << " turns | FORWARD masked |\n|---|";
  for (std::size_t i = 0; i < std::size(kEndings) + 2; ++i) md << "---:|";
  md << "\n";
  for (const auto& m : r.methods) {
    const EpisodeGroup& o = GroupOf(r.bins, m, "overall");
    md << "| " << m << " |";
    for (const auto& e : kEndings) md << " " << MeanCell(o, e.metric) << " |";
    md << " " << MeanCell(o, "turn_share") << " | " << MeanCell(o, "forward_masked_share") << " |\n";
  }
  return md.str();
}

// SR by goal coverage: rows methods, columns the coverage buckets (with their number of goals).
std::string CoverageMarkdown(const NavigationReport& r) {
  const std::string& first = r.methods.front();
  std::ostringstream md;
  md << "| method |";
  for (const auto& b : r.coverage_buckets) {
    const int n = Has(r.coverage, first, b) ? GroupOf(r.coverage, first, b).episodes : 0;
    md << " " << b << " frames (" << n << " goals) SR |";
  }
  md << "\n|---|";
  for (std::size_t i = 0; i < r.coverage_buckets.size(); ++i) md << "---:|";
  md << "\n";
  for (const auto& m : r.methods) {
    md << "| " << m << " |";
    for (const auto& b : r.coverage_buckets)
      md << " " << (Has(r.coverage, m, b) ? MeanCell(GroupOf(r.coverage, m, b), "sr") : "–") << " |";
    md << "\n";
  }
  return md.str();
}

}  // namespace

const MeanAndCi* EpisodeGroup::Find(const std::string& metric) const {
  for (const auto& [name, v] : metrics)
    if (name == metric) return &v;
  return nullptr;
}

double NavigationReport::Mean(const std::string& method, const std::string& group,
                              const std::string& metric) const {
  const MeanAndCi* v = GroupOf(bins, method, group).Find(metric);
  return v && std::isfinite(v->mean) ? v->mean : std::numeric_limits<double>::quiet_NaN();
}

std::string MeanCell(const EpisodeGroup& group, const std::string& metric) {
  const MeanAndCi* v = group.Find(metric);
  if (!v || !std::isfinite(v->mean)) return "–";
  std::string s = Fmt(v->mean, 3);
  if (std::isfinite(v->ci95)) s += " ± " + Fmt(v->ci95, 2);
  return s;
}

nlohmann::json NavigationReportJson(const NavigationReport& r) {
  nlohmann::json j;
  for (const auto& m : r.methods) {
    const auto it = r.bins.find(m);
    if (it == r.bins.end()) continue;
    for (const auto& [bin, g] : it->second) j[m][bin] = GroupJson(g);
  }
  return j;
}

nlohmann::json GoalCoverageJson(const NavigationReport& r) {
  if (!r.has_coverage) return nullptr;
  nlohmann::json j = {{"dataset", r.coverage_dataset},
                      {"radius_m", r.coverage_radius_m},
                      {"heading_deg", r.coverage_heading_deg}};
  for (const auto& m : r.methods) {
    const auto it = r.coverage.find(m);
    if (it == r.coverage.end()) continue;
    for (const auto& [bucket, g] : it->second) j["methods"][m][bucket] = GroupJson(g);
  }
  return j;
}

std::string NavigationTableMarkdown(const NavigationReport& r) {
  std::ostringstream md;
  md << "| method |";
  for (const auto& b : kBinNames) md << " " << b << " SR | " << b << " SPL |";
  md << " overall SR | SPL | SSR | soft-SPL | DTG (m) | CFT |\n|---|";
  for (std::size_t i = 0; i < kBinNames.size() * 2 + 6; ++i) md << "---:|";
  md << "\n";
  for (const auto& m : r.methods) {
    md << "| " << m << " |";
    for (const auto& b : kBinNames) {
      const bool has = Has(r.bins, m, b);
      const EpisodeGroup& g = GroupOf(r.bins, m, b);
      md << " " << (has ? MeanCell(g, "sr") : "–") << " | " << (has ? MeanCell(g, "spl") : "–") << " |";
    }
    const EpisodeGroup& o = GroupOf(r.bins, m, "overall");
    md << " " << MeanCell(o, "sr") << " | " << MeanCell(o, "spl") << " | " << MeanCell(o, "ssr") << " | "
       << MeanCell(o, "soft_spl") << " | " << MeanCell(o, "dtg") << " | " << MeanCell(o, "cft") << " |\n";
  }
  return md.str();
}

std::string NavigationReportMarkdown(const NavigationReport& r) {
  std::ostringstream md;
  md << "# Navigation report\n\nBundle `" << r.bundle << "`, map(s)";
  for (const auto& m : r.maps) md << " `" << m << "`";
  md << "; " << r.episodes_per_bin << " episodes per bin and map (seed " << r.seed << "), at most "
     << r.max_steps << " steps. Success = STOP within 1 m (geodesic) of the goal; SPL and soft-SPL as in "
     << "habitat-lab; CFT = share of episodes without a collision. Values are means ± 95 % confidence "
        "half-widths"
     << (r.tuned.empty() ? "" : "; thresholds from `" + r.tuned + "`") << ".\n\n"
     << NavigationTableMarkdown(r)
     << "\n## How the episodes end\n\nShares of each method's episodes (all bins; per bin in "
        "`navigation_report.json`). A STOP 1–2 m away is a near miss of the stop rule, one further a "
        "look-alike of the goal view; an episode out of steps that never came within 1 m is lost (thrashing, "
        "walled in or wandering). Turns and FORWARD masked are shares of the decisions (masked: methods that "
        "score candidates).\n\n"
     << EndingsMarkdown(r) << "\n![How the episodes end](navigation_endings.png)\n";
  if (r.has_coverage)
    md << "\n## Success by how well the data covers the goal\n\nGoals binned by the frames of `"
       << r.coverage_dataset << "` within " << r.coverage_radius_m << " m of the goal and "
       << r.coverage_heading_deg
       << "° of its heading — the views the models have seen of it (all methods, every metric: "
          "`goal_coverage.json`; per episode: `goal_coverage` in `episodes.jsonl`).\n\n"
       << CoverageMarkdown(r);
  md << "\nEvery episode (poses, actions, potentials): `episodes.jsonl`.\n";
  return md.str();
}

NavigationReport ReadNavigationReport(const nlohmann::json& report, const nlohmann::json& coverage) {
  NavigationReport r;
  for (const auto& [method, bins] : report.items()) {
    r.methods.push_back(method);
    for (const auto& [bin, g] : bins.items()) r.bins[method][bin] = ReadGroup(g);
  }
  if (coverage.is_object()) {
    r.has_coverage = true;
    r.coverage_dataset = coverage.value("dataset", "");
    r.coverage_radius_m = JsonDouble(coverage.value("radius_m", nlohmann::json()));
    r.coverage_heading_deg = JsonDouble(coverage.value("heading_deg", nlohmann::json()));
    if (coverage.contains("methods"))
      for (const auto& [method, buckets] : coverage["methods"].items())
        for (const auto& [bucket, g] : buckets.items()) r.coverage[method][bucket] = ReadGroup(g);
  }
  return r;
}

Image NavigationEndingsFigure(const NavigationReport& r) {
  PlotInput in;
  in.title = "How the episodes end";
  in.y_label = "share of the episodes";
  in.x_categories = r.methods;
  in.width_px = std::max(480, 90 * static_cast<int>(r.methods.size()));
  in.height_px = 320;
  for (std::size_t k = 0; k < r.methods.size(); ++k) {
    double y = 0;
    for (const auto& e : kEndings) {
      const double v = r.Mean(r.methods[k], "overall", e.metric);
      const double share = std::isfinite(v) ? v : 0.0;
      in.bars.push_back({static_cast<double>(k), y, y + share, 0.35, e.colour});
      y += share;
    }
  }
  for (const auto& e : kEndings) in.legend.push_back({e.label, e.colour});
  return RenderPlot(in);
}

}  // namespace o4a::viz
