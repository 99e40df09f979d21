// o4a embed | o4a graph build
#include <CLI/CLI.hpp>
#include <iostream>

#include "app_context.h"
#include "commands.h"
#include "o4a/core/dataset.h"
#include "o4a/core/embeddings_file.h"
#include "o4a/learn/graph_builder.h"
#include "o4a/learn/models.h"
#include "o4a/learn/torch_runtime.h"
#include "option_checks.h"

namespace o4a::app {

namespace {
struct GraphArgs {
  std::string bundle, data, embeddings, out, graphml, candidates, config, closures_from;
  std::vector<std::string> set;
  int threads = 0;
};
}  // namespace

void AddGraphCommands(CLI::App& app) {
  auto args = std::make_shared<GraphArgs>();
  auto* embed = app.add_subcommand("embed", "Embed every frame of a dataset with the bundle's backbone h");
  embed->add_option("--bundle", args->bundle, "Model bundle folder")->required();
  embed->add_option("--data", args->data, "Dataset (HDF5)")->required();
  embed->add_option("--out", args->out, "Output embeddings.h5")->required();
  embed->add_option("--threads", args->threads, "Torch threads (default: all cores)")->check(PositiveCount());
  embed->callback([args] {
    learn::SetTorchThreads(args->threads);
    const auto models = learn::Models::Load(args->bundle);
    const auto data = DatasetReader::Open(args->data);
    ProgressBar bar("embed", std::cerr, IsTerminal(std::cerr));
    const Embeddings e = learn::EmbedDataset(*models, data, bar.AsCallback());
    bar.Finish();
    EnsureParentDir(args->out);
    WriteEmbeddings(e, args->out, models->info().config_yaml);
    std::cout << "wrote " << args->out << " (" << e.num << " x " << e.dim << ")\n";
  });

  auto* graph = app.add_subcommand("graph", "The connectivity graph: chain edges plus f† loop closures");
  graph->require_subcommand(1);
  auto* build =
      graph->add_subcommand("build", "Build the directed graph (chain + loop closures, weights d_h)");
  build->add_option("--bundle", args->bundle, "Model bundle folder")->required();
  build->add_option("--embeddings", args->embeddings, "embeddings.h5 from `o4a embed`")->required();
  build->add_option("--data", args->data, "The dataset the embeddings came from (trajectories, actions)")
      ->required();
  build->add_option("--candidates", args->candidates, "radius (k-d tree, default) or exhaustive (all pairs)")
      ->check(CLI::IsMember({"radius", "exhaustive"}));
  build
      ->add_option(
          "--closures-from", args->closures_from,
          "Take f†'s closures from this graph.h5, built from the same bundle, embeddings and data with "
          "--set graph.odometry_check_m=0, instead of scoring the candidate pairs: the odometry check's "
          "settings (--set) tried in seconds")
      ->check(CLI::ExistingFile);
  build->add_option("--out", args->out, "Output graph.h5")->required();
  build->add_option("--graphml", args->graphml, "Also write a directed GraphML file");
  build->add_option("--config", args->config, "Config YAML (default: the bundle's own)");
  build->add_option("--set", args->set, "Override a config key: key=value (repeatable)");
  build->add_option("--threads", args->threads, "Torch threads (default: all cores)")->check(PositiveCount());
  build->callback([args] {
    const auto models = learn::Models::Load(args->bundle);
    const Config config = LoadBundleConfig(args->bundle, args->config, args->set);
    auto options = learn::GraphBuildOptions::FromConfig(config);
    if (!args->candidates.empty())
      options.candidates = learn::ParseGraphCandidates(args->candidates, "--candidates");
    options.threads = args->threads;
    const auto local = learn::LocalTrainOptions::FromConfig(config);
    const auto data = DatasetReader::Open(args->data);
    const Embeddings e = ReadEmbeddings(args->embeddings);
    learn::GraphBuildSummary summary;
    ConnectivityGraph g;
    if (args->closures_from.empty()) {
      ProgressBar bar(std::string("graph ") + learn::Name(options.candidates), std::cerr,
                      IsTerminal(std::cerr));
      g = learn::BuildGraph(*models, e, data, options, local.margin_pos, local.margin_neg, bar.AsCallback(),
                            &summary);
      bar.Finish();
    } else {
      g = learn::RecheckGraph(ReadGraphH5(args->closures_from), args->closures_from, e, data, options,
                              &summary);
    }
    EnsureParentDir(args->out);
    WriteGraphH5(g, args->out, config.ToYaml());
    if (!args->graphml.empty()) WriteGraphML(g, args->graphml);
    std::cout << "graph: " << summary.BriefReport() << "\nwrote " << args->out << "\n";
  });
}

}  // namespace o4a::app
