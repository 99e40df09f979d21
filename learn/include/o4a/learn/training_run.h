#pragma once
// What every trainer's summary reports of its optimisation loop.
namespace o4a::learn {

struct TrainingRun {
  int steps = 0;
  int resumed_at = 0;       // 0 when the run started fresh
  double first_loss = 0.0;  // mean over the first logged window
  double final_loss = 0.0;  // mean over the last logged window
  double seconds = 0.0;
};

}  // namespace o4a::learn
