// The navigation report's writers and reader: numbers as the reports print them, and the JSON
// read back into the same report.
#include "o4a/viz/navigation_report.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace o4a::viz {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

EpisodeGroup Group(int episodes, double sr, double sr_ci, double masked) {
  EpisodeGroup g;
  g.episodes = episodes;
  g.metrics = {{"sr", {sr, sr_ci}}, {"spl", {0.5 * sr, 0.01}}, {"forward_masked_share", {masked, kNaN}}};
  return g;
}

NavigationReport Sample() {
  NavigationReport r;
  r.bundle = "b";
  r.maps = {"apartment"};
  r.episodes_per_bin = 2;
  r.max_steps = 100;
  r.seed = 1000;
  r.methods = {"o4a", "random"};
  r.bins["o4a"]["easy"] = Group(2, 0.895, 0.134, kNaN);
  r.bins["o4a"]["overall"] = Group(2, 0.895, 0.134, kNaN);
  r.bins["random"]["overall"] = Group(2, 0.0, 0.0, 0.25);
  r.has_coverage = true;
  r.coverage_dataset = "d.h5";
  r.coverage_radius_m = 0.5;
  r.coverage_heading_deg = 30;
  r.coverage_buckets = {"0", "1-9"};
  r.coverage["o4a"]["0"] = Group(1, 1.0, 0.0, kNaN);
  return r;
}

TEST(NavigationReport, CellsShowThreeDigitsAndTheirInterval) {
  const NavigationReport r = Sample();
  EXPECT_EQ(MeanCell(r.bins.at("o4a").at("easy"), "sr"), "0.895 ± 0.13");
  EXPECT_EQ(MeanCell(r.bins.at("o4a").at("easy"), "forward_masked_share"), "–");           // NaN
  EXPECT_EQ(MeanCell(r.bins.at("random").at("overall"), "forward_masked_share"), "0.25");  // no interval
  EXPECT_EQ(MeanCell(r.bins.at("o4a").at("easy"), "dtg"), "–");                            // absent
  EXPECT_DOUBLE_EQ(r.Mean("o4a", "overall", "sr"), 0.895);
  EXPECT_TRUE(std::isnan(r.Mean("ving", "overall", "sr")));
}

TEST(NavigationReport, JsonHasNullForNonFiniteAndReadsBackTheSame) {
  const NavigationReport r = Sample();
  const nlohmann::json j = NavigationReportJson(r), c = GoalCoverageJson(r);
  EXPECT_TRUE(j["o4a"]["easy"]["forward_masked_share"].is_null());
  EXPECT_EQ(j["o4a"]["easy"]["episodes"], 2);
  EXPECT_DOUBLE_EQ(j["o4a"]["easy"]["sr_ci95"].get<double>(), 0.134);
  EXPECT_EQ(c["dataset"], "d.h5");
  EXPECT_EQ(c["methods"]["o4a"]["0"]["sr"], 1.0);
  const NavigationReport back = ReadNavigationReport(j, c);
  EXPECT_EQ(NavigationReportJson(back), j);
  EXPECT_EQ(GoalCoverageJson(back), c);
  EXPECT_EQ(NavigationTableMarkdown(back), NavigationTableMarkdown(r));
  EXPECT_FALSE(ReadNavigationReport(j, nullptr).has_coverage);
}

TEST(NavigationReport, MarkdownHasTheTableTheEndingsAndTheCoverage) {
  const std::string md = NavigationReportMarkdown(Sample());
  EXPECT_NE(md.find("| o4a | 0.895 ± 0.13 | 0.448 ± 0.01 | – |"), std::string::npos) << md;
  EXPECT_NE(md.find("## How the episodes end"), std::string::npos);
  EXPECT_NE(md.find("| 0 frames (1 goals) SR | 1-9 frames (0 goals) SR |"), std::string::npos) << md;
}

}  // namespace
}  // namespace o4a::viz
