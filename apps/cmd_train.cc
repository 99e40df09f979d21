// o4a train local | ik | fk | geodesic | all
#include <CLI/CLI.hpp>
#include <filesystem>
#include <functional>
#include <iostream>

#include "app_context.h"
#include "commands.h"
#include "o4a/core/connectivity_graph.h"
#include "o4a/core/dataset.h"
#include "o4a/core/embeddings_file.h"
#include "o4a/core/errors.h"
#include "o4a/learn/graph_builder.h"
#include "o4a/learn/models.h"
#include "o4a/learn/torch_runtime.h"
#include "o4a/learn/train_heads.h"
#include "o4a/learn/train_local.h"
#include "option_checks.h"
#include "stages.h"

namespace o4a::app {

namespace {
struct TrainArgs {
  std::string data, out, bundle, embeddings, graph, config;
  std::vector<std::string> set;
  int threads = 0;
  std::string device = "cpu";
  bool resume = false;
};

void AddCommon(CLI::App* cmd, TrainArgs& a) {
  cmd->add_option("--config", a.config, "Config YAML (default configs/demo.yaml)");
  cmd->add_option("--set", a.set, "Override a config key: key=value (repeatable)");
  cmd->add_option("--threads", a.threads, "Torch threads (default: all cores)")->check(PositiveCount());
  cmd->add_option("--device", a.device, "cpu, or cuda with a CUDA build of libtorch")
      ->check(CLI::IsMember({"cpu", "cuda"}));
  cmd->add_flag("--resume", a.resume, "Continue from the last checkpoint in the bundle");
}

void CheckDevice(const std::string& device) {
  if (device == "cuda")
    throw InputError(
        "--device", "cuda",
        "this build links Debian's CPU-only libtorch; configure with Torch_DIR pointing at a CUDA libtorch");
}

learn::LocalTrainSummary RunLocal(const TrainArgs& a, const Config& config, const DatasetReader& data,
                                  const std::string& bundle) {
  auto options = learn::LocalTrainOptions::FromConfig(config);
  options.threads = a.threads;
  ProgressBar bar("train local", std::cerr, IsTerminal(std::cerr));
  const auto summary = learn::TrainLocal(data, learn::ModelOptions::FromConfig(config), options, bundle,
                                         config.ToYaml(), a.resume, bar.AsCallback());
  bar.Finish();
  std::cout << "train local: " << summary.BriefReport() << "\n";
  return summary;
}

// bundle.yaml's config keeps what train local ran with; a later stage run with other settings
// (--config, --set) records its own section there, so the bundle says how each module was trained.
void RecordStageConfig(const std::string& bundle, const Config& config, const std::string& section) {
  auto info = learn::ReadBundleInfo(bundle, learn::BundleCheck::kTrustFiles);
  Config recorded = Config::FromString(info.config_yaml, bundle + "/bundle.yaml");
  recorded.CopySection(config, section);
  info.config_yaml = recorded.ToYaml();
  learn::WriteBundleInfo(bundle, info);
}

// One head's stage: its options from the config (section train_NAME), a progress bar "train
// NAME", the config it ran with recorded in bundle.yaml, and its summaries.
template <typename Options, typename Train>
void RunHeadStage(const TrainArgs& a, const Config& config, const std::string& bundle,
                  const std::string& name, const Train& train) {
  auto options = Options::FromConfig(config);
  options.threads = a.threads;
  ProgressBar bar("train " + name, std::cerr, IsTerminal(std::cerr));
  const auto summaries = train(options, bar.AsCallback());
  bar.Finish();
  RecordStageConfig(bundle, config, "train_" + name);
  for (const auto& s : summaries) std::cout << "train " << s.BriefReport() << "\n";
}

void RunIk(const TrainArgs& a, const Config& config, const std::string& bundle, const Embeddings& e,
           const DatasetReader& data) {
  RunHeadStage<learn::IkRefineOptions>(a, config, bundle, "ik", [&](const auto& o, const auto& progress) {
    return std::vector{learn::RefineInverseKinematics(bundle, e, data, o, a.resume, progress)};
  });
}

void RunFk(const TrainArgs& a, const Config& config, const std::string& bundle, const Embeddings& e,
           const ConnectivityGraph& g) {
  RunHeadStage<learn::FkTrainOptions>(a, config, bundle, "fk", [&](const auto& o, const auto& progress) {
    return std::vector{learn::TrainForwardKinematics(bundle, e, g, o, a.resume, progress)};
  });
}

void RunGeodesic(const TrainArgs& a, const Config& config, const std::string& bundle, const Embeddings& e,
                 const ConnectivityGraph& g) {
  RunHeadStage<learn::GeodesicTrainOptions>(
      a, config, bundle, "geodesic", [&](const auto& o, const auto& progress) {
        return learn::TrainGeodesic(bundle, e, g, o, a.resume, progress);
      });
}

// bundle.yaml's step_distance: one action in d_h, measured on the training embeddings.
void RecordStepDistance(const Config& config, const std::string& bundle, const Embeddings& e,
                        const DatasetReader& data) {
  auto info = learn::ReadBundleInfo(bundle, learn::BundleCheck::kTrustFiles);
  info.step_distance = learn::MedianStepDistance(e, data);
  learn::WriteBundleInfo(bundle, info);
  std::cout << "embed: one action is d_h " << info.step_distance << " (median over consecutive frames; m+ = "
            << learn::LocalTrainOptions::FromConfig(config).margin_pos << ")\n";
}
bool Readable(const std::function<void()>& read) {
  try {
    read();
    return true;
  } catch (const InputError&) {
    return false;
  }
}

}  // namespace

void RunTrainingStages(const DatasetReader& data, const Config& config, const std::string& bundle,
                       int threads, bool keep_completed) {
  TrainArgs a;
  a.threads = threads;
  a.resume = keep_completed;
  learn::BundleInfo info;
  const bool has_bundle = keep_completed && Readable([&] {
                            info = learn::ReadBundleInfo(bundle, learn::BundleCheck::kTrustFiles);
                          });
  if (has_bundle && info.has_local)
    std::cout << "train local: kept (the bundle has h and f†)\n";
  else
    RunLocal(a, config, data, bundle);
  learn::SetTorchThreads(threads);
  const auto models = learn::Models::Load(bundle);
  const std::string emb_path = bundle + "/embeddings.h5", graph_path = bundle + "/graph.h5";
  Embeddings e;
  const bool emb_done = has_bundle && info.has_local && Readable([&] { e = ReadEmbeddings(emb_path); }) &&
                        e.num == data.TotalFrames();
  if (emb_done) {
    std::cout << "embed: kept " << emb_path << "\n";
  } else {
    ProgressBar embed_bar("embed", std::cerr, IsTerminal(std::cerr));
    e = learn::EmbedDataset(*models, data, embed_bar.AsCallback());
    embed_bar.Finish();
    WriteEmbeddings(e, emb_path, config.ToYaml());
  }
  RecordStepDistance(config, bundle, e, data);
  info = learn::ReadBundleInfo(bundle, learn::BundleCheck::kTrustFiles);
  // f† refined on the embeddings; the graph depends on it, so it is kept only with f†.
  const bool refine = learn::IkRefineOptions::FromConfig(config).steps > 0;
  const bool ik_done = emb_done && (!refine || info.ik_refined);
  if (!refine)
    std::cout << "train ik: skipped (train_ik.steps = 0: the paper's jointly trained f†)\n";
  else if (ik_done)
    std::cout << "train ik: kept (f† already refined)\n";
  else
    RunIk(a, config, bundle, e, data);
  const auto graph_models = learn::Models::Load(bundle);  // with the refined f†
  ConnectivityGraph g;
  if (ik_done && Readable([&] { g = ReadGraphH5(graph_path); }) && g.num_nodes() == data.TotalFrames()) {
    std::cout << "graph: kept " << graph_path << "\n";
  } else {
    const auto local = learn::LocalTrainOptions::FromConfig(config);
    auto graph_options = learn::GraphBuildOptions::FromConfig(config);
    graph_options.threads = threads;
    ProgressBar graph_bar("graph", std::cerr, IsTerminal(std::cerr));
    learn::GraphBuildSummary gs;
    g = learn::BuildGraph(*graph_models, e, data, graph_options, local.margin_pos, local.margin_neg,
                          graph_bar.AsCallback(), &gs);
    graph_bar.Finish();
    WriteGraphH5(g, graph_path, config.ToYaml());
    std::cout << "graph: " << gs.BriefReport() << "\n";
  }
  info = learn::ReadBundleInfo(bundle, learn::BundleCheck::kTrustFiles);
  if (keep_completed && info.has_fk)
    std::cout << "train fk: kept\n";
  else
    RunFk(a, config, bundle, e, g);
  info = learn::ReadBundleInfo(bundle, learn::BundleCheck::kTrustFiles);
  if (keep_completed && info.geodesic_envs.size() == data.environments().size())
    std::cout << "train geodesic: kept\n";
  else
    RunGeodesic(a, config, bundle, e, g);
  std::cout << "bundle ready: " << bundle << "\n";
}

void AddTrainCommands(CLI::App& app) {
  auto* train = app.add_subcommand(
      "train", "Train the O4A modules: local (h + f†), ik (refine f†), fk (f), geodesic (p+), all");
  train->require_subcommand(1);
  auto args = std::make_shared<TrainArgs>();

  auto* local = train->add_subcommand(
      "local", "Train the backbone h and inverse kinematics head f† from images and actions");
  local->add_option("--data", args->data, "Dataset (HDF5)")->required();
  local->add_option("--out", args->out, "Bundle folder")->required();
  AddCommon(local, *args);
  local->callback([args] {
    CheckDevice(args->device);
    RunLocal(*args, LoadConfig(args->config, args->set), DatasetReader::Open(args->data), args->out);
  });

  auto* ik =
      train->add_subcommand("ik", "Refine f† on cached embeddings with near pairs labelled from the actions");
  ik->add_option("--bundle", args->bundle, "Model bundle folder (from train local)")->required();
  ik->add_option("--embeddings", args->embeddings, "embeddings.h5 from `o4a embed`")->required();
  ik->add_option("--data", args->data, "The dataset the embeddings come from (its actions label the pairs)")
      ->required();
  AddCommon(ik, *args);
  ik->footer(
      "Rewrites the bundle's ik.pt; rebuild the graph afterwards. train_ik.steps = 0 keeps the paper's f†.");
  ik->callback([args] {
    CheckDevice(args->device);
    // Bundles trained before train ik existed take its settings from configs/demo.yaml.
    const Config config = LoadBundleConfig(args->bundle, args->config, args->set, {"train_ik"});
    const Embeddings e = ReadEmbeddings(args->embeddings);
    const auto data = DatasetReader::Open(args->data);
    RecordStepDistance(config, args->bundle, e, data);
    RunIk(*args, config, args->bundle, e, data);
  });

  for (const char* name : {"fk", "geodesic"}) {
    const std::string which = name;
    auto* cmd = train->add_subcommand(
        name, which == "fk" ? "Train the forward kinematics head f on the graph's edges"
                            : "Train one geodesic regressor p+ per environment on the graph");
    cmd->add_option("--bundle", args->bundle, "Model bundle folder (from train local)")->required();
    cmd->add_option("--embeddings", args->embeddings, "embeddings.h5 from `o4a embed`")->required();
    cmd->add_option("--graph", args->graph, "graph.h5 from `o4a graph build`")->required();
    AddCommon(cmd, *args);
    cmd->callback([args, which] {
      CheckDevice(args->device);
      const Config config = LoadBundleConfig(args->bundle, args->config, args->set);
      const Embeddings e = ReadEmbeddings(args->embeddings);
      const ConnectivityGraph g = ReadGraphH5(args->graph);
      if (which == "fk")
        RunFk(*args, config, args->bundle, e, g);
      else
        RunGeodesic(*args, config, args->bundle, e, g);
    });
  }

  auto* all = train->add_subcommand("all", "Every stage: local, embed, ik, graph, fk, geodesic (into --out)");
  all->add_option("--data", args->data, "Dataset (HDF5)")->required();
  all->add_option("--out", args->out, "Bundle folder; embeddings.h5 and graph.h5 are written inside it")
      ->required();
  AddCommon(all, *args);
  all->footer(
      "With --resume, stages already complete in the bundle are checked and kept, and an interrupted stage "
      "continues from its checkpoint.");
  all->callback([args] {
    CheckDevice(args->device);
    RunTrainingStages(DatasetReader::Open(args->data), LoadConfig(args->config, args->set), args->out,
                      args->threads, args->resume);
  });
}

}  // namespace o4a::app
