#pragma once
// Options of the learned modules and their trainers, read from the config with the
// paper's values as defaults (DESIGN.md conventions 2 and 7).
#include <cstdint>
#include <string>

namespace o4a {
class Config;
}

namespace o4a::learn {

// The choices of string-valued config keys; Name() gives the word a config writes, and
// FromConfig rejects any other word, naming the key and the words it takes.
enum class Encoder { kSmall, kResNet18 };      // model.encoder: small | resnet18
enum class LrSchedule { kConstant, kCosine };  // train_local.lr_schedule: constant | cosine
enum class Precision {
  kAuto,
  kFloat32,
  kBFloat16
};  // graph.scoring, train_local.precision, train_geodesic.precision: auto | float32 | bfloat16
enum class FkEdges { kGraph, kChain };                // train_fk.edges: graph | chain
enum class GraphCandidates { kRadius, kExhaustive };  // graph.candidates: radius | exhaustive
enum class EdgeWeights { kLatent, kMetric };          // graph.weights: latent | metric
const char* Name(Encoder e);
const char* Name(LrSchedule s);
const char* Name(Precision p);
const char* Name(FkEdges e);
const char* Name(GraphCandidates c);
const char* Name(EdgeWeights w);
// The encoder a word names (bundle.yaml's model.encoder); InputError naming `file` otherwise.
Encoder ParseEncoder(const std::string& word, const std::string& file);
// The candidates a word names (o4a graph build --candidates); InputError otherwise.
GraphCandidates ParseGraphCandidates(const std::string& word, const std::string& option);

struct ModelOptions {
  Encoder encoder = Encoder::kSmall;  // small (CPU, 64×64) or resnet18 (the paper's, 96×96)
  int image_width = 64;
  int image_height = 64;
  int embedding_dim = 64;  // n; the authors used 256
  int feature_dim = 128;   // per-camera features before the Conv1d fusion
  int encoder_width = 32;  // channels of the small encoder's first layer (then 2×, 2×, 2×)
  int ik_hidden = 512;     // authors: 512-512-512-5
  int fk_hidden = 512;     // 4 linear layers (paper §IV-A)
  int geo_hidden = 512;    // 6 linear layers in all (paper §IV-A)
  int geo_code_dim = 64;   // g(x), what the PCA figure shows
  bool IsValid(std::string* why) const;
  static ModelOptions FromConfig(const Config& config);
};

struct LocalTrainOptions {
  int steps = 3000;
  int batch_size = 128;
  double learning_rate = 5e-4;  // paper §IV-A (Adam)
  // constant (the paper) or cosine: from learning_rate down to 0 over the run, which gets
  // more out of a short CPU budget.
  LrSchedule lr_schedule = LrSchedule::kConstant;
  // bfloat16: h's convolutions and f†'s matrix products under bfloat16 autocast (weights, Adam and
  // the losses stay float32); auto: where the CPU has AVX512-BF16.
  Precision precision = Precision::kFloat32;
  double margin_pos = 1.0;   // m+ (paper §IV-A)
  double margin_neg = 10.0;  // m- (paper §IV-A)
  double ce_weight = 1.0;
  // Consecutive pairs come from runs of this many consecutive frames of one trajectory, so a
  // frame through h serves two pairs (and the hard pairs inside the run): L - 1 pairs cost L
  // frames instead of 2 (L - 1). 2: independent pairs (the paper). batch_size % (L - 1) == 0.
  int snippet_length = 2;
  // Ranking within a snippet (o4a's addition; 0 = the paper): for frames p, q, r of one snippet
  // that dead reckoning puts at least one action further apart from p to r than from p to q
  // (actions counted as metres / forward step + turn / rotate step), h is asked for
  // d_h(p, q) + rank_margin <= d_h(p, r) (squared hinge, weighted rank_weight): the local order of
  // d_h follows the motion, which the stop rule and the attractor read.
  double rank_weight = 0.0;
  double rank_margin = 0.5;
  double stop_fraction = 0.125;         // (x, x') STOP pairs per anchor
  double hard_negative_fraction = 0.5;  // same-trajectory pairs a few steps apart, for f†
  int hard_negative_min_offset = 2;
  int hard_negative_max_offset = 8;
  // Mined revisits (o4a's addition; 0 = the paper): every mine_every steps all frames are
  // embedded and the pairs of one trajectory more than hard_negative_max_offset steps apart
  // that h puts within revisit_radius are labelled by dead reckoning. This share of the batch
  // (half connected, half not) then trains h and f† on them: connected pairs pulled within m+,
  // pairs more than revisit_far_m apart pushed beyond m- (look-alike places), all with f†'s
  // label.
  double revisit_fraction = 0.0;
  double revisit_far_m = 1.0;
  double revisit_label_weight = 1.0;  // their weight in f†'s cross-entropy (0: they train h only)
  int mine_every = 900;
  double revisit_radius = 3.25;    // FromConfig: train_local.revisit_radius, when <= 0 train_ik's
  double label_tolerance_m = 0.1;  // FromConfig: train_ik's
  double label_tolerance_deg = 5.0;
  // Each mining also registers the trajectories through f†'s closures (see IkRefineOptions'
  // registered pairs) and adds the cross-trajectory pairs within revisit_radius that the
  // registration puts more than registered_far_m apart, pushed beyond m- as far look-alikes.
  bool mine_registered = false;
  // With mine_registered, also the registered pairs within registered_far_m, labelled through the
  // registration as revisits are through dead reckoning: the cross-trajectory revisits that pieces
  // (dead_reckoning_span) leave h without.
  bool mine_registered_near = false;
  double registered_far_m = 0.75;         // FromConfig: train_ik's
  int registration_support = 20;          // FromConfig: train_ik's
  bool registration_cycle_check = false;  // FromConfig: train_ik's
  bool augment = true;                    // brightness/contrast, noise, small shifts
  double validation_fraction = 0.05;      // every k-th trajectory is held out
  // Dead reckoning relates frames at most this many actions apart (0: any two of one trajectory):
  // mined revisits and registrations use pieces of trajectories this long (CutForDeadReckoning).
  int dead_reckoning_span = 0;
  bool join_pieces = false;  // the cycle check places consecutive pieces by dead reckoning (registration.h)
  // The cycle check refines its placement by robust least squares (registration.h).
  bool refine_placement = false;
  int checkpoint_every = 200;
  int log_every = 10;
  std::uint64_t seed = 0;
  int threads = 0;  // 0: all cores
  bool IsValid(std::string* why) const;
  static LocalTrainOptions FromConfig(const Config& config);
};

// f† refined on the cached (un-augmented) embeddings after h is trained: the pairs the graph
// builder will score are close in latent space, so f† sees many more labelled near pairs
// than the joint training can afford (o4a's addition; steps = 0 keeps the paper's f†).
struct IkRefineOptions {
  int steps = 1000;
  int batch_size = 1024;
  double learning_rate = 2e-4;
  // The batch's mixture; the rest are random pairs labelled NOT_CONNECTED.
  double consecutive_fraction = 0.3;  // (t, t+1) with the recorded action
  double near_fraction = 0.3;         // (t, t+k), 2 <= k <= near_max_offset, dead-reckoning label
  double reverse_fraction = 0.15;     // (t+k, t), 1 <= k <= near_max_offset, label of the inverse motion
  double stop_fraction = 0.05;        // (t, t): STOP
  // Revisits: pairs of one trajectory more than near_max_offset steps apart that h puts within
  // revisit_radius (the pairs the graph builder will score), labelled by dead reckoning over
  // the actions between them: places seen twice, and look-alike places, with their true label.
  double revisit_fraction = 0.0;
  double revisit_radius = 0.0;  // <= 0: the graph's candidate radius
  // Registered pairs: pairs of two trajectories within revisit_radius that the registration of
  // the trajectories through f†'s own closures (learn/src/registration.h) puts more than
  // registered_far_m apart — look-alike places across trajectories — as NOT_CONNECTED.
  double registered_fraction = 0.0;
  double registered_far_m = 0.75;
  int registration_support = 20;  // closures that must agree to register two trajectories
  // Drop the registrations the trajectories registered to both sides contradict, as graph.cycle_check
  // does for the graph's: a wrong registration labels the true closures it shifts NOT_CONNECTED.
  bool registration_cycle_check = false;
  int near_max_offset = 8;
  // A near pair whose dead-reckoned motion is this close to one action's takes its label.
  double label_tolerance_m = 0.001;
  double label_tolerance_deg = 0.1;
  double validation_fraction = 0.05;  // the trajectories train_local held out
  int dead_reckoning_span = 0;        // as LocalTrainOptions'
  bool join_pieces = false;           // as LocalTrainOptions'
  bool refine_placement = false;      // as LocalTrainOptions'

  int checkpoint_every = 250;
  int log_every = 20;
  std::uint64_t seed = 0;
  int threads = 0;
  bool IsValid(std::string* why) const;
  static IkRefineOptions FromConfig(const Config& config);
};

struct FkTrainOptions {
  int steps = 2000;
  int batch_size = 512;  // paper §IV-A
  double learning_rate = 5e-4;
  // graph: every edge with the action f† names (the paper's co-training); chain: the chain
  // edges with their recorded actions only — no f† label, none of the closures' wrong ones.
  FkEdges edges = FkEdges::kGraph;
  int checkpoint_every = 500;
  int log_every = 20;
  std::uint64_t seed = 0;
  int threads = 0;
  bool IsValid(std::string* why) const;
  static FkTrainOptions FromConfig(const Config& config);
};

struct GeodesicTrainOptions {
  int steps = 3000;
  int batch_size = 512;
  double learning_rate = 5e-4;
  // p+'s matrix products in bfloat16 (auto: where the CPU has AVX512-BF16), with float32
  // weights, loss and optimiser.
  Precision precision = Precision::kFloat32;
  int sources = 64;          // Dijkstra sources held at once: memory O(N · sources)
  int resample_every = 250;  // steps between fresh sources
  // p+'s labels on the graph with its motion closures weighed this many times (o4a's addition;
  // 1 = the graph as built, the paper; o4a_graph's attractor uses nav.graph_attractor_motion_factor).
  double motion_closure_factor = 1.0;
  // Heading-aware labels (o4a's addition; 0 = d_G, the paper): each rotation step that faces
  // the shortest path's point turn_lookahead_m on costs turn_weight × the bundle's step_distance.
  double turn_weight = 0.0;
  double turn_lookahead_m = 0.5;
  // Squared error relative to the label plus a tenth of the mean distance (o4a's addition; false
  // = Eq. 3's squared error, the paper): near pairs, which the descent to a goal reads, then weigh
  // as much as far ones, whose squared errors otherwise dominate on a large map.
  bool relative_error = false;
  double forward_step_m = 0.25;  // the robot's action sizes (sim.*), to follow a path by its actions
  double rotate_step_deg = 15.0;
  int checkpoint_every = 500;
  int log_every = 20;
  std::uint64_t seed = 0;
  int threads = 0;
  bool IsValid(std::string* why) const;
  static GeodesicTrainOptions FromConfig(const Config& config);
};

// The radius mode's default: m+ + (m- − m+) / 4. Consecutive frames are trained to sit
// at m+ and negatives beyond m-, so pairs f† connects lie near m+; see docs/LEARNING.md.
double DefaultCandidateRadius(double margin_pos, double margin_neg);

struct GraphBuildOptions {
  GraphCandidates candidates =
      GraphCandidates::kRadius;  // radius (k-d tree) or exhaustive (all ordered pairs)
  // Latent radius for candidate pairs; <= 0 means m+ + (m- − m+) / 4 (see docs/LEARNING.md).
  double radius = 0.0;
  int batch_pairs = 65536;
  // f†'s scoring: float32, bfloat16 (the hidden layers at about a third of the time on CPUs
  // with AVX512-BF16; near ties scored again in float32, so the same graph), auto (bfloat16
  // where the CPU has it).
  Precision scoring = Precision::kAuto;
  // Verifying f†'s closures against the actions (o4a's addition, docs/LEARNING.md; 0 keeps
  // every closure, the paper): drop closures that the trajectories' registration through the
  // closures (registration_support agreeing) puts more than odometry_check_m / _deg apart.
  double odometry_check_m = 0.0;
  double odometry_check_deg = 30.0;
  int registration_support = 20;
  bool keep_unregistered = true;  // closures of two trajectories that did not register
  // Registrations that the trajectories registered to both sides contradict are dropped
  // (cycle consistency, registration.h), so their closures count as unregistered.
  bool cycle_check = false;
  int dead_reckoning_span = 0;    // the odometry check's pieces, as LocalTrainOptions'
  bool join_pieces = false;       // as LocalTrainOptions'
  bool refine_placement = false;  // as LocalTrainOptions'
  // Edge weights: latent d_h (the paper), or metric (needs the odometry check): metres
  // travelled — chain steps, closures' registered displacements; turns free — × the d_h of a step.
  EdgeWeights weights = EdgeWeights::kLatent;
  int threads = 0;
  bool IsValid(std::string* why) const;
  static GraphBuildOptions FromConfig(const Config& config);
};

}  // namespace o4a::learn
