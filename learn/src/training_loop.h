#pragma once
// The optimisation loop every trainer shares: resuming from a checkpoint (modules, optimiser,
// step and the sampling Rng, so a resumed run equals an uninterrupted one), the CSV loss log,
// checkpoints when due and at the end, progress with cancel, and the divergence check. A
// trainer supplies one step: sample, forward, loss, backward, optimiser step.
#include <torch/torch.h>

#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "o4a/core/progress.h"
#include "o4a/core/rng.h"
#include "o4a/learn/options.h"
#include "o4a/learn/training_run.h"
#include "training_log.h"

namespace o4a::learn {

// A bundle's checkpoints/NAME.pt and logs/NAME.csv.
std::string CheckpointPath(const std::string& bundle_dir, const std::string& name);
std::string LogPath(const std::string& bundle_dir, const std::string& name);

struct TrainingLoopOptions {
  std::string checkpoint;  // the checkpoint file
  std::string log;         // the CSV loss log
  std::string log_header;  // its first line: "step,loss,…"
  int steps = 0;
  int checkpoint_every = 200;
  int log_every = 10;
  std::string label;  // shown before the running loss in progress ("" or an environment's name)
  std::string where;  // names the run in the errors of a cancelled or diverged run
};

// What one step returns: its loss, and when the log is due the row after the step number.
struct StepResult {
  double loss = 0.0;
  std::vector<double> log_row;
};

// One optimiser step on `loss` (zero_grad, backward, step); its value, and the value as the log
// row when the log is due.
StepResult Descend(torch::optim::Optimizer& optimizer, const torch::Tensor& loss, bool log_due);

// Sets the learning rate of step `step` (1-based) of `steps`: `peak` throughout (constant) or
// from `peak` down to 0 on a half cosine. A function of the step alone, so a resumed run follows
// the same schedule.
void ScheduleLearningRate(torch::optim::Adam& optimizer, LrSchedule schedule, double peak, int step,
                          int steps);

class TrainingLoop {
 public:
  using Modules = std::vector<std::pair<std::string, torch::nn::Module*>>;
  TrainingLoop(TrainingLoopOptions options, Modules modules, torch::optim::Optimizer& optimizer);

  // With `resume`, loads the checkpoint if there is one (the modules, the optimiser and `rng`'s
  // state); returns the step it resumed at, 0 for a fresh run. Opens the log.
  int Resume(bool resume, Rng* rng);
  // Runs the steps after the resumed one: step(s, log_due) does step s.
  void Run(const std::function<StepResult(int step, bool log_due)>& step, const Rng& rng,
           const ProgressCallback& progress);
  // The run's steps, resumed step, first and final loss, and the seconds since `started`.
  void Summarise(std::chrono::steady_clock::time_point started, TrainingRun* run) const;
  int resumed_at() const { return resumed_at_; }

 private:
  TrainingLoopOptions o_;
  Modules modules_;
  torch::optim::Optimizer& optimizer_;
  int resumed_at_ = 0;
  std::unique_ptr<CsvLog> log_;
  std::vector<double> losses_;
};

}  // namespace o4a::learn
