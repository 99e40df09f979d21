#include "o4a/viz/topology_report.h"

#include <limits>
#include <sstream>

#include "o4a/viz/report_format.h"

namespace o4a::viz {

namespace {

nlohmann::json VerdictJson(const EmbeddingVerdict& v) {
  if (!v.error.empty()) return {{"error", v.error}, {"topology", {{"pass", false}}}};
  nlohmann::json holes = nlohmann::json::array();
  for (const auto& h : v.holes)
    holes.push_back({{"birth", Number(h.birth)},
                     {"death", Number(h.death)},
                     {"persistence", Number(h.persistence)},
                     {"x", Number(h.x)},
                     {"y", Number(h.y)},
                     {"matched_obstacle", h.matched_obstacle},
                     {"distance_m", Number(h.distance_m)}});
  return {{"alignment",
           {{"scale", Number(v.scale)},
            {"rotation_deg", Number(v.rotation_deg)},
            {"reflected", v.reflected},
            {"rmse_m", Number(v.rmse_m)},
            {"median_error_m", Number(v.median_error_m)},
            {"diameter_m", Number(v.diameter_m)},
            {"rmse_normalised", Number(v.rmse_normalised)}}},
          {"quality",
           {{"trustworthiness", Number(v.trustworthiness)},
            {"continuity", Number(v.continuity)},
            {"procrustes_disparity", Number(v.procrustes_disparity)},
            {"distance_spearman", Number(v.distance_spearman)}}},
          {"topology",
           {{"expected_b0", v.expected_b0},
            {"expected_b1", v.expected_b1},
            {"found_b0", v.found_b0},
            {"found_b1", v.found_b1},
            {"alpha_scale_m", Number(v.alpha_scale_m)},
            {"b0_at_scale", v.b0_at_scale},
            {"b1_at_scale", v.b1_at_scale},
            {"min_persistence_m", Number(v.min_persistence_m)},
            {"matched_obstacles", v.matched_obstacles},
            {"pass", v.pass},
            {"holes", holes}}}};
}

void VerdictMarkdown(std::ostringstream& md, const EmbeddingVerdict& v) {
  if (!v.error.empty()) {
    md << "## " << v.name << "\n\n**Not judged**: " << v.error << ".\n\n";
    return;
  }
  md << "## " << v.name << "\n\n"
     << "**Topology " << (v.pass ? "PASS" : "FAIL") << "**: the map has b0 = " << v.expected_b0
     << ", b1 = " << v.expected_b1 << "; the aligned embedding has " << v.found_b0 << " component(s) and "
     << v.found_b1 << " hole(s) that persist ≥ " << Fmt(v.min_persistence_m, 3)
     << " m (a fixed fraction of the map's diagonal), matching " << v.matched_obstacles << " of "
     << v.expected_b1 << " obstacles. At alpha = " << Fmt(v.alpha_scale_m, 3)
     << " m its alpha complex has b0 = " << v.b0_at_scale << ", b1 = " << v.b1_at_scale
     << " (every bar counted).\n\n"
     << "| metric | value |\n|---|---:|\n"
     << "| alignment RMSE | " << Fmt(v.rmse_m, 3) << " m (" << Fmt(100 * v.rmse_normalised, 3) << " % of the "
     << Fmt(v.diameter_m, 3) << " m diameter) |\n"
     << "| median alignment error | " << Fmt(v.median_error_m, 3) << " m |\n"
     << "| trustworthiness / continuity (k = 10, vs GT positions) | " << Fmt(v.trustworthiness, 4) << " / "
     << Fmt(v.continuity, 4) << " |\n"
     << "| Procrustes disparity vs GT | " << Fmt(v.procrustes_disparity, 4) << " |\n"
     << "| Spearman ρ of pairwise distances vs GT | " << Fmt(v.distance_spearman, 4) << " |\n\n";
  if (!v.holes.empty()) {
    md << "| hole | birth | death | centre (map) | obstacle |\n|---:|---:|---:|---|---|\n";
    for (std::size_t i = 0; i < v.holes.size(); ++i) {
      const auto& h = v.holes[i];
      md << "| " << i << " | " << Fmt(h.birth, 3) << " | " << Fmt(h.death, 3) << " | (" << Fmt(h.x, 3) << ", "
         << Fmt(h.y, 3) << ") | "
         << (h.matched_obstacle >= 0 ? "#" + std::to_string(h.matched_obstacle) : std::string("none"))
         << " |\n";
    }
    md << "\n";
  }
  md << "![" << v.name << " aligned](" << v.figure_prefix << "_aligned.png) ![persistence]("
     << v.figure_prefix << "_persistence.png)\n\n";
}

bool ReadBool(const nlohmann::json& j, const char* key) {
  const auto& v = Member(j, key);
  return v.is_boolean() && v.get<bool>();
}

std::vector<double> ReadNumbers(const nlohmann::json& j, const char* key) {
  std::vector<double> out;
  for (const auto& v : Member(j, key))
    out.push_back(v.is_number() ? v.get<double>() : std::numeric_limits<double>::quiet_NaN());
  return out;
}

EmbeddingVerdict ReadVerdict(const nlohmann::json& j) {
  EmbeddingVerdict v;
  v.error = j.value("error", "");
  const auto& a = Member(j, "alignment");
  v.scale = ReadNumber(a, "scale");
  v.rotation_deg = ReadNumber(a, "rotation_deg");
  v.reflected = ReadBool(a, "reflected");
  v.rmse_m = ReadNumber(a, "rmse_m");
  v.median_error_m = ReadNumber(a, "median_error_m");
  v.diameter_m = ReadNumber(a, "diameter_m");
  v.rmse_normalised = ReadNumber(a, "rmse_normalised");
  const auto& q = Member(j, "quality");
  v.trustworthiness = ReadNumber(q, "trustworthiness");
  v.continuity = ReadNumber(q, "continuity");
  v.procrustes_disparity = ReadNumber(q, "procrustes_disparity");
  v.distance_spearman = ReadNumber(q, "distance_spearman");
  const auto& t = Member(j, "topology");
  v.expected_b0 = ReadInt<int>(t, "expected_b0");
  v.expected_b1 = ReadInt<int>(t, "expected_b1");
  v.found_b0 = ReadInt<int>(t, "found_b0");
  v.found_b1 = ReadInt<int>(t, "found_b1");
  v.alpha_scale_m = ReadNumber(t, "alpha_scale_m");
  v.b0_at_scale = ReadInt<int>(t, "b0_at_scale");
  v.b1_at_scale = ReadInt<int>(t, "b1_at_scale");
  v.min_persistence_m = ReadNumber(t, "min_persistence_m");
  v.matched_obstacles = ReadInt<int>(t, "matched_obstacles");
  v.pass = ReadBool(t, "pass");
  for (const auto& h : Member(t, "holes"))
    v.holes.push_back({ReadNumber(h, "birth"), ReadNumber(h, "death"), ReadNumber(h, "persistence"),
                       ReadNumber(h, "x"), ReadNumber(h, "y"), ReadInt<int>(h, "matched_obstacle"),
                       ReadNumber(h, "distance_m")});
  return v;
}

}  // namespace

nlohmann::json TopologyReportJson(const TopologyReport& r) {
  nlohmann::json j;
  j["embeddings"] = r.embeddings;
  j["data"] = r.data;
  j["env"] = r.env;
  j["map"] = r.map;
  j["frames"] = r.frames;
  j["isomap"] = {{"nodes", r.isomap_nodes},      {"components", r.isomap_components},
                 {"dropped", r.isomap_dropped},  {"landmarks", r.isomap_landmarks},
                 {"seconds", r.isomap_seconds},  {"eigenvalues", r.isomap_eigenvalues},
                 {"on_graph", r.isomap_on_graph}};
  j["stress"] = {{"refined", r.stress_refined},
                 {"initial", Number(r.stress_initial)},
                 {"final", Number(r.stress_final)},
                 {"pairs", r.stress_pairs}};
  nlohmann::json map_holes = nlohmann::json::array();
  for (const auto& h : r.map_holes)
    map_holes.push_back({{"id", h.id}, {"area_m2", h.area_m2}, {"x", h.x}, {"y", h.y}});
  j["map_holes"] = map_holes;
  j["pca_h_explained"] = r.pca_h_explained;
  if (r.has_pca_g) j["pca_g_explained"] = r.pca_g_explained;
  if (!r.verdicts.empty()) j["isomap_verdict"] = VerdictJson(r.verdicts[0]);
  if (r.verdicts.size() > 1) j["pca_g_verdict"] = VerdictJson(r.verdicts[1]);
  j["pass"] = r.pass;
  return j;
}

std::string TopologyReportMarkdown(const TopologyReport& r) {
  std::ostringstream md;
  md << "# Topology report\n\nEmbeddings `" << r.embeddings << "` of environment `" << r.env << "` ("
     << r.frames << " frames) against map `" << r.map << "`, which has " << r.map_holes.size()
     << " hole(s) (obstacles enclosed by the navigable space, ≥ " << r.min_hole_area_m2 << " m²):";
  for (const auto& h : r.map_holes)
    md << " #" << h.id << " at (" << Fmt(h.x, 3) << ", " << Fmt(h.y, 3) << "), " << Fmt(h.area_m2, 3)
       << " m²;";
  md << "\n\n" << r.isomap_summary << ".";
  if (r.stress_refined) md << " " << r.stress_summary << ".";
  md << "\n\n";
  for (const auto& v : r.verdicts) VerdictMarkdown(md, v);
  if (!r.has_pca_g) md << "The bundle has no geodesic regressor for `" << r.env << "`: no PCA of g(x).\n\n";
  md << "## PCA renderings (paper Fig. 4)\n\n![Fig. 4](fig4_pca_g.png)\n\n![PCA of h](pca_h.png)\n";
  return md.str();
}

TopologyReport ReadTopologyReport(const nlohmann::json& j) {
  TopologyReport r;
  r.embeddings = j.value("embeddings", "");
  r.data = j.value("data", "");
  r.env = j.value("env", "");
  r.map = j.value("map", "");
  r.frames = ReadInt<std::int64_t>(j, "frames");
  const auto& iso = Member(j, "isomap");
  r.isomap_nodes = ReadInt<std::int64_t>(iso, "nodes");
  r.isomap_components = ReadInt<std::int32_t>(iso, "components");
  r.isomap_dropped = ReadInt<std::int64_t>(iso, "dropped");
  r.isomap_landmarks = ReadInt<int>(iso, "landmarks");
  r.isomap_seconds = ReadNumber(iso, "seconds");
  r.isomap_eigenvalues = ReadNumbers(iso, "eigenvalues");
  r.isomap_on_graph = ReadBool(iso, "on_graph");
  const auto& st = Member(j, "stress");
  r.stress_refined = ReadBool(st, "refined");
  r.stress_initial = ReadNumber(st, "initial");
  r.stress_final = ReadNumber(st, "final");
  r.stress_pairs = ReadInt<std::int64_t>(st, "pairs");
  for (const auto& h : Member(j, "map_holes"))
    r.map_holes.push_back(
        {ReadInt<int>(h, "id"), ReadNumber(h, "area_m2"), ReadNumber(h, "x"), ReadNumber(h, "y")});
  r.pca_h_explained = ReadNumbers(j, "pca_h_explained");
  r.has_pca_g = j.contains("pca_g_explained");
  r.pca_g_explained = ReadNumbers(j, "pca_g_explained");
  if (j.contains("isomap_verdict")) r.verdicts.push_back(ReadVerdict(j["isomap_verdict"]));
  if (j.contains("pca_g_verdict")) r.verdicts.push_back(ReadVerdict(j["pca_g_verdict"]));
  r.pass = ReadBool(j, "pass");
  return r;
}

}  // namespace o4a::viz
