#pragma once
// The topology report as a value: does the learned latent space recover the map? The Isomap
// (of h or of the graph) and the PCA of g(x), each aligned to the map and judged by alpha
// persistence against the map's holes; written as topology_report.json and
// topology_report.md (their figures beside them), and read back from the JSON by a pipeline
// that keeps a finished stage.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace o4a::viz {

struct TopologyHole {  // a significant hole of the aligned embedding
  double birth = 0, death = 0, persistence = 0;
  double x = 0, y = 0;        // its centre in the map frame
  int matched_obstacle = -1;  // the map hole it sits in, -1 for none
  double distance_m = 0;
};

// One embedding judged against the map.
struct EmbeddingVerdict {
  std::string name;           // "Isomap of the graph", "PCA of g(x)"
  std::string figure_prefix;  // its figures: PREFIX_aligned.png, PREFIX_persistence.png (Markdown only)
  std::string error;          // why it could not be judged; empty when it was
  // The alignment to the map.
  double scale = 0, rotation_deg = 0;
  bool reflected = false;
  double rmse_m = 0, median_error_m = 0, diameter_m = 0, rmse_normalised = 0;
  // Against the ground-truth positions.
  double trustworthiness = 0, continuity = 0, procrustes_disparity = 0, distance_spearman = 0;
  // The topology check.
  int expected_b0 = 0, expected_b1 = 0, found_b0 = 0, found_b1 = 0;
  double alpha_scale_m = 0;
  int b0_at_scale = 0, b1_at_scale = 0;
  double min_persistence_m = 0;
  int matched_obstacles = 0;
  bool pass = false;
  std::vector<TopologyHole> holes;  // longest first
};

struct MapHoleSummary {
  int id = 0;
  double area_m2 = 0, x = 0, y = 0;
};

struct TopologyReport {
  std::string embeddings, data, env, map;
  std::int64_t frames = 0;
  // Isomap.
  std::int64_t isomap_nodes = 0;
  std::int32_t isomap_components = 0;
  std::int64_t isomap_dropped = 0;
  int isomap_landmarks = 0;
  double isomap_seconds = 0;
  std::vector<double> isomap_eigenvalues;
  bool isomap_on_graph = false;
  std::string isomap_summary;  // its one-line report (Markdown only)
  // Stress refinement.
  bool stress_refined = false;
  double stress_initial = 0, stress_final = 0;
  std::int64_t stress_pairs = 0;
  std::string stress_summary;   // (Markdown only)
  double min_hole_area_m2 = 0;  // the map's holes are obstacles this large (Markdown only)
  std::vector<MapHoleSummary> map_holes;
  std::vector<double> pca_h_explained;
  bool has_pca_g = false;  // the bundle has this environment's p+
  std::vector<double> pca_g_explained;
  std::vector<EmbeddingVerdict> verdicts;  // the Isomap's, then g(x)'s PCA's when has_pca_g
  bool pass = false;                       // the Isomap's verdict
};

nlohmann::json TopologyReportJson(const TopologyReport& report);
std::string TopologyReportMarkdown(const TopologyReport& report);
// The reverse of TopologyReportJson; the Markdown-only fields stay empty, a null number reads
// as NaN.
TopologyReport ReadTopologyReport(const nlohmann::json& json);

}  // namespace o4a::viz
