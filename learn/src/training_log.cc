#include "training_log.h"

#include <filesystem>
#include <numeric>

#include "o4a/core/errors.h"
#include "o4a/core/temp_files.h"

namespace o4a::learn {

namespace fs = std::filesystem;

CsvLog::CsvLog(const std::string& path, const std::string& header, int resume_step) {
  fs::create_directories(fs::path(path).parent_path());
  std::vector<std::string> kept;
  if (resume_step >= 0 && fs::exists(path)) {
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
      const int step = std::atoi(line.c_str());
      if (step <= resume_step) kept.push_back(line);
    }
  }
  out_.open(path, std::ios::trunc);
  if (!out_) throw IoError(path, "", "cannot write the training log");
  out_ << header << "\n";
  for (const auto& l : kept) out_ << l << "\n";
  out_.flush();
}

void CsvLog::Row(int step, const std::vector<double>& values) {
  out_ << step;
  char buf[32];
  for (double v : values) {
    std::snprintf(buf, sizeof buf, ",%.7g", v);
    out_ << buf;
  }
  out_ << "\n";
  out_.flush();
}

void SaveCheckpoint(const std::string& path,
                    const std::vector<std::pair<std::string, torch::nn::Module*>>& modules,
                    torch::optim::Optimizer& optimizer, const Checkpoint& state) {
  fs::create_directories(fs::path(path).parent_path());
  torch::serialize::OutputArchive archive;
  for (const auto& [name, module] : modules) {
    torch::serialize::OutputArchive sub;
    module->save(sub);
    archive.write(name, sub);
  }
  torch::serialize::OutputArchive opt;
  optimizer.save(opt);
  archive.write("optimizer", opt);
  archive.write("step", torch::tensor(static_cast<std::int64_t>(state.step)));
  auto rng = torch::empty({5}, torch::kInt64);
  for (int i = 0; i < 5; ++i) rng[i] = static_cast<std::int64_t>(state.rng_state[i]);
  archive.write("rng", rng);
  const std::string tmp = path + ".partial";
  TempFileGuard guard(tmp);
  archive.save_to(tmp);
  fs::rename(tmp, path);
}

bool LoadCheckpoint(const std::string& path,
                    const std::vector<std::pair<std::string, torch::nn::Module*>>& modules,
                    torch::optim::Optimizer& optimizer, Checkpoint* state) {
  if (!fs::exists(path)) return false;
  try {
    torch::serialize::InputArchive archive;
    archive.load_from(path);
    for (const auto& [name, module] : modules) {
      torch::serialize::InputArchive sub;
      archive.read(name, sub);
      module->load(sub);
    }
    torch::serialize::InputArchive opt;
    archive.read("optimizer", opt);
    optimizer.load(opt);
    torch::Tensor step, rng;
    archive.read("step", step);
    archive.read("rng", rng);
    state->step = static_cast<int>(step.item<std::int64_t>());
    for (int i = 0; i < 5; ++i) state->rng_state[i] = static_cast<std::uint64_t>(rng[i].item<std::int64_t>());
  } catch (const c10::Error& e) {
    throw InputError(path, "",
                     std::string("checkpoint does not fit this model: ") +
                         std::string(e.what_without_backtrace()).substr(0, 300));
  }
  return true;
}

double HeadMean(const std::vector<double>& v, size_t window) {
  if (v.empty()) return 0.0;
  const size_t n = std::min(window, v.size());
  return std::accumulate(v.begin(), v.begin() + n, 0.0) / n;
}

double TailMean(const std::vector<double>& v, size_t window) {
  if (v.empty()) return 0.0;
  const size_t n = std::min(window, v.size());
  return std::accumulate(v.end() - n, v.end(), 0.0) / n;
}

}  // namespace o4a::learn
