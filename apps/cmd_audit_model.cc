// o4a audit model: how well a bundle's heads match the ground truth on a held-out dataset
// (f†'s actions, f's error, p+ against the true geodesics); analysis::AuditModel does the work.
#include <CLI/CLI.hpp>
#include <iostream>
#include <sstream>

#include "app_context.h"
#include "commands.h"
#include "o4a/analysis/model_audit.h"
#include "o4a/core/dataset.h"
#include "o4a/core/errors.h"
#include "o4a/learn/models.h"
#include "option_checks.h"
#include "report_files.h"

namespace o4a::app {

namespace {

struct AuditModelRequest {
  std::string bundle, data, out;
  std::int64_t max_frames = 4000;
  analysis::ModelAuditOptions options;
};

analysis::LearnedHeads HeadsOf(const learn::Models& models, int geodesic_index) {
  analysis::LearnedHeads h;
  h.dim = models.dim();
  h.inverse_kinematics = [&models](const float* x, const float* y, float* logits) {
    models.InverseKinematicsLogits(x, y, 1, logits);
  };
  if (models.has_fk())
    h.forward_kinematics = [&models](const float* x, Action a, float* next) {
      const auto id = static_cast<std::int8_t>(a);
      models.ForwardKinematics(x, &id, 1, next);
    };
  if (geodesic_index >= 0)
    h.geodesic = [&models, geodesic_index](const float* x, const float* goal) {
      float d = 0;
      models.Geodesic(geodesic_index, x, goal, 1, &d);
      return d;
    };
  return h;
}

// The first `max_frames` frames of environment `env`, embedded by h.
std::vector<float> EmbedFrames(const learn::Models& models, const DatasetReader& data, int env,
                               std::int64_t n) {
  const auto& m = models.info().model;
  const std::int64_t frame = static_cast<std::int64_t>(m.image_height) * m.image_width * 3;
  std::vector<std::uint8_t> front(static_cast<size_t>(n * frame)), back(front.size());
  data.ReadFrames(env, 0, n, front.data(), back.data());
  std::vector<float> x(static_cast<size_t>(n * models.dim()));
  constexpr std::int64_t kBatch = 256;
  for (std::int64_t b = 0; b < n; b += kBatch) {
    const int count = static_cast<int>(std::min(kBatch, n - b));
    models.Embed(front.data() + b * frame, back.data() + b * frame, count, x.data() + b * models.dim());
  }
  return x;
}

nlohmann::json AuditJson(const analysis::ModelAudit& a) {
  nlohmann::json confusion = nlohmann::json::array();
  for (const auto& row : a.ik_confusion) confusion.push_back(row);
  nlohmann::json j = {{"frames", a.frames},
                      {"consecutive_pairs", a.consecutive_pairs},
                      {"ik_action_accuracy", Number(a.ik_action_accuracy)},
                      {"ik_consecutive_rejected", Number(a.ik_consecutive_rejected)},
                      {"ik_confusion", confusion}};
  if (a.has_forward_kinematics) {
    j["fk_error_per_step_median"] = Number(a.fk_error_per_step);
    j["fk_left_right_spread_per_step_median"] = Number(a.fk_left_right_spread_per_step);
  }
  if (a.has_geodesic) {
    j["geodesic_pairs"] = a.geodesic_pairs;
    j["geodesic_spearman"] = Number(a.geodesic_spearman);
    j["step_pairs"] = a.step_pairs;
    j["geodesic_step_agreement"] = Number(a.step_agreement);
    if (a.has_forward_kinematics) j["geodesic_step_agreement_through_f"] = Number(a.step_agreement_through_f);
  }
  return j;
}

void RunAuditModel(const AuditModelRequest& args) {
  std::string why;
  if (!args.options.IsValid(&why)) throw InputError("audit model", "", why);
  if (args.max_frames < 2)
    throw InputError("--max-frames", std::to_string(args.max_frames), "must be at least 2");
  const auto models = learn::Models::Load(args.bundle);
  const DatasetReader data = DatasetReader::Open(args.data);
  const auto& model = models->info().model;
  nlohmann::json json = {
      {"bundle", args.bundle}, {"data", args.data}, {"environments", nlohmann::json::object()}};
  std::ostringstream md;
  md << "# Model audit\n\nBundle `" << args.bundle << "` on `" << args.data
     << "`: frames the models should never have trained on (collect them with another seed). Ground-truth "
        "poses "
        "and geodesics are used here only.\n\n"
     << "| environment | frames | f† action accuracy | f† calls NOT_CONNECTED | f's error (steps) | f's "
        "LEFT–RIGHT "
        "spread (steps) | p+ Spearman | p+ step agreement | … through f |\n"
     << "|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (int env = 0; env < static_cast<int>(data.environments().size()); ++env) {
    const auto& info = data.environments()[env];
    if (info.image_width != model.image_width || info.image_height != model.image_height)
      throw InputError(args.data, "/envs/" + info.name,
                       "images are " + std::to_string(info.image_width) + "x" +
                           std::to_string(info.image_height) + ", the bundle's model " +
                           std::to_string(model.image_width) + "x" + std::to_string(model.image_height));
    const std::int64_t n = std::min<std::int64_t>(data.NumFrames(env), args.max_frames);
    const std::vector<float> x = EmbedFrames(*models, data, env, n);
    auto actions = data.Actions(env);
    auto poses = data.GroundTruthPoses(env);
    actions.resize(static_cast<size_t>(n));
    poses.resize(static_cast<size_t>(n));
    // The map's geodesics only for p+: f† and f are audited on maps that cannot be resolved too.
    const int geodesic_index = models->GeodesicIndex(info.name);
    const auto world = geodesic_index >= 0 ? MakeWorld(info.map_spec, sim::SimulatorOptions{}) : nullptr;
    const auto geodesic = [&](Point2 a, Point2 b) { return world->oracle().Distance(a, b); };
    const analysis::ModelAudit a =
        AuditModel(HeadsOf(*models, geodesic_index), x, actions, poses, geodesic, args.options);
    json["environments"][info.name] = AuditJson(a);
    const auto cell = [](bool has, double v) { return has ? Fmt(v, 3) : std::string("—"); };
    md << "| " << info.name << " | " << a.frames << " | " << Fmt(a.ik_action_accuracy, 3) << " | "
       << Fmt(a.ik_consecutive_rejected, 3) << " | " << cell(a.has_forward_kinematics, a.fk_error_per_step)
       << " | " << cell(a.has_forward_kinematics, a.fk_left_right_spread_per_step) << " | "
       << cell(a.has_geodesic, a.geodesic_spearman) << " | " << cell(a.has_geodesic, a.step_agreement)
       << " | " << cell(a.has_geodesic && a.has_forward_kinematics, a.step_agreement_through_f) << " |\n";
    std::cout << info.name << ": " << a.BriefReport() << "\n";
  }
  md << "\nf†'s action accuracy: the share of consecutive frames given the recorded action. f's error: the "
        "median "
        "of ‖f(x_t, a_t) − x_{t+1}‖ / ‖x_t − x_{t+1}‖ (1 = no better than staying put). p+ step agreement: "
        "over "
        "FORWARD steps that change the true distance to a random goal frame by at least "
     << Fmt(args.options.min_step_change_m, 3)
     << " m, the share where p+ moves the same way (0.5 is a coin). Loop-closure precision is `o4a audit "
        "graph`'s.\n";
  WriteTextAtomically(args.out + "/model_audit.md", md.str());
  WriteJson(args.out + "/model_audit.json", json);
  std::cout << "wrote " << args.out << "/model_audit.md\n";
}

}  // namespace

void AddAuditModelCommand(CLI::App& audit) {
  auto args = std::make_shared<AuditModelRequest>();
  auto* cmd = audit.add_subcommand(
      "model", "How well f†, f and p+ match the ground truth on a held-out dataset (never trained on)");
  cmd->add_option("--bundle", args->bundle, "Model bundle folder (o4a train all)")->required();
  cmd->add_option("--data", args->data,
                  "A held-out dataset of the bundle's maps (o4a collect with another seed)")
      ->required();
  cmd->add_option("--out", args->out, "Output folder: model_audit.md, model_audit.json")->required();
  cmd->add_option("--max-frames", args->max_frames, "Frames per environment, from the first")
      ->capture_default_str();
  cmd->add_option("--pairs", args->options.geodesic_pairs, "Random frame pairs for p+'s Spearman")
      ->check(PositiveCount())
      ->capture_default_str();
  cmd->add_option("--steps", args->options.step_pairs, "FORWARD steps for p+'s step agreement")
      ->check(PositiveCount())
      ->capture_default_str();
  cmd->add_option("--seed", args->options.seed, "Seed of the random pairs")->capture_default_str();
  cmd->callback([args] { RunAuditModel(*args); });
}

}  // namespace o4a::app
