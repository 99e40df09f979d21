// The topology report's JSON read back into the same report, and its Markdown.
#include "o4a/viz/topology_report.h"

#include <gtest/gtest.h>

namespace o4a::viz {
namespace {

TopologyReport Sample() {
  TopologyReport r;
  r.embeddings = "e.h5";
  r.env = "apartment";
  r.map = "apartment";
  r.frames = 300;
  r.isomap_nodes = 300;
  r.isomap_components = 1;
  r.isomap_eigenvalues = {10.0, 2.0};
  r.isomap_summary = "Isomap: 300 nodes";
  r.min_hole_area_m2 = 0.5;
  r.map_holes = {{0, 1.25, 2.0, 3.0}};
  r.pca_h_explained = {0.6, 0.3};
  EmbeddingVerdict v;
  v.name = "Isomap of h";
  v.figure_prefix = "isomap";
  v.rmse_m = 0.4;
  v.expected_b1 = 1;
  v.found_b1 = 1;
  v.matched_obstacles = 1;
  v.pass = true;
  v.holes = {{0.1, 0.9, 0.8, 2.0, 3.1, 0, 0.0}};
  EmbeddingVerdict failed;
  failed.name = "PCA of g(x)";
  failed.figure_prefix = "pca_g";
  failed.error = "collinear";
  r.verdicts = {v, failed};
  r.has_pca_g = true;
  r.pca_g_explained = {0.9, 0.1};
  r.pass = true;
  return r;
}

TEST(TopologyReport, JsonReadsBackTheSameReport) {
  const nlohmann::json j = TopologyReportJson(Sample());
  EXPECT_EQ(j["pca_g_verdict"]["error"], "collinear");
  EXPECT_FALSE(j["pca_g_verdict"]["topology"]["pass"].get<bool>());
  EXPECT_EQ(j["isomap_verdict"]["topology"]["holes"][0]["matched_obstacle"], 0);
  const TopologyReport back = ReadTopologyReport(j);
  EXPECT_EQ(TopologyReportJson(back), j);
  ASSERT_EQ(back.verdicts.size(), 2u);
  EXPECT_TRUE(back.pass);
  EXPECT_EQ(back.verdicts[0].matched_obstacles, 1);
}

TEST(TopologyReport, MarkdownJudgesEachEmbeddingOrSaysWhyNot) {
  const std::string md = TopologyReportMarkdown(Sample());
  EXPECT_NE(
      md.find("which has 1 hole(s) (obstacles enclosed by the navigable space, ≥ 0.5 m²): #0 at (2, 3)"),
      std::string::npos)
      << md;
  EXPECT_NE(md.find("**Topology PASS**"), std::string::npos) << md;
  EXPECT_NE(md.find("| 0 | 0.1 | 0.9 | (2, 3.1) | #0 |"), std::string::npos) << md;
  EXPECT_NE(md.find("## PCA of g(x)\n\n**Not judged**: collinear."), std::string::npos) << md;
  EXPECT_NE(md.find("![Isomap of h aligned](isomap_aligned.png)"), std::string::npos) << md;
}

}  // namespace
}  // namespace o4a::viz
