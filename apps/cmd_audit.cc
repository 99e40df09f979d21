// o4a audit graph: the graph-quality audit report of a connectivity graph against GT poses.
#include <CLI/CLI.hpp>
#include <iostream>
#include <sstream>

#include "analysis_figures.h"
#include "app_context.h"
#include "commands.h"
#include "o4a/analysis/graph_audit.h"
#include "o4a/core/dataset.h"
#include "o4a/core/errors.h"
#include "o4a/viz/image_io.h"
#include "o4a/viz/plot_figure.h"
#include "report_files.h"
#include "stages.h"

namespace o4a::app {

namespace {

analysis::NodeTruth TruthFromDataset(const DatasetReader& data) {
  analysis::NodeTruth truth;
  for (int env = 0; env < static_cast<int>(data.environments().size()); ++env) {
    const auto poses = data.GroundTruthPoses(env);
    truth.poses.insert(truth.poses.end(), poses.begin(), poses.end());
    truth.env.insert(truth.env.end(), poses.size(), env);
  }
  return truth;
}

// A graph from a file without chain flags (e.g. networkx GraphML): an edge between
// consecutive frames of one trajectory is a chain edge.
ConnectivityGraph MarkChainEdges(const ConnectivityGraph& g, const DatasetReader& data) {
  std::vector<char> has_next(static_cast<std::size_t>(g.num_nodes()), 0);
  for (int env = 0; env < static_cast<int>(data.environments().size()); ++env)
    for (const auto& t : data.Trajectories(env))
      for (std::int64_t k = 0; k + 1 < t.length; ++k) has_next[data.GlobalOffset(env) + t.begin + k] = 1;
  auto edges = g.Edges();
  for (auto& e : edges) e.chain = e.target == e.source + 1 && has_next[e.source];
  return ConnectivityGraph(g.num_nodes(), std::move(edges));
}

nlohmann::json DistributionJson(const analysis::Distribution& d) {
  return {{"count", d.count},           {"min", Number(d.min)}, {"p10", Number(d.p10)},
          {"median", Number(d.median)}, {"p90", Number(d.p90)}, {"max", Number(d.max)},
          {"mean", Number(d.mean)}};
}

// The audit's own sampled pairs, so the picture shows what its numbers are over.
Image DistortionFigure(const analysis::GraphAudit& a) {
  viz::PlotInput in;
  in.title = "Shortest-path distortion: graph distance vs true distance";
  in.notes = {"Spearman rho " + Fmt(a.spearman, 3) + " over " + std::to_string(a.distortion_pairs) +
              " pairs; fit d_G = " + Fmt(a.fit_slope, 3) + " d + " + Fmt(a.fit_intercept, 3)};
  in.x_label = a.geodesic_from_map ? "true geodesic distance (m)" : "straight-line distance (m)";
  in.y_label = "graph distance d_G (sum of d_h)";
  double top = 0;
  for (const auto& p : a.distortion_sample) {
    in.points.push_back({p.true_distance, p.graph_distance, {40, 90, 200}, 2});
    top = std::max(top, p.true_distance);
  }
  in.series.push_back(
      {{0, top}, {a.fit_intercept, a.fit_intercept + a.fit_slope * top}, {210, 40, 40}, 2, false});
  in.legend = {{"sampled pairs", {40, 90, 200}}, {"least-squares affine fit", {210, 40, 40}}};
  return viz::RenderPlot(in);
}

std::string PoseText(const Pose2& p) {
  return "(" + Fmt(p.x, 3) + ", " + Fmt(p.y, 3) + ", " + Fmt(RadToDeg(p.theta), 3) + "°)";
}

}  // namespace

void RunAuditGraph(const AuditRequest& request) {
  const AuditRequest* args = &request;
  const DatasetReader data = DatasetReader::Open(args->data);
  bool has_chain = true;
  ConnectivityGraph g = ReadGraphFile(args->graph, &has_chain);
  if (g.num_nodes() != data.TotalFrames())
    throw InputError(args->graph, "nodes",
                     "has " + std::to_string(g.num_nodes()) + " nodes but " + args->data + " has " +
                         std::to_string(data.TotalFrames()) + " frames");
  if (!has_chain) g = MarkChainEdges(g, data);
  const analysis::NodeTruth truth = TruthFromDataset(data);
  std::unique_ptr<sim::World> world;
  analysis::GeodesicFunction geodesic;
  if (!args->map.empty()) {
    world = MakeWorld(args->map, sim::SimulatorOptions{});
    const sim::World* w = world.get();
    geodesic = [w](int, const Point2& a, const Point2& b, double bound) {
      if (std::isinf(bound)) return w->oracle().Distance(a, b);  // caches the field of b
      const double d = w->oracle().FieldFrom(b, bound).At(a);    // a small field suffices
      return d <= bound ? d : std::numeric_limits<double>::infinity();
    };
  }
  std::cerr << "auditing " << g.num_nodes() << " nodes, " << g.num_edges() << " edges...\n";
  const analysis::GraphAudit a = analysis::AuditGraph(g, truth, geodesic, args->options);
  const std::string dir = args->out;

  // Figures.
  EnsureParentDir(dir + "/graph.png");
  const std::string map_note =
      world ? "true geodesics on map " + args->map : "no map: straight-line distances";
  viz::WritePng(GraphFigure(world.get(), a, truth, "Connectivity graph at ground-truth poses",
                            {args->graph + " (" + std::to_string(a.num_nodes) + " nodes, " +
                                 std::to_string(a.num_edges) + " edges)",
                             map_note}),
                dir + "/graph.png");
  viz::WritePng(DistortionFigure(a), dir + "/distortion.png");
  std::vector<std::string> pair_images;
  for (int k = 0; k < std::min<int>(args->image_pairs, static_cast<int>(a.worst_edges.size())); ++k) {
    const auto& e = a.worst_edges[k];
    auto image = [&](std::int32_t node) {
      int env = truth.env[node];
      return data.ReadImage(env, node - data.GlobalOffset(env), false);
    };
    const std::string name = "edge_" + std::to_string(k) + ".png";
    viz::WritePng(viz::Upscale(viz::HStack({image(e.source), image(e.target)}, 4), 3), dir + "/" + name);
    pair_images.push_back(name);
  }

  // JSON.
  nlohmann::json j;
  j["graph"] = args->graph;
  j["data"] = args->data;
  j["map"] = args->map;
  j["geodesic_from_map"] = a.geodesic_from_map;
  j["nodes"] = a.num_nodes;
  j["edges"] = a.num_edges;
  for (int c = 0; c < analysis::kNumEdgeClasses; ++c) {
    const char* name = analysis::EdgeClassName(static_cast<analysis::EdgeClass>(c));
    j["edge_classes"][name] = a.class_counts[c];
    j["weights_by_class"][name] = DistributionJson(a.weight_by_class[c]);
  }
  j["loop_closures"] = {{"precision", Number(a.precision)},
                        {"recall", Number(a.recall)},
                        {"f1", Number(a.f1)},
                        {"true_pairs", a.true_pairs}};
  j["structure"] = {
      {"weak_components", a.weak_components},         {"strong_components", a.strong_components},
      {"largest_strong_component", a.largest_strong}, {"isolated_nodes", a.isolated_nodes},
      {"out_degree", DistributionJson(a.out_degree)}, {"in_degree", DistributionJson(a.in_degree)}};
  j["distortion"] = {{"pairs", a.distortion_pairs},
                     {"unreachable_pairs", a.unreachable_pairs},
                     {"spearman", Number(a.spearman)},
                     {"spearman_without_false_edges", Number(a.spearman_without_false_edges)},
                     {"fit_slope", Number(a.fit_slope)},
                     {"fit_intercept", Number(a.fit_intercept)},
                     {"fit_rms_residual", Number(a.fit_rms)}};
  for (const auto& p : a.worst_pairs)
    j["distortion"]["worst_pairs"].push_back({{"source", p.source},
                                              {"target", p.target},
                                              {"graph_distance", Number(p.graph_distance)},
                                              {"true_distance", Number(p.true_distance)},
                                              {"residual", Number(p.residual)}});
  for (const auto& e : a.worst_edges)
    j["worst_edges"].push_back({{"source", e.source},
                                {"target", e.target},
                                {"class", analysis::EdgeClassName(e.cls)},
                                {"weight", e.weight},
                                {"action", e.action},
                                {"distance_m", Number(e.distance_m)},
                                {"angle_deg", Number(e.angle_deg)},
                                {"geodesic_m", Number(e.geodesic_m)}});
  WriteJson(dir + "/graph_audit.json", j);

  // Markdown.
  std::ostringstream md;
  md << "# Graph audit\n\n"
     << "Graph `" << args->graph << "` over the frames of `" << args->data << "`; "
     << (world ? "true geodesics on map `" + args->map + "`"
               : "no map given: distances are straight lines (a lower bound of geodesics)")
     << ". A true loop closure joins poses ≤ " << args->options.closure_distance_m << " m (+"
     << args->options.tolerance_m << ") and ≤ " << args->options.closure_angle_deg << "° (+"
     << args->options.tolerance_deg << ") apart; a near miss ≤ " << args->options.near_miss_distance_m
     << " m and ≤ " << args->options.near_miss_angle_deg
     << "°; a wormhole is a spurious edge whose endpoints are > " << args->options.wormhole_geodesic_m
     << " m apart along the free space.\n\n"
     << "![graph](graph.png)\n\n## Edges\n\n| class | edges | share | d_h p10 | d_h median | d_h p90 "
        "|\n|---|---:|---:|---:|---:|---:|\n";
  for (int c = 0; c < analysis::kNumEdgeClasses; ++c) {
    const auto& w = a.weight_by_class[c];
    md << "| " << analysis::EdgeClassName(static_cast<analysis::EdgeClass>(c)) << " | " << a.class_counts[c]
       << " | " << Fmt(100.0 * a.class_counts[c] / std::max<std::int64_t>(1, a.num_edges), 3) << " % | "
       << Fmt(w.p10, 3) << " | " << Fmt(w.median, 3) << " | " << Fmt(w.p90, 3) << " |\n";
  }
  md << "\n**Loop closures** (non-chain edges) against the ground-truth connectivity (" << a.true_pairs
     << " ordered pairs within tolerance that are not chain edges): precision **" << Fmt(a.precision, 3)
     << "**, recall **" << Fmt(a.recall, 3) << "**, F1 **" << Fmt(a.f1, 3) << "**.\n\n"
     << "## Structure\n\n| | |\n|---|---:|\n| weakly connected components | " << a.weak_components
     << " |\n| strongly connected components | " << a.strong_components << " |\n| largest strong component | "
     << a.largest_strong << " nodes |\n| isolated nodes | " << a.isolated_nodes
     << " |\n| out-degree median / p90 / max | " << Fmt(a.out_degree.median) << " / " << Fmt(a.out_degree.p90)
     << " / " << Fmt(a.out_degree.max) << " |\n| in-degree median / p90 / max | " << Fmt(a.in_degree.median)
     << " / " << Fmt(a.in_degree.p90) << " / " << Fmt(a.in_degree.max) << " |\n\n"
     << "## Shortest-path distortion\n\nOver " << a.distortion_pairs
     << " sampled pairs with a directed path (" << a.unreachable_pairs
     << " sampled pairs had none): Spearman ρ = **" << Fmt(a.spearman, 3) << "**; best affine fit d_G ≈ "
     << Fmt(a.fit_slope, 3) << " · d + " << Fmt(a.fit_intercept, 3) << ", RMS residual " << Fmt(a.fit_rms, 3)
     << ". Without its " << a.class_counts[static_cast<int>(analysis::EdgeClass::kSpurious)] +
                                a.class_counts[static_cast<int>(analysis::EdgeClass::kWormhole)]
     << " spurious and wormhole edges the graph would reach Spearman ρ = "
     << Fmt(a.spearman_without_false_edges, 3) << " on the same pairs.\n\n![distortion](distortion.png)\n\n"
     << "| source | target | d_G | true d | residual |\n|---:|---:|---:|---:|---:|\n";
  for (const auto& p : a.worst_pairs)
    md << "| " << p.source << " | " << p.target << " | " << Fmt(p.graph_distance, 4) << " | "
       << Fmt(p.true_distance, 4) << " | " << Fmt(p.residual, 4) << " |\n";
  md << "\n## Worst edges\n\n";
  if (a.worst_edges.empty())
    md << "No spurious edges.\n";
  else
    md << "| source | target | class | d_h | GT poses (x, y, θ) | distance | geodesic | views "
          "|\n|---:|---:|---|---:|---|---:|---:|---|\n";
  for (std::size_t k = 0; k < a.worst_edges.size(); ++k) {
    const auto& e = a.worst_edges[k];
    md << "| " << e.source << " | " << e.target << " | " << analysis::EdgeClassName(e.cls) << " | "
       << Fmt(e.weight, 3) << " | " << PoseText(truth.poses[e.source]) << " → "
       << PoseText(truth.poses[e.target]) << " | " << Fmt(e.distance_m, 3) << " m | " << Fmt(e.geodesic_m, 3)
       << " m | " << (k < pair_images.size() ? "[front views](" + pair_images[k] + ")" : "") << " |\n";
  }
  WriteTextAtomically(dir + "/graph_audit.md", md.str());
  std::cout << a.BriefReport() << "\nwrote " << dir << "/graph_audit.md\n";
}

void AddAuditCommands(CLI::App& app) {
  auto args = std::make_shared<AuditRequest>();
  auto* audit = app.add_subcommand("audit", "Audits of what was learned");
  audit->require_subcommand(1);
  auto* graph = audit->add_subcommand(
      "graph",
      "Graph-quality audit: edge classes, loop-closure precision/recall, structure, path distortion");
  graph->add_option("--graph", args->graph, "graph.h5 (o4a graph build) or GraphML (o4a's or networkx's)")
      ->required();
  graph->add_option("--data", args->data, "The dataset whose frames are the graph's nodes (for GT poses)")
      ->required();
  graph->add_option("--map", args->map,
                    "Map for true geodesics (built-in name or YAML); without it, straight lines");
  graph->add_option("--out", args->out, "Output folder: graph_audit.md, graph_audit.json, PNGs")->required();
  graph
      ->add_option("--closure-distance", args->options.closure_distance_m,
                   "A true closure: poses this close (m)")
      ->capture_default_str();
  graph->add_option("--closure-angle", args->options.closure_angle_deg, "... and this close in heading (deg)")
      ->capture_default_str();
  graph
      ->add_option("--wormhole", args->options.wormhole_geodesic_m,
                   "Spurious edges longer than this along the free space (m)")
      ->capture_default_str();
  graph->add_option("--image-pairs", args->image_pairs, "Worst edges shown as image pairs")
      ->capture_default_str();
  graph->callback([args] { RunAuditGraph(*args); });
  AddAuditModelCommand(*audit);
}

}  // namespace o4a::app
