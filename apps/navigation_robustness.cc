#include "navigation_robustness.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app_context.h"
#include "o4a/core/config.h"
#include "o4a/core/errors.h"
#include "o4a/viz/image_io.h"
#include "o4a/viz/plot_figure.h"
#include "report_files.h"

namespace o4a::app {

namespace fs = std::filesystem;

namespace {

const char* const kBins[] = {"easy", "medium", "hard", "very_hard"};
const viz::Rgb kBinColours[] = {{46, 160, 67}, {60, 120, 210}, {214, 96, 40}, {140, 90, 200}};

// "key=level" for each sim key, at configs/realistic.yaml's levels (read once, only where needed).
std::vector<std::string> RealisticLevels(const std::vector<std::string>& keys) {
  const std::string path = ConfigsDir() + "/realistic.yaml";
  const Config realistic = Config::Load(path);
  std::vector<std::string> set;
  for (const auto& key : keys) {
    if (!realistic.Has(key))
      throw InputError(path, key, "missing: it sets the robustness conditions' levels");
    set.push_back(key + "=" + realistic.GetString(key, ""));
  }
  return set;
}

// "mean ± ci95" of a method's overall metric, "–" when absent.
std::string OverallCell(const viz::NavigationReport& report, const std::string& method,
                        const std::string& metric) {
  const auto bins = report.bins.find(method);
  if (bins == report.bins.end()) return "–";
  const auto overall = bins->second.find("overall");
  return overall == bins->second.end() ? "–" : viz::MeanCell(overall->second, metric);
}

}  // namespace

const std::vector<std::string>& RobustnessConditionNames() {
  static const std::vector<std::string> names = {"exact",    "actuation0.5", "actuation1", "actuation2",
                                                 "changes3", "changes6",     "light",      "cameras"};
  return names;
}

RobustnessCondition RobustnessConditionNamed(const std::string& name) {
  RobustnessCondition c;
  c.name = name;
  const auto after = [&](const std::string& prefix) { return name.substr(prefix.size()); };
  if (name == "exact") {
    c.label = "as collected";
  } else if (name.rfind("actuation", 0) == 0) {
    const std::string scale = after("actuation");
    double value = 0;
    try {
      value = std::stod(scale);
    } catch (const std::exception&) {
      value = -1;
    }
    if (!(value >= 0)) throw InputError("--conditions", name, "actuationS needs a noise scale S ≥ 0");
    c.label = "actuation x" + scale;
    c.set = {"sim.actuation_noise_scale=" + scale, "sim.allow_sliding=true"};
  } else if (name.rfind("changes", 0) == 0) {
    try {
      c.changes = std::stoi(after("changes"));
    } catch (const std::exception&) {
      c.changes = -1;
    }
    if (c.changes < 1) throw InputError("--conditions", name, "changesK needs K ≥ 1 moved obstacles");
    c.label = std::to_string(c.changes) + " moved";
  } else if (name == "light") {
    c.label = "time of day";
    c.set = RealisticLevels({"sim.navigation_light_gain", "sim.navigation_light_turn_deg"});
  } else if (name == "cameras") {
    c.label = "cameras";
    c.set = RealisticLevels({"sim.camera_exposure_sigma", "sim.camera_white_balance_sigma",
                             "sim.camera_noise_sigma", "sim.camera_blur"});
  } else {
    std::string known;
    for (const auto& n : RobustnessConditionNames()) known += (known.empty() ? "" : ", ") + n;
    throw InputError("--conditions", name,
                     "unknown condition (known: " + known + ", or actuationS / changesK)");
  }
  return c;
}

std::vector<RobustnessRow> RunRobustness(const NavigateRequest& base,
                                         const std::vector<std::string>& conditions) {
  if (conditions.empty()) throw InputError("--conditions", "", "no condition given");
  std::vector<RobustnessCondition> parsed;
  for (const auto& name : conditions) parsed.push_back(RobustnessConditionNamed(name));  // all checked first
  fs::create_directories(base.out);
  std::vector<RobustnessRow> rows;
  for (const auto& c : parsed) {
    NavigateRequest r = base;
    r.out = base.out + "/" + c.name;
    r.changes = c.changes;
    r.set.insert(r.set.end(), c.set.begin(), c.set.end());
    const std::string json = r.out + "/navigation_report.json";
    RobustnessRow row;
    row.condition = c;
    if (JsonIsValid(json)) {  // resumable: a condition evaluated before is read back
      row.report = viz::ReadNavigationReport(ReadJson(json), nlohmann::json());
      std::cout << c.name << ": kept " << json << "\n";
    } else {
      std::cout << "condition " << c.name << " (" << c.label << ")\n";
      row.report = RunNavigateEval(r);
    }
    rows.push_back(std::move(row));
  }
  WriteJson(base.out + "/robustness.json", RobustnessJson(base, rows));
  WriteTextAtomically(base.out + "/robustness.md", RobustnessMarkdown(rows));
  viz::WritePng(RobustnessFigure(rows, base.methods.substr(0, base.methods.find(','))),
                base.out + "/robustness.png");
  return rows;
}

nlohmann::json RobustnessJson(const NavigateRequest& base, const std::vector<RobustnessRow>& rows) {
  nlohmann::json j;
  j["bundle"] = base.bundle;
  j["maps"] = base.maps;
  j["seed"] = base.seed;
  j["episodes_per_bin"] = base.episodes_per_bin;
  j["conditions"] = nlohmann::json::array();
  for (const auto& row : rows) {
    nlohmann::json c;
    c["name"] = row.condition.name;
    c["label"] = row.condition.label;
    c["set"] = row.condition.set;
    c["changes"] = row.condition.changes;
    c["report"] = viz::NavigationReportJson(row.report);
    j["conditions"].push_back(c);
  }
  return j;
}

std::string RobustnessMarkdown(const std::vector<RobustnessRow>& rows) {
  std::ostringstream md;
  md << "| condition | method | SR easy / medium / hard / very hard | SR | SPL | CFT "
        "|\n|---|---|---|---:|---:|---:|\n";
  for (const auto& row : rows)
    for (const auto& method : row.report.methods) {
      md << "| " << row.condition.label << " | " << method << " | ";
      for (const char* bin : kBins)
        md << (bin == kBins[0] ? "" : " / ") << Fmt(row.report.Mean(method, bin, "sr"), 2);
      md << " | " << OverallCell(row.report, method, "sr") << " | "
         << Fmt(row.report.Mean(method, "overall", "spl"), 2) << " | "
         << Fmt(row.report.Mean(method, "overall", "cft"), 2) << " |\n";
    }
  return md.str();
}

Image RobustnessFigure(const std::vector<RobustnessRow>& rows, const std::string& method) {
  viz::PlotInput in;
  in.title = method + ": SR per bin, world changed after learning";
  in.y_label = "SR";
  in.width_px = std::max(520, 90 * static_cast<int>(rows.size()));
  in.height_px = 320;
  for (const auto& row : rows) in.x_categories.push_back(row.condition.label);
  // Each bin, then all the episodes together (thicker: its CI is half a bin's).
  for (int b = 0; b <= 4; ++b) {
    const char* bin = b < 4 ? kBins[b] : "overall";
    const viz::Rgb colour = b < 4 ? kBinColours[b] : viz::Rgb{30, 30, 30};
    viz::PlotSeries s;
    s.colour = colour;
    s.thickness = b < 4 ? 2 : 4;
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const double sr = rows[k].report.Mean(method, bin, "sr");
      if (!std::isfinite(sr)) continue;
      s.x.push_back(static_cast<double>(k));
      s.y.push_back(sr);
      in.points.push_back({static_cast<double>(k), sr, colour, b < 4 ? 3 : 5});
    }
    in.series.push_back(std::move(s));
    in.legend.push_back({bin, colour});
  }
  // Fixed 0–1 axis: an invisible point at each end, so that conditions compare across figures.
  in.points.push_back({0, 0, {255, 255, 255}, 0});
  in.points.push_back({0, 1, {255, 255, 255}, 0});
  return viz::RenderPlot(in);
}

}  // namespace o4a::app
