// The graph audit report's JSON read back into the same report, and its Markdown.
#include "o4a/viz/audit_report.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace o4a::viz {
namespace {

GraphAuditReport Sample() {
  GraphAuditReport r;
  r.graph = "g.h5";
  r.data = "d.h5";
  r.nodes = 40;
  r.edges = 45;
  r.classes = {{"chain", 39, {39, 1, 1, 1, 1, 1, 1}},
               {"spurious", 2, {2, 0.3, 0.3, 0.4, 0.5, 0.5, 0.4}},
               {"wormhole", 1, {1, 0.3, 0.3, 0.3, 0.3, 0.3, 0.3}}};
  r.precision = 0.5;
  r.recall = std::numeric_limits<double>::quiet_NaN();
  r.spearman = 0.25;
  r.worst_pairs = {{3, 36, 0.3, 9.0, -2.5}};
  r.worst_edges = {{3, 36, "wormhole", 0.3f, 0, 1.5, 0.0, 9.0, {0, 0.75, 0}, {1.5, 1, kPi}, "edge_0.png"}};
  return r;
}

TEST(GraphAuditReport, JsonReadsBackTheSameReport) {
  const nlohmann::json j = GraphAuditJson(Sample());
  EXPECT_TRUE(j["loop_closures"]["recall"].is_null());
  EXPECT_EQ(j["edge_classes"]["wormhole"], 1);
  EXPECT_EQ(j["worst_edges"][0]["class"], "wormhole");
  const GraphAuditReport back = ReadGraphAuditReport(j);
  EXPECT_EQ(GraphAuditJson(back), j);
  EXPECT_EQ(back.ClassEdges("spurious"), 2);
  EXPECT_EQ(back.ClassEdges("closure"), 0);
  EXPECT_TRUE(std::isnan(back.recall));
}

TEST(GraphAuditReport, MarkdownCountsTheFalseEdgesAndLinksTheViews) {
  const std::string md = GraphAuditMarkdown(Sample());
  EXPECT_NE(md.find("no map given"), std::string::npos);
  EXPECT_NE(md.find("| wormhole | 1 | 2.22 % |"), std::string::npos) << md;
  EXPECT_NE(md.find("Without its 3 spurious and wormhole edges"), std::string::npos) << md;
  EXPECT_NE(md.find("recall **n/a**"), std::string::npos) << md;
  EXPECT_NE(md.find("(0, 0.75, 0°) → (1.5, 1, 180°)"), std::string::npos) << md;
  EXPECT_NE(md.find("[front views](edge_0.png)"), std::string::npos) << md;
}

}  // namespace
}  // namespace o4a::viz
