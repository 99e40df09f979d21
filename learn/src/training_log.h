#pragma once
// What every trainer shares: the CSV loss log (truncated to the checkpoint on resume,
// so a resumed run's log equals an uninterrupted one) and checkpoints holding the
// model, the optimiser, the step and the sampling RNG, written atomically.
#include <torch/torch.h>

#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "o4a/core/rng.h"

namespace o4a::learn {

class CsvLog {
 public:
  // Opens `path`; with `resume_step` >= 0 keeps only the rows with step <= resume_step.
  CsvLog(const std::string& path, const std::string& header, int resume_step);
  void Row(int step, const std::vector<double>& values);

 private:
  std::ofstream out_;
};

struct Checkpoint {
  int step = 0;
  std::uint64_t rng_state[5] = {0, 0, 0, 0, 0};
};

// `modules` are saved under their names; the optimiser under "optimizer".
void SaveCheckpoint(const std::string& path, const std::vector<std::pair<std::string, torch::nn::Module*>>& modules,
                    torch::optim::Optimizer& optimizer, const Checkpoint& state);
// Returns false when there is no checkpoint; InputError when it does not fit.
bool LoadCheckpoint(const std::string& path, const std::vector<std::pair<std::string, torch::nn::Module*>>& modules,
                    torch::optim::Optimizer& optimizer, Checkpoint* state);

// What happens after every optimiser step of every trainer: a checkpoint when one is
// due (and at the end), and progress with the running loss; cancelling throws
// InputError naming `where`.
class StepKeeper {
 public:
  StepKeeper(std::string checkpoint, std::vector<std::pair<std::string, torch::nn::Module*>> modules,
             torch::optim::Optimizer& optimizer, int steps, int checkpoint_every, std::string label, std::string where)
      : checkpoint_(std::move(checkpoint)), modules_(std::move(modules)), optimizer_(optimizer), steps_(steps),
        checkpoint_every_(checkpoint_every), label_(std::move(label)), where_(std::move(where)) {}
  void After(int step, const Rng& rng, const std::vector<double>& losses, const std::function<bool(std::int64_t, std::int64_t, const std::string&)>& progress);

 private:
  std::string checkpoint_;
  std::vector<std::pair<std::string, torch::nn::Module*>> modules_;
  torch::optim::Optimizer& optimizer_;
  int steps_, checkpoint_every_;
  std::string label_, where_;
};

// Mean of the first and last `window` values of a loss series.
double HeadMean(const std::vector<double>& v, size_t window);
double TailMean(const std::vector<double>& v, size_t window);

}  // namespace o4a::learn
