#include "o4a/viz/audit_report.h"

#include <algorithm>
#include <sstream>

#include "o4a/viz/report_format.h"

namespace o4a::viz {

namespace {

nlohmann::json DistributionJson(const DistributionSummary& d) {
  return {{"count", d.count},           {"min", Number(d.min)}, {"p10", Number(d.p10)},
          {"median", Number(d.median)}, {"p90", Number(d.p90)}, {"max", Number(d.max)},
          {"mean", Number(d.mean)}};
}

DistributionSummary ReadDistribution(const nlohmann::json& j) {
  DistributionSummary d;
  d.count = ReadInt<std::int64_t>(j, "count");
  d.min = ReadNumber(j, "min");
  d.p10 = ReadNumber(j, "p10");
  d.median = ReadNumber(j, "median");
  d.p90 = ReadNumber(j, "p90");
  d.max = ReadNumber(j, "max");
  d.mean = ReadNumber(j, "mean");
  return d;
}

std::string PoseText(const Pose2& p) {
  return "(" + Fmt(p.x, 3) + ", " + Fmt(p.y, 3) + ", " + Fmt(RadToDeg(p.theta), 3) + "°)";
}

}  // namespace

std::int64_t GraphAuditReport::ClassEdges(const std::string& name) const {
  for (const auto& c : classes)
    if (c.name == name) return c.edges;
  return 0;
}

nlohmann::json GraphAuditJson(const GraphAuditReport& r) {
  nlohmann::json j;
  j["graph"] = r.graph;
  j["data"] = r.data;
  j["map"] = r.map;
  j["geodesic_from_map"] = r.geodesic_from_map;
  j["nodes"] = r.nodes;
  j["edges"] = r.edges;
  for (const auto& c : r.classes) {
    j["edge_classes"][c.name] = c.edges;
    j["weights_by_class"][c.name] = DistributionJson(c.weights);
  }
  j["loop_closures"] = {{"precision", Number(r.precision)},
                        {"recall", Number(r.recall)},
                        {"f1", Number(r.f1)},
                        {"true_pairs", r.true_pairs}};
  j["structure"] = {{"weak_components", r.weak_components},
                    {"strong_components", r.strong_components},
                    {"largest_strong_component", r.largest_strong_component},
                    {"isolated_nodes", r.isolated_nodes},
                    {"out_degree", DistributionJson(r.out_degree)},
                    {"in_degree", DistributionJson(r.in_degree)}};
  j["distortion"] = {{"pairs", r.distortion_pairs},
                     {"unreachable_pairs", r.unreachable_pairs},
                     {"spearman", Number(r.spearman)},
                     {"spearman_without_false_edges", Number(r.spearman_without_false_edges)},
                     {"fit_slope", Number(r.fit_slope)},
                     {"fit_intercept", Number(r.fit_intercept)},
                     {"fit_rms_residual", Number(r.fit_rms_residual)}};
  for (const auto& p : r.worst_pairs)
    j["distortion"]["worst_pairs"].push_back({{"source", p.source},
                                              {"target", p.target},
                                              {"graph_distance", Number(p.graph_distance)},
                                              {"true_distance", Number(p.true_distance)},
                                              {"residual", Number(p.residual)}});
  for (const auto& e : r.worst_edges)
    j["worst_edges"].push_back({{"source", e.source},
                                {"target", e.target},
                                {"class", e.cls},
                                {"weight", e.weight},
                                {"action", e.action},
                                {"distance_m", Number(e.distance_m)},
                                {"angle_deg", Number(e.angle_deg)},
                                {"geodesic_m", Number(e.geodesic_m)}});
  return j;
}

std::string GraphAuditMarkdown(const GraphAuditReport& r) {
  std::ostringstream md;
  md << "# Graph audit\n\n"
     << "Graph `" << r.graph << "` over the frames of `" << r.data << "`; "
     << (!r.map.empty() ? "true geodesics on map `" + r.map + "`"
                        : "no map given: distances are straight lines (a lower bound of geodesics)")
     << ". A true loop closure joins poses ≤ " << r.closure_distance_m << " m (+" << r.tolerance_m
     << ") and ≤ " << r.closure_angle_deg << "° (+" << r.tolerance_deg << ") apart; a near miss ≤ "
     << r.near_miss_distance_m << " m and ≤ " << r.near_miss_angle_deg
     << "°; a wormhole is a spurious edge whose endpoints are > " << r.wormhole_geodesic_m
     << " m apart along the free space.\n\n"
     << "![graph](graph.png)\n\n## Edges\n\n| class | edges | share | d_h p10 | d_h median | d_h p90 "
        "|\n|---|---:|---:|---:|---:|---:|\n";
  for (const auto& c : r.classes) {
    const auto& w = c.weights;
    md << "| " << c.name << " | " << c.edges << " | "
       << Fmt(100.0 * c.edges / std::max<std::int64_t>(1, r.edges), 3) << " % | " << Fmt(w.p10, 3) << " | "
       << Fmt(w.median, 3) << " | " << Fmt(w.p90, 3) << " |\n";
  }
  md << "\n**Loop closures** (non-chain edges) against the ground-truth connectivity (" << r.true_pairs
     << " ordered pairs within tolerance that are not chain edges): precision **" << Fmt(r.precision, 3)
     << "**, recall **" << Fmt(r.recall, 3) << "**, F1 **" << Fmt(r.f1, 3) << "**.\n\n"
     << "## Structure\n\n| | |\n|---|---:|\n| weakly connected components | " << r.weak_components
     << " |\n| strongly connected components | " << r.strong_components << " |\n| largest strong component | "
     << r.largest_strong_component << " nodes |\n| isolated nodes | " << r.isolated_nodes
     << " |\n| out-degree median / p90 / max | " << Fmt(r.out_degree.median) << " / " << Fmt(r.out_degree.p90)
     << " / " << Fmt(r.out_degree.max) << " |\n| in-degree median / p90 / max | " << Fmt(r.in_degree.median)
     << " / " << Fmt(r.in_degree.p90) << " / " << Fmt(r.in_degree.max) << " |\n\n"
     << "## Shortest-path distortion\n\nOver " << r.distortion_pairs
     << " sampled pairs with a directed path (" << r.unreachable_pairs
     << " sampled pairs had none): Spearman ρ = **" << Fmt(r.spearman, 3) << "**; best affine fit d_G ≈ "
     << Fmt(r.fit_slope, 3) << " · d + " << Fmt(r.fit_intercept, 3) << ", RMS residual "
     << Fmt(r.fit_rms_residual, 3) << ". Without its " << r.ClassEdges("spurious") + r.ClassEdges("wormhole")
     << " spurious and wormhole edges the graph would reach Spearman ρ = "
     << Fmt(r.spearman_without_false_edges, 3) << " on the same pairs.\n\n![distortion](distortion.png)\n\n"
     << "| source | target | d_G | true d | residual |\n|---:|---:|---:|---:|---:|\n";
  for (const auto& p : r.worst_pairs)
    md << "| " << p.source << " | " << p.target << " | " << Fmt(p.graph_distance, 4) << " | "
       << Fmt(p.true_distance, 4) << " | " << Fmt(p.residual, 4) << " |\n";
  md << "\n## Worst edges\n\n";
  if (r.worst_edges.empty())
    md << "No spurious edges.\n";
  else
    md << "| source | target | class | d_h | GT poses (x, y, θ) | distance | geodesic | views "
          "|\n|---:|---:|---|---:|---|---:|---:|---|\n";
  for (const auto& e : r.worst_edges)
    md << "| " << e.source << " | " << e.target << " | " << e.cls << " | " << Fmt(e.weight, 3) << " | "
       << PoseText(e.source_pose) << " → " << PoseText(e.target_pose) << " | " << Fmt(e.distance_m, 3)
       << " m | " << Fmt(e.geodesic_m, 3) << " m | "
       << (e.views.empty() ? "" : "[front views](" + e.views + ")") << " |\n";
  return md.str();
}

GraphAuditReport ReadGraphAuditReport(const nlohmann::json& j) {
  GraphAuditReport r;
  r.graph = j.value("graph", "");
  r.data = j.value("data", "");
  r.map = j.value("map", "");
  r.geodesic_from_map = j.value("geodesic_from_map", false);
  r.nodes = ReadInt<std::int32_t>(j, "nodes");
  r.edges = ReadInt<std::int64_t>(j, "edges");
  if (j.contains("edge_classes"))
    for (const auto& [name, count] : j["edge_classes"].items()) {
      AuditEdgeClass c;
      c.name = name;
      c.edges = count.get<std::int64_t>();
      if (j.contains("weights_by_class") && j["weights_by_class"].contains(name))
        c.weights = ReadDistribution(j["weights_by_class"][name]);
      r.classes.push_back(c);
    }
  const nlohmann::json empty = nlohmann::json::object();
  const auto& lc = j.contains("loop_closures") ? j["loop_closures"] : empty;
  r.precision = ReadNumber(lc, "precision");
  r.recall = ReadNumber(lc, "recall");
  r.f1 = ReadNumber(lc, "f1");
  r.true_pairs = ReadInt<std::int64_t>(lc, "true_pairs");
  const auto& st = j.contains("structure") ? j["structure"] : empty;
  r.weak_components = ReadInt<std::int32_t>(st, "weak_components");
  r.strong_components = ReadInt<std::int32_t>(st, "strong_components");
  r.largest_strong_component = ReadInt<std::int32_t>(st, "largest_strong_component");
  r.isolated_nodes = ReadInt<std::int32_t>(st, "isolated_nodes");
  if (st.contains("out_degree")) r.out_degree = ReadDistribution(st["out_degree"]);
  if (st.contains("in_degree")) r.in_degree = ReadDistribution(st["in_degree"]);
  const auto& d = j.contains("distortion") ? j["distortion"] : empty;
  r.distortion_pairs = ReadInt<std::int64_t>(d, "pairs");
  r.unreachable_pairs = ReadInt<std::int64_t>(d, "unreachable_pairs");
  r.spearman = ReadNumber(d, "spearman");
  r.spearman_without_false_edges = ReadNumber(d, "spearman_without_false_edges");
  r.fit_slope = ReadNumber(d, "fit_slope");
  r.fit_intercept = ReadNumber(d, "fit_intercept");
  r.fit_rms_residual = ReadNumber(d, "fit_rms_residual");
  if (d.contains("worst_pairs"))
    for (const auto& p : d["worst_pairs"])
      r.worst_pairs.push_back({ReadInt<std::int32_t>(p, "source"), ReadInt<std::int32_t>(p, "target"),
                               ReadNumber(p, "graph_distance"), ReadNumber(p, "true_distance"),
                               ReadNumber(p, "residual")});
  if (j.contains("worst_edges"))
    for (const auto& e : j["worst_edges"]) {
      AuditEdge a;
      a.source = ReadInt<std::int32_t>(e, "source");
      a.target = ReadInt<std::int32_t>(e, "target");
      a.cls = e.value("class", "");
      a.weight = static_cast<float>(ReadNumber(e, "weight"));
      a.action = ReadInt<int>(e, "action");
      a.distance_m = ReadNumber(e, "distance_m");
      a.angle_deg = ReadNumber(e, "angle_deg");
      a.geodesic_m = ReadNumber(e, "geodesic_m");
      r.worst_edges.push_back(a);
    }
  return r;
}

}  // namespace o4a::viz
