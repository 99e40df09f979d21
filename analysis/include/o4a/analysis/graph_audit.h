#pragma once
// The graph-quality audit: every edge of a connectivity graph classified against ground-truth
// poses (chain, true loop closure, near miss, spurious, and the spurious "wormholes" that are
// far apart along the free space), loop-closure precision/recall/F1 against the GT
// connectivity, the graph's structure, and how well its shortest paths track true geodesics.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "o4a/core/connectivity_graph.h"
#include "o4a/core/pose.h"

namespace o4a::analysis {

enum class EdgeClass : std::uint8_t { kChain = 0, kClosure, kNearMiss, kSpurious, kWormhole };
const char* EdgeClassName(EdgeClass c);
constexpr int kNumEdgeClasses = 5;

// Ground truth of every graph node: its pose and environment (nodes of different environments
// are never connected in truth).
struct NodeTruth {
  std::vector<Pose2> poses;
  std::vector<std::int32_t> env;
};

// True geodesic distance from `a` to `b` within one environment, +inf when unreachable or
// longer than `bound` (callers pass a finite bound when they only need to know whether the
// distance exceeds it, which lets the implementation stop early). Calls with the same `b`
// in a row are the cheap case. When absent, the audit falls back to the straight-line
// distance, a lower bound, and says so.
using GeodesicFunction = std::function<double(int env, const Point2& a, const Point2& b, double bound)>;

struct GraphAuditOptions {
  double closure_distance_m = 0.25;  // one action apart (DESIGN.md) ...
  double closure_angle_deg = 15.0;
  double tolerance_m = 0.05;  // ... with a small tolerance
  double tolerance_deg = 2.0;
  double near_miss_distance_m = 0.75;  // not a closure but this close: a near miss
  double near_miss_angle_deg = 45.0;
  double wormhole_geodesic_m = 1.0;  // spurious and farther than this along the free space
  int distortion_sources = 32;
  int distortion_pairs_per_source = 256;
  int worst_listed = 20;
  std::uint64_t seed = 1;
  bool IsValid(std::string* why) const;
};

struct Distribution {
  std::int64_t count = 0;
  double min = 0, p10 = 0, median = 0, p90 = 0, max = 0, mean = 0;
};
Distribution Describe(const std::vector<double>& values);

struct AuditedEdge {
  std::int32_t source = 0, target = 0;
  EdgeClass cls = EdgeClass::kChain;
  float weight = 0.0f;
  std::int8_t action = -1;
  double distance_m = 0.0;  // between the GT positions (inf across environments)
  double angle_deg = 0.0;
  double geodesic_m = 0.0;  // true geodesic (or the straight line without a map); for wormholes
                            // beyond the listed ones only a lower bound (> wormhole_geodesic_m)
};

struct DistortionPair {
  std::int32_t source = 0, target = 0;
  double graph_distance = 0.0, true_distance = 0.0, residual = 0.0;
};

struct GraphAudit {
  std::int32_t num_nodes = 0;
  std::int64_t num_edges = 0;
  std::int64_t class_counts[kNumEdgeClasses] = {0, 0, 0, 0, 0};
  Distribution weight_by_class[kNumEdgeClasses];
  // Loop closures = non-chain edges; truth = ordered pairs within tolerance that are not chain edges.
  std::int64_t true_pairs = 0;
  double precision = 0.0, recall = 0.0, f1 = 0.0;
  // Structure.
  std::int32_t weak_components = 0, strong_components = 0, largest_strong = 0;
  std::int32_t isolated_nodes = 0;
  Distribution out_degree, in_degree;
  // Shortest-path distortion over sampled reachable pairs.
  bool geodesic_from_map = false;
  std::int64_t distortion_pairs = 0;
  std::int64_t unreachable_pairs = 0;  // sampled pairs with no directed path
  double spearman = 0.0;
  // The same with the spurious and wormhole edges removed (by ground truth): what they cost.
  double spearman_without_false_edges = 0.0;
  double fit_slope = 0.0, fit_intercept = 0.0, fit_rms = 0.0;
  std::vector<DistortionPair> distortion_sample;  // every pair the numbers above are over, as sampled
  std::vector<DistortionPair> worst_pairs;        // largest |residual| first
  std::vector<AuditedEdge> worst_edges;           // wormholes then spurious, farthest first
  std::vector<AuditedEdge> edges;                 // every edge, in graph order
  std::string BriefReport() const;
};

// InputError when the truth does not cover the graph's nodes or holds NaN.
GraphAudit AuditGraph(const ConnectivityGraph& graph, const NodeTruth& truth,
                      const GeodesicFunction& geodesic, const GraphAuditOptions& options);

// Strongly connected components (Tarjan, iterative): label per node.
std::vector<std::int32_t> StrongComponents(const ConnectivityGraph& graph, std::int32_t* count);

}  // namespace o4a::analysis
