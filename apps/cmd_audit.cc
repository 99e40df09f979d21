// o4a audit graph: the graph-quality audit report of a connectivity graph against GT poses.
#include <CLI/CLI.hpp>
#include <iostream>

#include "analysis_figures.h"
#include "app_context.h"
#include "commands.h"
#include "o4a/analysis/graph_audit.h"
#include "o4a/core/dataset.h"
#include "o4a/core/errors.h"
#include "o4a/viz/audit_report.h"
#include "o4a/viz/image_io.h"
#include "o4a/viz/plot_figure.h"
#include "option_checks.h"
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

viz::DistributionSummary Summary(const analysis::Distribution& d) {
  return {d.count, d.min, d.p10, d.median, d.p90, d.max, d.mean};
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

// The report of audit `a`; `pair_images` are the worst edges' view files, first to last.
viz::GraphAuditReport Report(const AuditRequest& args, const analysis::GraphAudit& a,
                             const analysis::NodeTruth& truth, const std::vector<std::string>& pair_images) {
  viz::GraphAuditReport r;
  r.graph = args.graph;
  r.data = args.data;
  r.map = args.map;
  const analysis::GraphAuditOptions& o = args.options;
  r.closure_distance_m = o.closure_distance_m;
  r.tolerance_m = o.tolerance_m;
  r.closure_angle_deg = o.closure_angle_deg;
  r.tolerance_deg = o.tolerance_deg;
  r.near_miss_distance_m = o.near_miss_distance_m;
  r.near_miss_angle_deg = o.near_miss_angle_deg;
  r.wormhole_geodesic_m = o.wormhole_geodesic_m;
  r.geodesic_from_map = a.geodesic_from_map;
  r.nodes = a.num_nodes;
  r.edges = a.num_edges;
  for (int c = 0; c < analysis::kNumEdgeClasses; ++c)
    r.classes.push_back({analysis::EdgeClassName(static_cast<analysis::EdgeClass>(c)), a.class_counts[c],
                         Summary(a.weight_by_class[c])});
  r.true_pairs = a.true_pairs;
  r.precision = a.precision;
  r.recall = a.recall;
  r.f1 = a.f1;
  r.weak_components = a.weak_components;
  r.strong_components = a.strong_components;
  r.largest_strong_component = a.largest_strong;
  r.isolated_nodes = a.isolated_nodes;
  r.out_degree = Summary(a.out_degree);
  r.in_degree = Summary(a.in_degree);
  r.distortion_pairs = a.distortion_pairs;
  r.unreachable_pairs = a.unreachable_pairs;
  r.spearman = a.spearman;
  r.spearman_without_false_edges = a.spearman_without_false_edges;
  r.fit_slope = a.fit_slope;
  r.fit_intercept = a.fit_intercept;
  r.fit_rms_residual = a.fit_rms;
  for (const auto& p : a.worst_pairs)
    r.worst_pairs.push_back({p.source, p.target, p.graph_distance, p.true_distance, p.residual});
  for (std::size_t k = 0; k < a.worst_edges.size(); ++k) {
    const auto& e = a.worst_edges[k];
    r.worst_edges.push_back({e.source, e.target, analysis::EdgeClassName(e.cls), e.weight, e.action,
                             e.distance_m, e.angle_deg, e.geodesic_m, truth.poses[e.source],
                             truth.poses[e.target], k < pair_images.size() ? pair_images[k] : std::string()});
  }
  return r;
}

}  // namespace

viz::GraphAuditReport RunAuditGraph(const AuditRequest& request) {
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

  const viz::GraphAuditReport report = Report(*args, a, truth, pair_images);
  WriteJson(dir + "/graph_audit.json", viz::GraphAuditJson(report));
  WriteTextAtomically(dir + "/graph_audit.md", viz::GraphAuditMarkdown(report));
  std::cout << a.BriefReport() << "\nwrote " << dir << "/graph_audit.md\n";
  return report;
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
      ->check(PositiveAmount())
      ->capture_default_str();
  graph->add_option("--closure-angle", args->options.closure_angle_deg, "... and this close in heading (deg)")
      ->check(PositiveAmount())
      ->capture_default_str();
  graph
      ->add_option("--wormhole", args->options.wormhole_geodesic_m,
                   "Spurious edges longer than this along the free space (m)")
      ->check(PositiveAmount())
      ->capture_default_str();
  graph->add_option("--image-pairs", args->image_pairs, "Worst edges shown as image pairs")
      ->check(NonNegativeCount())
      ->capture_default_str();
  graph->callback([args] { RunAuditGraph(*args); });
  AddAuditModelCommand(*audit);
}

}  // namespace o4a::app
