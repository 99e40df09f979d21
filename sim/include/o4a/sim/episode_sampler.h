#pragma once
// Navigation episodes: start/goal pose pairs per difficulty bin of geodesic distance
// (paper §IV-A: easy 1.5–3 m, medium 3–5, hard 5–10, very hard > 10), random goal
// headings, drawn from their own random stream so they never repeat collection draws.
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "o4a/core/pose.h"
#include "o4a/sim/simulator.h"

namespace o4a::sim {

struct DifficultyBin {
  std::string name;
  double min_m = 0.0;
  double max_m = std::numeric_limits<double>::infinity();
};
std::vector<DifficultyBin> PaperBins();

struct Episode {
  int bin = 0;
  Pose2 start;
  Pose2 goal;
  double geodesic_m = 0.0;
};

struct EpisodeSamplerOptions {
  std::vector<DifficultyBin> bins = PaperBins();
  int episodes_per_bin = 1000;  // paper: 1,000 per bin
  int max_starts = 5000;        // give up on a bin the map cannot fill
  bool IsValid(std::string* why) const;
};

struct EpisodeSet {
  std::vector<DifficultyBin> bins;
  std::vector<Episode> episodes;  // grouped by bin, in bin order
  std::vector<int> per_bin;       // episodes found per bin
  std::string BriefReport() const;
};

EpisodeSet SampleEpisodes(const World& world, const EpisodeSamplerOptions& options, std::uint64_t seed);

}  // namespace o4a::sim
