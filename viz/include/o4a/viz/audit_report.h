#pragma once
// The graph-quality audit report as a value: edge classes, loop-closure precision and recall,
// structure, shortest-path distortion and the worst edges, with the definitions they were
// judged by; written as graph_audit.json and graph_audit.md (its figures, graph.png and
// distortion.png, beside them), and read back from the JSON by a pipeline that keeps a
// finished stage.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "o4a/core/pose.h"

namespace o4a::viz {

struct DistributionSummary {
  std::int64_t count = 0;
  double min = 0, p10 = 0, median = 0, p90 = 0, max = 0, mean = 0;
};

struct AuditEdgeClass {
  std::string name;  // chain, closure, near_miss, spurious, wormhole
  std::int64_t edges = 0;
  DistributionSummary weights;  // d_h of its edges
};

struct AuditPair {
  std::int32_t source = 0, target = 0;
  double graph_distance = 0, true_distance = 0, residual = 0;
};

struct AuditEdge {
  std::int32_t source = 0, target = 0;
  std::string cls;
  float weight = 0;  // d_h, as the graph stores it
  int action = -1;
  double distance_m = 0, angle_deg = 0, geodesic_m = 0;
  Pose2 source_pose, target_pose;  // ground truth (Markdown only)
  std::string views;               // the image file of its two front views; empty for none (Markdown only)
};

struct GraphAuditReport {
  std::string graph, data, map;
  // The definitions the edges were judged by (Markdown only).
  double closure_distance_m = 0, tolerance_m = 0, closure_angle_deg = 0, tolerance_deg = 0;
  double near_miss_distance_m = 0, near_miss_angle_deg = 0, wormhole_geodesic_m = 0;
  bool geodesic_from_map = false;
  std::int32_t nodes = 0;
  std::int64_t edges = 0;
  std::vector<AuditEdgeClass> classes;  // in the audit's class order
  std::int64_t true_pairs = 0;
  double precision = 0, recall = 0, f1 = 0;
  std::int32_t weak_components = 0, strong_components = 0, largest_strong_component = 0, isolated_nodes = 0;
  DistributionSummary out_degree, in_degree;
  std::int64_t distortion_pairs = 0, unreachable_pairs = 0;
  double spearman = 0, spearman_without_false_edges = 0;
  double fit_slope = 0, fit_intercept = 0, fit_rms_residual = 0;
  std::vector<AuditPair> worst_pairs;  // largest |residual| first
  std::vector<AuditEdge> worst_edges;  // wormholes then spurious, farthest first

  // The edges of the class named `name`; 0 when there is no such class.
  std::int64_t ClassEdges(const std::string& name) const;
};

nlohmann::json GraphAuditJson(const GraphAuditReport& report);
std::string GraphAuditMarkdown(const GraphAuditReport& report);
// The reverse of GraphAuditJson: the Markdown-only fields stay at their defaults; a null
// number reads as NaN.
GraphAuditReport ReadGraphAuditReport(const nlohmann::json& json);

}  // namespace o4a::viz
