#include "o4a/learn/options.h"

#include "o4a/core/config.h"
#include "o4a/core/errors.h"
#include "o4a/learn/graph_builder.h"

namespace o4a::learn {

namespace {

template <typename E>
struct Word {
  E value;
  const char* name;
};
constexpr Word<Encoder> kEncoders[] = {{Encoder::kSmall, "small"}, {Encoder::kResNet18, "resnet18"}};
constexpr Word<LrSchedule> kSchedules[] = {{LrSchedule::kConstant, "constant"},
                                           {LrSchedule::kCosine, "cosine"}};
constexpr Word<Precision> kPrecisions[] = {
    {Precision::kAuto, "auto"}, {Precision::kFloat32, "float32"}, {Precision::kBFloat16, "bfloat16"}};
constexpr Word<FkEdges> kFkEdges[] = {{FkEdges::kGraph, "graph"}, {FkEdges::kChain, "chain"}};
constexpr Word<GraphCandidates> kCandidates[] = {{GraphCandidates::kRadius, "radius"},
                                                 {GraphCandidates::kExhaustive, "exhaustive"}};
constexpr Word<EdgeWeights> kWeights[] = {{EdgeWeights::kLatent, "latent"}, {EdgeWeights::kMetric, "metric"}};

template <typename E, size_t N>
const char* NameIn(const Word<E> (&words)[N], E value) {
  for (const auto& w : words)
    if (w.value == value) return w.name;
  return "?";
}

template <typename E, size_t N>
E Parse(const Word<E> (&words)[N], const std::string& word, const std::string& file,
        const std::string& field) {
  std::string known;
  for (const auto& w : words) {
    if (word == w.name) return w.value;
    known += (known.empty() ? "" : " | ") + std::string(w.name);
  }
  throw InputError(file, field, "is '" + word + "'; it must be " + known);
}

// The choice `key` names in the config, or `fallback` when the key is absent or empty.
template <typename E, size_t N>
E Choice(const Config& c, const std::string& key, const Word<E> (&words)[N], E fallback) {
  const std::string word = c.Has(key) ? c.GetString(key, "") : "";
  return word.empty() ? fallback : Parse(words, word, c.source(), key);
}

bool Fail(std::string* why, const std::string& text) {
  if (why) *why = text;
  return false;
}
template <typename T>
T Checked(T options, const Config& c, const char* section) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError(c.source(), section, why);
  return options;
}
// train_ik.revisit_radius; when <= 0 the graph's candidate radius (graph.radius, or its default
// from the margins): revisits are the pairs the graph builder will score.
double RevisitRadiusOf(const Config& c) {
  const double r = c.GetDouble("train_ik.revisit_radius", 0.0);
  if (r > 0) return r;
  const double graph_radius = c.GetDouble("graph.radius", 0.0);
  return graph_radius > 0 ? graph_radius
                          : DefaultCandidateRadius(c.GetDouble("train_local.margin_pos", 1.0),
                                                   c.GetDouble("train_local.margin_neg", 10.0));
}
}  // namespace

const char* Name(Encoder e) { return NameIn(kEncoders, e); }
const char* Name(LrSchedule s) { return NameIn(kSchedules, s); }
const char* Name(Precision p) { return NameIn(kPrecisions, p); }
const char* Name(FkEdges e) { return NameIn(kFkEdges, e); }
const char* Name(GraphCandidates c) { return NameIn(kCandidates, c); }
const char* Name(EdgeWeights w) { return NameIn(kWeights, w); }

Encoder ParseEncoder(const std::string& word, const std::string& file) {
  return Parse(kEncoders, word, file, "model.encoder");
}

GraphCandidates ParseGraphCandidates(const std::string& word, const std::string& option) {
  return Parse(kCandidates, word, option, "");
}

double DefaultCandidateRadius(double margin_pos, double margin_neg) {
  return margin_pos + (margin_neg - margin_pos) / 4.0;
}

bool ModelOptions::IsValid(std::string* why) const {
  if (image_width < 16 || image_height < 16) return Fail(why, "model images must be at least 16 px");
  if (embedding_dim < 2 || feature_dim < 4 || encoder_width < 2 || ik_hidden < 4 || fk_hidden < 4 ||
      geo_hidden < 4 || geo_code_dim < 2)
    return Fail(why, "model sizes must be positive");
  return true;
}

ModelOptions ModelOptions::FromConfig(const Config& c) {
  ModelOptions o;
  o.encoder = Choice(c, "model.encoder", kEncoders, o.encoder);
  o.image_width = static_cast<int>(c.GetInt("sim.image_width", o.image_width));
  o.image_height = static_cast<int>(c.GetInt("sim.image_height", o.image_height));
  o.embedding_dim = static_cast<int>(c.GetInt("model.embedding_dim", o.embedding_dim));
  o.feature_dim = static_cast<int>(c.GetInt("model.feature_dim", o.feature_dim));
  o.encoder_width = static_cast<int>(c.GetInt("model.encoder_width", o.encoder_width));
  o.ik_hidden = static_cast<int>(c.GetInt("model.ik_hidden", o.ik_hidden));
  o.fk_hidden = static_cast<int>(c.GetInt("model.fk_hidden", o.fk_hidden));
  o.geo_hidden = static_cast<int>(c.GetInt("model.geo_hidden", o.geo_hidden));
  o.geo_code_dim = static_cast<int>(c.GetInt("model.geo_code_dim", o.geo_code_dim));
  return Checked(o, c, "model");
}

bool LocalTrainOptions::IsValid(std::string* why) const {
  if (dead_reckoning_span < 0) return Fail(why, "train.dead_reckoning_span >= 0");
  if (steps < 1 || batch_size < 4) return Fail(why, "train_local: steps >= 1, batch_size >= 4");
  if (!(learning_rate > 0)) return Fail(why, "train_local.learning_rate must be positive");
  if (!(margin_pos > 0 && margin_neg > margin_pos))
    return Fail(why, "train_local: 0 < margin_pos < margin_neg");
  if (!(stop_fraction >= 0 && stop_fraction <= 1 && hard_negative_fraction >= 0 &&
        hard_negative_fraction <= 1))
    return Fail(why, "train_local: fractions in [0, 1]");
  if (hard_negative_min_offset < 2 || hard_negative_max_offset < hard_negative_min_offset)
    return Fail(why, "train_local: 2 <= hard_negative_min_offset <= hard_negative_max_offset");
  if (snippet_length < 2 || batch_size % (snippet_length - 1) != 0)
    return Fail(why, "train_local: snippet_length >= 2 and batch_size a multiple of snippet_length - 1");
  if (!(rank_weight >= 0 && rank_margin >= 0))
    return Fail(why, "train_local: rank_weight and rank_margin >= 0");
  if (rank_weight > 0 && snippet_length < 3)
    return Fail(why, "train_local.rank_weight > 0 needs snippet_length >= 3");
  if (!(revisit_fraction >= 0 && revisit_fraction <= 1))
    return Fail(why, "train_local.revisit_fraction in [0, 1]");
  if (!(revisit_label_weight >= 0)) return Fail(why, "train_local.revisit_label_weight >= 0");
  if (!(revisit_far_m > 0 && revisit_radius > 0 && label_tolerance_m > 0 && label_tolerance_deg > 0) ||
      mine_every < 1)
    return Fail(
        why,
        "train_local: revisit_far_m, mine_every, the revisit radius and label tolerances must be positive");
  if (!(validation_fraction >= 0 && validation_fraction < 0.5))
    return Fail(why, "train_local.validation_fraction in [0, 0.5)");
  if (checkpoint_every < 1 || log_every < 1)
    return Fail(why, "train_local: checkpoint_every, log_every >= 1");
  if (mine_registered && (!(registered_far_m > 0) || registration_support < 2))
    return Fail(
        why, "train_local.mine_registered needs train_ik.registered_far_m > 0 and registration_support >= 2");
  if (mine_registered_near && !mine_registered)
    return Fail(why, "train_local.mine_registered_near needs train_local.mine_registered");
  return true;
}

LocalTrainOptions LocalTrainOptions::FromConfig(const Config& c) {
  LocalTrainOptions o;
  o.steps = static_cast<int>(c.GetInt("train_local.steps", o.steps));
  o.batch_size = static_cast<int>(c.GetInt("train_local.batch_size", o.batch_size));
  o.learning_rate = c.GetDouble("train_local.learning_rate", o.learning_rate);
  o.lr_schedule = Choice(c, "train_local.lr_schedule", kSchedules, o.lr_schedule);
  o.precision = Choice(c, "train_local.precision", kPrecisions, o.precision);
  o.margin_pos = c.GetDouble("train_local.margin_pos", o.margin_pos);
  o.margin_neg = c.GetDouble("train_local.margin_neg", o.margin_neg);
  o.ce_weight = c.GetDouble("train_local.ce_weight", o.ce_weight);
  o.snippet_length = static_cast<int>(c.GetInt("train_local.snippet_length", o.snippet_length));
  o.rank_weight = c.GetDouble("train_local.rank_weight", o.rank_weight);
  o.rank_margin = c.GetDouble("train_local.rank_margin", o.rank_margin);
  o.stop_fraction = c.GetDouble("train_local.stop_fraction", o.stop_fraction);
  o.hard_negative_fraction = c.GetDouble("train_local.hard_negative_fraction", o.hard_negative_fraction);
  o.hard_negative_min_offset =
      static_cast<int>(c.GetInt("train_local.hard_negative_min_offset", o.hard_negative_min_offset));
  o.hard_negative_max_offset =
      static_cast<int>(c.GetInt("train_local.hard_negative_max_offset", o.hard_negative_max_offset));
  o.revisit_fraction = c.GetDouble("train_local.revisit_fraction", o.revisit_fraction);
  o.revisit_far_m = c.GetDouble("train_local.revisit_far_m", o.revisit_far_m);
  o.revisit_label_weight = c.GetDouble("train_local.revisit_label_weight", o.revisit_label_weight);
  o.mine_every = static_cast<int>(c.GetInt("train_local.mine_every", o.mine_every));
  o.revisit_radius = c.GetDouble("train_local.revisit_radius", 0.0);
  if (o.revisit_radius <= 0) o.revisit_radius = RevisitRadiusOf(c);
  o.label_tolerance_m = c.GetDouble("train_ik.label_tolerance_m", o.label_tolerance_m);
  o.label_tolerance_deg = c.GetDouble("train_ik.label_tolerance_deg", o.label_tolerance_deg);
  o.mine_registered = c.GetBool("train_local.mine_registered", o.mine_registered);
  o.mine_registered_near = c.GetBool("train_local.mine_registered_near", o.mine_registered_near);
  o.registered_far_m = c.GetDouble("train_ik.registered_far_m", o.registered_far_m);
  o.registration_support =
      static_cast<int>(c.GetInt("train_ik.registration_support", o.registration_support));
  o.registration_cycle_check = c.GetBool("train_ik.registration_cycle_check", o.registration_cycle_check);
  o.augment = c.GetBool("train_local.augment", o.augment);
  o.validation_fraction = c.GetDouble("train_local.validation_fraction", o.validation_fraction);
  o.dead_reckoning_span = static_cast<int>(c.GetInt("train.dead_reckoning_span", o.dead_reckoning_span));
  o.join_pieces = c.GetBool("train.join_pieces", o.join_pieces);
  o.refine_placement = c.GetBool("train.refine_placement", o.refine_placement);
  o.checkpoint_every = static_cast<int>(c.GetInt("train_local.checkpoint_every", o.checkpoint_every));
  o.log_every = static_cast<int>(c.GetInt("train_local.log_every", o.log_every));
  o.seed = static_cast<std::uint64_t>(c.GetInt("train.seed", 0));
  return Checked(o, c, "train_local");
}

bool IkRefineOptions::IsValid(std::string* why) const {
  if (dead_reckoning_span < 0) return Fail(why, "train.dead_reckoning_span >= 0");
  if (steps < 0 || batch_size < 1 || !(learning_rate > 0) || checkpoint_every < 1 || log_every < 1)
    return Fail(why,
                "train_ik: steps >= 0, batch_size, checkpoint_every, log_every >= 1 and learning_rate > 0");
  for (double f : {consecutive_fraction, near_fraction, reverse_fraction, stop_fraction, revisit_fraction,
                   registered_fraction})
    if (!(f >= 0 && f <= 1)) return Fail(why, "train_ik: fractions in [0, 1]");
  if (consecutive_fraction + near_fraction + reverse_fraction + stop_fraction + revisit_fraction +
          registered_fraction >
      1.0 + 1e-9)
    return Fail(why, "train_ik: the fractions must sum to at most 1 (the rest are random pairs)");
  if (near_max_offset < 2) return Fail(why, "train_ik.near_max_offset >= 2");
  if (!(registered_far_m > 0) || registration_support < 2)
    return Fail(why, "train_ik: registered_far_m > 0 and registration_support >= 2");
  if (!(label_tolerance_m > 0 && label_tolerance_deg > 0))
    return Fail(why, "train_ik: label tolerances must be positive");
  if (!(validation_fraction >= 0 && validation_fraction < 0.5))
    return Fail(why, "train_ik.validation_fraction in [0, 0.5)");
  return true;
}

IkRefineOptions IkRefineOptions::FromConfig(const Config& c) {
  IkRefineOptions o;
  o.steps = static_cast<int>(c.GetInt("train_ik.steps", o.steps));
  o.batch_size = static_cast<int>(c.GetInt("train_ik.batch_size", o.batch_size));
  o.learning_rate = c.GetDouble("train_ik.learning_rate", o.learning_rate);
  o.consecutive_fraction = c.GetDouble("train_ik.consecutive_fraction", o.consecutive_fraction);
  o.near_fraction = c.GetDouble("train_ik.near_fraction", o.near_fraction);
  o.reverse_fraction = c.GetDouble("train_ik.reverse_fraction", o.reverse_fraction);
  o.stop_fraction = c.GetDouble("train_ik.stop_fraction", o.stop_fraction);
  o.revisit_fraction = c.GetDouble("train_ik.revisit_fraction", o.revisit_fraction);
  o.revisit_radius = RevisitRadiusOf(c);
  o.registered_fraction = c.GetDouble("train_ik.registered_fraction", o.registered_fraction);
  o.registered_far_m = c.GetDouble("train_ik.registered_far_m", o.registered_far_m);
  o.registration_support =
      static_cast<int>(c.GetInt("train_ik.registration_support", o.registration_support));
  o.registration_cycle_check = c.GetBool("train_ik.registration_cycle_check", o.registration_cycle_check);
  o.near_max_offset = static_cast<int>(c.GetInt("train_ik.near_max_offset", o.near_max_offset));
  o.label_tolerance_m = c.GetDouble("train_ik.label_tolerance_m", o.label_tolerance_m);
  o.label_tolerance_deg = c.GetDouble("train_ik.label_tolerance_deg", o.label_tolerance_deg);
  o.validation_fraction = c.GetDouble("train_local.validation_fraction", o.validation_fraction);
  o.dead_reckoning_span = static_cast<int>(c.GetInt("train.dead_reckoning_span", o.dead_reckoning_span));
  o.join_pieces = c.GetBool("train.join_pieces", o.join_pieces);
  o.refine_placement = c.GetBool("train.refine_placement", o.refine_placement);
  o.checkpoint_every = static_cast<int>(c.GetInt("train_ik.checkpoint_every", o.checkpoint_every));
  o.log_every = static_cast<int>(c.GetInt("train_ik.log_every", o.log_every));
  o.seed = static_cast<std::uint64_t>(c.GetInt("train.seed", 0));
  return Checked(o, c, "train_ik");
}

bool FkTrainOptions::IsValid(std::string* why) const {
  if (steps < 1 || batch_size < 1 || !(learning_rate > 0) || checkpoint_every < 1 || log_every < 1)
    return Fail(why, "train_fk: steps, batch_size, checkpoint_every, log_every >= 1 and learning_rate > 0");
  return true;
}

FkTrainOptions FkTrainOptions::FromConfig(const Config& c) {
  FkTrainOptions o;
  o.steps = static_cast<int>(c.GetInt("train_fk.steps", o.steps));
  o.batch_size = static_cast<int>(c.GetInt("train_fk.batch_size", o.batch_size));
  o.learning_rate = c.GetDouble("train_fk.learning_rate", o.learning_rate);
  o.edges = Choice(c, "train_fk.edges", kFkEdges, o.edges);
  o.checkpoint_every = static_cast<int>(c.GetInt("train_fk.checkpoint_every", o.checkpoint_every));
  o.log_every = static_cast<int>(c.GetInt("train_fk.log_every", o.log_every));
  o.seed = static_cast<std::uint64_t>(c.GetInt("train.seed", 0));
  return Checked(o, c, "train_fk");
}

bool GeodesicTrainOptions::IsValid(std::string* why) const {
  if (steps < 1 || batch_size < 1 || !(learning_rate > 0) || sources < 1 || resample_every < 1 ||
      checkpoint_every < 1 || log_every < 1)
    return Fail(why, "train_geodesic: every count >= 1 and learning_rate > 0");
  if (!(turn_weight >= 0) || !(turn_lookahead_m > 0) || !(forward_step_m > 0) || !(rotate_step_deg > 0))
    return Fail(why, "train_geodesic: turn_weight >= 0, turn_lookahead_m > 0, sim's action sizes > 0");
  if (!(motion_closure_factor >= 1)) return Fail(why, "train_geodesic.motion_closure_factor must be >= 1");
  return true;
}

GeodesicTrainOptions GeodesicTrainOptions::FromConfig(const Config& c) {
  GeodesicTrainOptions o;
  o.steps = static_cast<int>(c.GetInt("train_geodesic.steps", o.steps));
  o.batch_size = static_cast<int>(c.GetInt("train_geodesic.batch_size", o.batch_size));
  o.learning_rate = c.GetDouble("train_geodesic.learning_rate", o.learning_rate);
  o.precision = Choice(c, "train_geodesic.precision", kPrecisions, o.precision);
  o.sources = static_cast<int>(c.GetInt("train_geodesic.sources", o.sources));
  o.resample_every = static_cast<int>(c.GetInt("train_geodesic.resample_every", o.resample_every));
  o.motion_closure_factor = c.GetDouble("train_geodesic.motion_closure_factor", o.motion_closure_factor);
  o.turn_weight = c.GetDouble("train_geodesic.turn_weight", o.turn_weight);
  o.relative_error = c.GetBool("train_geodesic.relative_error", o.relative_error);
  o.turn_lookahead_m = c.GetDouble("train_geodesic.turn_lookahead_m", o.turn_lookahead_m);
  o.forward_step_m = c.GetDouble("sim.forward_step_m", o.forward_step_m);
  o.rotate_step_deg = c.GetDouble("sim.rotate_step_deg", o.rotate_step_deg);
  o.checkpoint_every = static_cast<int>(c.GetInt("train_geodesic.checkpoint_every", o.checkpoint_every));
  o.log_every = static_cast<int>(c.GetInt("train_geodesic.log_every", o.log_every));
  o.seed = static_cast<std::uint64_t>(c.GetInt("train.seed", 0));
  return Checked(o, c, "train_geodesic");
}

bool GraphBuildOptions::IsValid(std::string* why) const {
  if (batch_pairs < 1) return Fail(why, "graph.batch_pairs >= 1");
  if (odometry_check_m < 0 || odometry_check_deg <= 0)
    return Fail(why, "graph.odometry_check_m >= 0 and graph.odometry_check_deg > 0");
  if (weights == EdgeWeights::kMetric && odometry_check_m <= 0)
    return Fail(why, "graph.weights: metric needs graph.odometry_check_m > 0");
  if (registration_support < 1) return Fail(why, "graph.registration_support >= 1");
  if (dead_reckoning_span < 0) return Fail(why, "train.dead_reckoning_span >= 0");
  return true;
}

GraphBuildOptions GraphBuildOptions::FromConfig(const Config& c) {
  GraphBuildOptions o;
  o.candidates = Choice(c, "graph.candidates", kCandidates, o.candidates);
  o.radius = c.GetDouble("graph.radius", o.radius);
  o.batch_pairs = static_cast<int>(c.GetInt("graph.batch_pairs", o.batch_pairs));
  o.scoring = Choice(c, "graph.scoring", kPrecisions, o.scoring);
  o.odometry_check_m = c.GetDouble("graph.odometry_check_m", o.odometry_check_m);
  o.odometry_check_deg = c.GetDouble("graph.odometry_check_deg", o.odometry_check_deg);
  o.registration_support = static_cast<int>(c.GetInt("graph.registration_support", o.registration_support));
  o.weights = Choice(c, "graph.weights", kWeights, o.weights);
  o.keep_unregistered = c.GetBool("graph.keep_unregistered", o.keep_unregistered);
  o.cycle_check = c.GetBool("graph.cycle_check", o.cycle_check);
  o.dead_reckoning_span = static_cast<int>(c.GetInt("train.dead_reckoning_span", o.dead_reckoning_span));
  o.join_pieces = c.GetBool("train.join_pieces", o.join_pieces);
  o.refine_placement = c.GetBool("train.refine_placement", o.refine_placement);
  return Checked(o, c, "graph");
}

}  // namespace o4a::learn
