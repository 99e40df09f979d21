#include "training_loop.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "o4a/core/errors.h"

namespace o4a::learn {

namespace {
constexpr size_t kLossWindow = 20;
}

std::string CheckpointPath(const std::string& bundle_dir, const std::string& name) {
  return (std::filesystem::path(bundle_dir) / "checkpoints" / (name + ".pt")).string();
}

std::string LogPath(const std::string& bundle_dir, const std::string& name) {
  return (std::filesystem::path(bundle_dir) / "logs" / (name + ".csv")).string();
}

StepResult Descend(torch::optim::Optimizer& optimizer, const torch::Tensor& loss, bool log_due) {
  optimizer.zero_grad();
  loss.backward();
  optimizer.step();
  StepResult r{loss.item<double>(), {}};
  if (log_due) r.log_row = {r.loss};
  return r;
}

void ScheduleLearningRate(torch::optim::Adam& optimizer, LrSchedule schedule, double peak, int step,
                          int steps) {
  const double lr =
      schedule == LrSchedule::kCosine ? 0.5 * peak * (1.0 + std::cos(M_PI * (step - 1) / steps)) : peak;
  for (auto& group : optimizer.param_groups())
    static_cast<torch::optim::AdamOptions&>(group.options()).lr(lr);
}

TrainingLoop::TrainingLoop(TrainingLoopOptions options, Modules modules, torch::optim::Optimizer& optimizer)
    : o_(std::move(options)), modules_(std::move(modules)), optimizer_(optimizer) {}

int TrainingLoop::Resume(bool resume, Rng* rng) {
  Checkpoint state;
  if (resume && LoadCheckpoint(o_.checkpoint, modules_, optimizer_, &state)) {
    rng->SetState(state.rng_state);
    resumed_at_ = state.step;
  }
  // A resumed run's log keeps the rows up to its checkpoint, so it equals an uninterrupted one's.
  log_ = std::make_unique<CsvLog>(o_.log, o_.log_header, resume ? resumed_at_ : -1);
  return resumed_at_;
}

void TrainingLoop::Run(const std::function<StepResult(int, bool)>& step, const Rng& rng,
                       const ProgressCallback& progress) {
  if (!log_) Resume(false, nullptr);
  for (int s = resumed_at_ + 1; s <= o_.steps; ++s) {
    const bool log_due = s % o_.log_every == 0 || s == o_.steps;
    const StepResult r = step(s, log_due);
    if (!std::isfinite(r.loss))
      throw NumericalError(o_.where + ": training diverged (loss is not finite) at step " +
                           std::to_string(s) + "; a lower learning rate may help");
    losses_.push_back(r.loss);
    if (log_due) log_->Row(s, r.log_row);
    if (s % o_.checkpoint_every == 0 || s == o_.steps) {
      Checkpoint state;
      state.step = s;
      rng.GetState(state.rng_state);
      SaveCheckpoint(o_.checkpoint, modules_, optimizer_, state);
    }
    if (progress) {
      char extra[96];
      std::snprintf(extra, sizeof extra, "%sloss %.4g", o_.label.empty() ? "" : (o_.label + " ").c_str(),
                    TailMean(losses_, kLossWindow));
      if (!progress(s, o_.steps, extra))
        throw InputError(o_.where, "", "training cancelled at step " + std::to_string(s));
    }
  }
}

void TrainingLoop::Summarise(std::chrono::steady_clock::time_point started, TrainingRun* run) const {
  run->steps = o_.steps;
  run->resumed_at = resumed_at_;
  run->first_loss = HeadMean(losses_, kLossWindow);
  run->final_loss = TailMean(losses_, kLossWindow);
  run->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
}

}  // namespace o4a::learn
