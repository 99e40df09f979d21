#include "o4a/sim/episode_sampler.h"

#include <cmath>
#include <sstream>

#include "o4a/core/errors.h"
#include "o4a/core/rng.h"

namespace o4a::sim {

std::vector<DifficultyBin> PaperBins() {
  return {{"easy", 1.5, 3.0},
          {"medium", 3.0, 5.0},
          {"hard", 5.0, 10.0},
          {"very_hard", 10.0, std::numeric_limits<double>::infinity()}};
}

bool EpisodeSamplerOptions::IsValid(std::string* why) const {
  if (bins.empty() || episodes_per_bin < 1 || max_starts < 1) {
    if (why) *why = "episodes: at least one bin, one episode per bin and one start";
    return false;
  }
  for (const auto& b : bins)
    if (!(b.min_m >= 0 && b.max_m > b.min_m)) {
      if (why) *why = "episode bin " + b.name + " must have 0 <= min < max";
      return false;
    }
  return true;
}

std::string EpisodeSet::BriefReport() const {
  std::ostringstream s;
  for (size_t b = 0; b < bins.size(); ++b) s << (b ? ", " : "") << bins[b].name << " " << per_bin[b];
  return s.str();
}

EpisodeSet SampleEpisodes(const World& world, const EpisodeSamplerOptions& options, std::uint64_t seed) {
  std::string why;
  O4A_CHECK(options.IsValid(&why), why);
  const NavigableSpace& space = world.space();
  const GridGeometry& g = space.geometry;
  std::vector<std::int32_t> navigable;
  for (int i = 0; i < g.width * g.height; ++i)
    if (space.mask[i]) navigable.push_back(i);
  Rng rng = Rng(seed).Derive(streams::kEpisodes);
  const size_t nb = options.bins.size();
  std::vector<std::vector<Episode>> found(nb);
  std::vector<std::int32_t> candidates;
  auto full = [&]() {
    for (const auto& f : found)
      if (static_cast<int>(f.size()) < options.episodes_per_bin) return false;
    return true;
  };
  for (int s = 0; s < options.max_starts && !full(); ++s) {
    const std::int32_t start_cell = navigable[rng.UniformInt(navigable.size())];
    const Point2 start = g.CellCenter(start_cell % g.width, start_cell / g.width);
    const double start_heading = rng.Uniform(-kPi, kPi);
    const DistanceField field = world.oracle().FieldFrom(start);
    // One goal per unfilled bin from this start keeps starts varied across bins.
    for (size_t b = 0; b < nb; ++b) {
      if (static_cast<int>(found[b].size()) >= options.episodes_per_bin) continue;
      candidates.clear();
      for (auto c : navigable) {
        const double d = field.AtCell(c % g.width, c / g.width);
        if (d >= options.bins[b].min_m && d < options.bins[b].max_m) candidates.push_back(c);
      }
      if (candidates.empty()) continue;
      const std::int32_t goal_cell = candidates[rng.UniformInt(candidates.size())];
      const Point2 goal = g.CellCenter(goal_cell % g.width, goal_cell / g.width);
      Episode e;
      e.bin = static_cast<int>(b);
      e.start = {start.x, start.y, start_heading};
      e.goal = {goal.x, goal.y, rng.Uniform(-kPi, kPi)};
      e.geodesic_m = field.At(goal);
      found[b].push_back(e);
    }
  }
  EpisodeSet set;
  set.bins = options.bins;
  for (size_t b = 0; b < nb; ++b) {
    set.per_bin.push_back(static_cast<int>(found[b].size()));
    set.episodes.insert(set.episodes.end(), found[b].begin(), found[b].end());
  }
  return set;
}

}  // namespace o4a::sim
