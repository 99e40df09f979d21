#pragma once
// Pairs of one trajectory, far apart in time, that h puts close in latent space: a place seen
// twice, or two places that look alike. Dead reckoning over the actions between them gives
// their true label without a pose, so both f† (train ik) and h (train local) learn from them.
#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

#include "chains.h"
#include "dead_reckoning.h"
#include "o4a/core/embeddings_file.h"

namespace o4a::learn {

struct LabelledPairs {
  std::vector<std::int64_t> from, to, label;  // label: an IK class
  std::vector<float> distance_m;              // dead-reckoned distance, NaN when not known
  void Add(std::int64_t a, std::int64_t b, int c, float distance = kUnknownDistance) {
    from.push_back(a);
    to.push_back(b);
    label.push_back(c);
    distance_m.push_back(distance);
  }
  size_t size() const { return from.size(); }
  static constexpr float kUnknownDistance = std::numeric_limits<float>::quiet_NaN();
};

struct RevisitSearch {
  int min_offset = 8;    // pairs more than this many steps apart
  double radius = 3.25;  // within this d_h
  StepSizes steps;
  LabelTolerance tolerance;
};

// Every ordered pair (both directions) of the trajectories where keep(t) holds, labelled
// with the IK class of its dead-reckoned motion and its distance.
LabelledPairs FindRevisits(const Chains& chains, const Embeddings& e, const RevisitSearch& search,
                           const std::function<bool(std::int32_t)>& keep);

}  // namespace o4a::learn
