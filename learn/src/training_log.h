#pragma once
// The files of a training run (see training_loop.h): the CSV loss log (truncated to the
// checkpoint on resume) and checkpoints holding the modules, the optimiser, the step and
// the sampling RNG, written atomically.
#include <torch/torch.h>

#include <fstream>
#include <string>
#include <vector>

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
void SaveCheckpoint(const std::string& path,
                    const std::vector<std::pair<std::string, torch::nn::Module*>>& modules,
                    torch::optim::Optimizer& optimizer, const Checkpoint& state);
// Returns false when there is no checkpoint; InputError when it does not fit.
bool LoadCheckpoint(const std::string& path,
                    const std::vector<std::pair<std::string, torch::nn::Module*>>& modules,
                    torch::optim::Optimizer& optimizer, Checkpoint* state);

// Mean of the first and last `window` values of a loss series.
double HeadMean(const std::vector<double>& v, size_t window);
double TailMean(const std::vector<double>& v, size_t window);

}  // namespace o4a::learn
