// o4a topology: does the learned latent space recover the map? Isomap of the embeddings
// (or of the graph), stress refinement, alignment to the GT map, alpha-persistence topology
// check against the map's holes, and PCA renderings of g(x) and of h (the paper's Fig. 4).
#include <CLI/CLI.hpp>
#include <iostream>

#include "analysis_figures.h"
#include "app_context.h"
#include "commands.h"
#include "o4a/analysis/alignment.h"
#include "o4a/analysis/embedding_quality.h"
#include "o4a/analysis/isomap.h"
#include "o4a/analysis/pca.h"
#include "o4a/analysis/stress_refinement.h"
#include "o4a/analysis/topology_check.h"
#include "o4a/core/dataset.h"
#include "o4a/core/embeddings_file.h"
#include "o4a/core/environment_slice.h"
#include "o4a/core/errors.h"
#include "o4a/core/shuffle.h"
#include "o4a/learn/models.h"
#include "o4a/sim/occupancy_map.h"
#include "o4a/viz/image_io.h"
#include "o4a/viz/topology_report.h"
#include "option_checks.h"
#include "report_files.h"
#include "stages.h"

namespace o4a::app {

namespace {

struct EmbeddingVerdict {
  std::string name;
  analysis::AlignmentResult alignment;
  analysis::PersistenceDiagram diagram;
  analysis::TopologyCheck check;
  double trustworthiness = 0, continuity = 0, disparity = 0, spearman = 0;
  std::string error;  // why it could not be judged (e.g. a degenerate, collinear embedding)
};

EmbeddingVerdict Judge(const std::string& name, const PointTable& embedding, const PointTable& truth,
                       const analysis::MapHoles& holes, const TopologyRequest& args) {
  EmbeddingVerdict v;
  v.name = name;
  try {
    v.alignment = analysis::AlignToMap(embedding, truth, analysis::AlignmentOptions{});
    v.diagram = analysis::AlphaPersistence2D(v.alignment.aligned);
    v.check = analysis::CheckTopology(holes, v.alignment.aligned, v.diagram, args.check);
    v.trustworthiness = analysis::Trustworthiness(truth, embedding, args.quality_k, 2000);
    v.continuity = analysis::Continuity(truth, embedding, args.quality_k, 2000);
    v.disparity = analysis::ProcrustesDisparity(truth, embedding);
    v.spearman = analysis::DistanceSpearman(truth, embedding, 100000);
  } catch (const InputError& e) {
    v.error = e.what();
    v.check.pass = false;
  }
  return v;
}

// A verdict as the report holds it; `prefix` names its figures.
viz::EmbeddingVerdict ReportVerdict(const EmbeddingVerdict& v, const std::string& prefix) {
  viz::EmbeddingVerdict r;
  r.name = v.name;
  r.figure_prefix = prefix;
  r.error = v.error;
  if (!v.error.empty()) return r;
  r.scale = v.alignment.transform.scale;
  r.rotation_deg = RadToDeg(v.alignment.transform.rotation_rad);
  r.reflected = v.alignment.transform.reflect;
  r.rmse_m = v.alignment.rmse_m;
  r.median_error_m = v.alignment.median_error_m;
  r.diameter_m = v.alignment.diameter_m;
  r.rmse_normalised = v.alignment.rmse_normalised;
  r.trustworthiness = v.trustworthiness;
  r.continuity = v.continuity;
  r.procrustes_disparity = v.disparity;
  r.distance_spearman = v.spearman;
  const analysis::TopologyCheck& c = v.check;
  r.expected_b0 = c.expected_b0;
  r.expected_b1 = c.expected_b1;
  r.found_b0 = c.found_b0;
  r.found_b1 = c.found_b1;
  r.alpha_scale_m = c.alpha_scale;
  r.b0_at_scale = c.b0_at_scale;
  r.b1_at_scale = c.b1_at_scale;
  r.min_persistence_m = c.min_persistence;
  r.matched_obstacles = c.matched_obstacles;
  r.pass = c.pass;
  for (const auto& h : c.holes)
    r.holes.push_back(
        {h.bar.birth, h.bar.death, h.bar.Persistence(), h.map_x, h.map_y, h.matched_hole, h.distance_m});
  return r;
}

}  // namespace

viz::TopologyReport RunTopology(const TopologyRequest& request) {
  const TopologyRequest* args = &request;
  const DatasetReader data = DatasetReader::Open(args->data);
  const int env = args->env.empty() ? 0 : data.FindEnvironment(args->env);
  if (env < 0) throw InputError(args->data, "--env", "no environment named '" + args->env + "'");
  const std::string env_name = data.environments()[env].name;
  const Embeddings e = ReadEmbeddings(args->embeddings);
  if (e.num != data.TotalFrames())
    throw InputError(args->embeddings, "embeddings",
                     "has " + std::to_string(e.num) + " rows but " + args->data + " has " +
                         std::to_string(data.TotalFrames()) + " frames");
  const NodeRange frames = EnvironmentRange(data, env);  // the embeddings' rows are the dataset's frames
  const std::int64_t first = frames.begin, count = frames.size();
  const std::vector<Pose2> poses = data.GroundTruthPoses(env);
  PointTable h;
  h.rows = count;
  h.cols = static_cast<int>(e.dim);
  const std::vector<float> rows = SliceRows(e, frames);
  h.values.assign(rows.begin(), rows.end());
  PointTable positions;
  positions.rows = count;
  positions.cols = 2;
  for (const auto& p : poses) positions.values.insert(positions.values.end(), {p.x, p.y});

  // Isomap (on the kNN graph of h, or on the given graph), then stress refinement.
  analysis::NeighborGraph neighbours;
  std::vector<viz::MapLine> graph_lines;  // drawn on the ground-truth panel
  if (!args->graph.empty()) {
    const ConnectivityGraph g = ReadGraphFile(args->graph);
    if (g.num_nodes() != data.TotalFrames())
      throw InputError(args->graph, "nodes", "does not match the dataset's frame count");
    std::vector<std::int32_t> nodes;
    for (std::int64_t i = 0; i < count; ++i) nodes.push_back(static_cast<std::int32_t>(first + i));
    neighbours = analysis::Undirected(g).Induced(nodes);
    Rng rng(1);
    auto edges = g.Edges();
    Shuffle(&rng, &edges);
    for (const auto& ed : edges) {
      if (graph_lines.size() >= 4000) break;
      if (!frames.Contains(ed.source) || !frames.Contains(ed.target)) continue;
      graph_lines.push_back({poses[ed.source - first].position(), poses[ed.target - first].position(),
                             ed.chain ? viz::Rgb{150, 150, 150} : viz::Rgb{220, 40, 40}, 1});
    }
  } else {
    neighbours = analysis::BuildKnnGraph(h, args->isomap.k);
  }
  ProgressBar bar("isomap", std::cerr, IsTerminal(std::cerr));
  const analysis::IsomapResult iso = analysis::IsomapFromGraph(neighbours, args->isomap, bar.AsCallback());
  bar.Finish();
  std::cerr << iso.BriefReport() << "\n";
  PointTable embedding = iso.embedding;
  analysis::StressSummary stress;
  if (args->refine) {
    stress = analysis::RefineStress(neighbours.Induced(iso.nodes), &embedding, analysis::StressOptions{});
    std::cerr << stress.BriefReport() << "\n";
  }
  const PointTable truth = analysis::SelectRows(positions, iso.nodes);
  std::vector<Pose2> node_poses;
  for (auto n : iso.nodes) node_poses.push_back(poses[n]);
  const auto colours = ColoursByXPlusY(node_poses);

  const auto world = MakeWorld(args->map, sim::SimulatorOptions{});
  const analysis::MapHoles holes =
      analysis::FindMapHoles(world->space().mask, world->space().geometry, sim::kMinHoleAreaM2);
  std::vector<EmbeddingVerdict> verdicts;
  verdicts.push_back(
      Judge(args->graph.empty() ? "Isomap of h" : "Isomap of the graph", embedding, truth, holes, *args));

  // PCA of g(x) (when the bundle has this environment's p+) and of h.
  const auto models = learn::Models::Load(args->bundle);
  const int g_index = models->GeodesicIndex(env_name);
  const std::string dir = args->out;
  EnsureParentDir(dir + "/x.png");
  const auto all_colours = ColoursByXPlusY(poses);
  std::vector<viz::LegendEntry> gt_legend;
  if (!graph_lines.empty())
    gt_legend = {{"graph: chain edges", {150, 150, 150}},
                 {"graph: loop closures (up to 4,000 edges drawn)", {220, 40, 40}}};
  std::vector<Image> fig4 = {
      PointsOverMap(*world, positions, all_colours, "Ground truth: frames at their poses",
                    {"map " + args->map + ", coloured by x + y"}, gt_legend, graph_lines)};
  analysis::PcaResult pca_g;
  if (g_index >= 0) {
    PointTable code;
    code.rows = count;
    code.cols = models->code_dim();
    std::vector<float> out(static_cast<std::size_t>(count) * code.cols);
    models->GeodesicCode(g_index, rows.data(), static_cast<int>(count), out.data());
    code.values.assign(out.begin(), out.end());
    pca_g = analysis::Pca(code, 2);
    fig4.push_back(ScatterFigure(pca_g.projected, all_colours, "PCA of g(x), the geodesic regressor's code",
                                 "PC 1", "PC 2",
                                 {"explained variance " + Fmt(100 * pca_g.explained_ratio[0], 3) + " % + " +
                                  Fmt(100 * pca_g.explained_ratio[1], 3) + " %"}));
    verdicts.push_back(Judge("PCA of g(x)", pca_g.projected, positions, holes, *args));
  }
  const analysis::PcaResult pca_h = analysis::Pca(h, 2);
  viz::WritePng(viz::HStack(fig4, 8), dir + "/fig4_pca_g.png");
  viz::WritePng(
      ScatterFigure(pca_h.projected, all_colours, "PCA of the backbone embeddings h", "PC 1", "PC 2",
                    {"explained variance " + Fmt(100 * pca_h.explained_ratio[0], 3) + " % + " +
                     Fmt(100 * pca_h.explained_ratio[1], 3) + " %"}),
      dir + "/pca_h.png");
  const char* prefixes[] = {"isomap", "pca_g"};
  for (std::size_t i = 0; i < verdicts.size(); ++i) {
    const auto& v = verdicts[i];
    if (!v.error.empty()) continue;
    const auto& c = i == 0 ? colours : all_colours;
    std::vector<viz::LegendEntry> legend = {
        {"learned points after alignment, coloured by GT x + y", viz::Rgb{60, 60, 200}}};
    viz::WritePng(
        PointsOverMap(*world, v.alignment.aligned, c, v.name + " aligned to the map",
                      {v.alignment.BriefReport().substr(0, 110), v.check.BriefReport().substr(0, 110)},
                      legend),
        dir + "/" + prefixes[i] + "_aligned.png");
    viz::WritePng(PersistenceFigure(v.diagram, "Alpha persistence: " + v.name, v.check.min_persistence),
                  dir + "/" + prefixes[i] + "_persistence.png");
  }

  viz::TopologyReport report;
  report.embeddings = args->embeddings;
  report.data = args->data;
  report.env = env_name;
  report.map = args->map;
  report.frames = count;
  report.isomap_nodes = static_cast<std::int64_t>(iso.nodes.size());
  report.isomap_components = iso.components;
  report.isomap_dropped = iso.dropped;
  report.isomap_landmarks = iso.landmarks_used;
  report.isomap_seconds = iso.seconds;
  report.isomap_eigenvalues = iso.eigenvalues;
  report.isomap_on_graph = !args->graph.empty();
  report.isomap_summary = iso.BriefReport();
  report.stress_refined = args->refine;
  report.stress_initial = stress.initial_stress;
  report.stress_final = stress.final_stress;
  report.stress_pairs = stress.pairs;
  report.stress_summary = stress.BriefReport();
  report.min_hole_area_m2 = sim::kMinHoleAreaM2;
  for (const auto& mh : holes.holes) report.map_holes.push_back({mh.id, mh.area_m2, mh.cx, mh.cy});
  report.pca_h_explained = pca_h.explained_ratio;
  report.has_pca_g = g_index >= 0;
  report.pca_g_explained = pca_g.explained_ratio;
  for (std::size_t i = 0; i < verdicts.size(); ++i)
    report.verdicts.push_back(ReportVerdict(verdicts[i], prefixes[i]));
  report.pass = verdicts[0].check.pass;
  WriteJson(dir + "/topology_report.json", viz::TopologyReportJson(report));
  WriteTextAtomically(dir + "/topology_report.md", viz::TopologyReportMarkdown(report));
  std::cout << verdicts[0].name << ": " << verdicts[0].check.BriefReport() << "\n"
            << verdicts[0].alignment.BriefReport() << "\nwrote " << dir << "/topology_report.md\n";
  return report;
}

void AddTopologyCommand(CLI::App& app) {
  auto args = std::make_shared<TopologyRequest>();
  auto* cmd = app.add_subcommand(
      "topology",
      "Topology report: Isomap + alignment + alpha-persistence check vs the map, and PCA of g(x) and h");
  cmd->add_option("--embeddings", args->embeddings, "embeddings.h5 (o4a embed)")->required();
  cmd->add_option("--bundle", args->bundle, "Model bundle (for g(x) of the geodesic regressor)")->required();
  cmd->add_option("--data", args->data, "The dataset the embeddings came from (GT poses)")->required();
  cmd->add_option("--map", args->map, "The environment's map (built-in name or YAML)")->required();
  cmd->add_option("--env", args->env, "Environment of the dataset (default: the first)");
  cmd->add_option("--graph", args->graph,
                  "Run Isomap on this connectivity graph instead of a kNN graph of h");
  cmd->add_option("--out", args->out, "Output folder: topology_report.md, topology_report.json, PNGs")
      ->required();
  cmd->add_option("--k", args->isomap.k, "kNN of the Isomap graph")
      ->check(PositiveCount())
      ->capture_default_str();
  cmd->add_option("--landmarks", args->isomap.landmarks, "Isomap landmarks (-1 automatic, 0 all)")
      ->check(CLI::Range(-1, 1 << 30))
      ->capture_default_str();
  cmd->add_flag("!--no-refine", args->refine, "Skip the Ceres stress refinement");
  cmd->callback([args] { RunTopology(*args); });
}

}  // namespace o4a::app
