#pragma once
// Seeded random numbers with the same bytes on every platform (std:: distributions
// are implementation-defined, so we draw our own). xoshiro256** seeded by SplitMix64.
#include <cstdint>

namespace o4a {

std::uint64_t SplitMix64(std::uint64_t& state);

class Rng {
 public:
  explicit Rng(std::uint64_t seed);

  // An independent generator for a named sub-stream (trajectory k, the episode
  // sampler, …): the same (seed, stream) always gives the same sequence.
  Rng Derive(std::uint64_t stream) const;

  std::uint64_t NextU64();
  double Uniform();                           // [0, 1)
  double Uniform(double lo, double hi);       // [lo, hi)
  std::uint64_t UniformInt(std::uint64_t n);  // [0, n), n > 0
  double Normal();                            // standard normal
  bool Bernoulli(double p) { return Uniform() < p; }
  std::uint64_t seed() const { return seed_; }
  // The full generator state, for checkpoints that must resume bit-exactly.
  void GetState(std::uint64_t out[5]) const;
  void SetState(const std::uint64_t in[5]);

 private:
  std::uint64_t seed_;
  std::uint64_t s_[4];
};

// Stream ids used across the project, so that collection and evaluation never share draws.
namespace streams {
constexpr std::uint64_t kCollection = 0x636f6c6c656374ULL;  // "collect"
constexpr std::uint64_t kEpisodes = 0x657069736f6465ULL;    // "episode"
constexpr std::uint64_t kTraining = 0x747261696eULL;        // "train"
constexpr std::uint64_t kMapGen = 0x6d617067656eULL;        // "mapgen"
}  // namespace streams

}  // namespace o4a
