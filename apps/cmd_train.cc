// o4a train local | fk | geodesic | all
#include <CLI/CLI.hpp>
#include <iostream>

#include "app_context.h"
#include "commands.h"
#include "o4a/core/dataset.h"
#include "o4a/core/errors.h"
#include "o4a/learn/train_local.h"

namespace o4a::app {

namespace {
struct TrainArgs {
  std::string data, out, config;
  std::vector<std::string> set;
  int threads = 0;
  std::string device = "cpu";
  bool resume = false;
};

void AddCommon(CLI::App* cmd, TrainArgs& a) {
  cmd->add_option("--config", a.config, "Config YAML (default configs/demo.yaml)");
  cmd->add_option("--set", a.set, "Override a config key: key=value (repeatable)");
  cmd->add_option("--threads", a.threads, "Torch threads (default: all cores)");
  cmd->add_option("--device", a.device, "cpu, or cuda with a CUDA build of libtorch")->check(CLI::IsMember({"cpu", "cuda"}));
  cmd->add_flag("--resume", a.resume, "Continue from the last checkpoint in the bundle");
}

void CheckDevice(const std::string& device) {
  if (device == "cuda")
    throw InputError("--device", "cuda", "this build links Debian's CPU-only libtorch; configure with Torch_DIR pointing at a CUDA libtorch");
}
}  // namespace

void AddTrainCommands(CLI::App& app) {
  auto* train = app.add_subcommand("train", "Train the O4A modules: local (h + f†), fk (f), geodesic (p+), all");
  train->require_subcommand(1);
  auto args = std::make_shared<TrainArgs>();

  auto* local = train->add_subcommand("local", "Train the backbone h and inverse kinematics head f† from images and actions");
  local->add_option("--data", args->data, "Dataset (HDF5)")->required();
  local->add_option("--out", args->out, "Bundle folder")->required();
  AddCommon(local, *args);
  local->callback([args] {
    CheckDevice(args->device);
    const Config config = LoadConfig(args->config, args->set);
    const auto data = DatasetReader::Open(args->data);
    auto options = learn::LocalTrainOptions::FromConfig(config);
    options.threads = args->threads;
    ProgressBar bar("train local", std::cerr, IsTerminal(std::cerr));
    const auto summary = learn::TrainLocal(data, learn::ModelOptions::FromConfig(config), options, args->out,
                                           config.ToYaml(), args->resume, bar.AsCallback());
    bar.Finish();
    std::cout << "train local: " << summary.BriefReport() << "\n";
  });
}

}  // namespace o4a::app
