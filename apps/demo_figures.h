#pragma once
// The demo's own figures (paper Fig. 3 and the navigation pictures), built from the bundle,
// the simulator and the stage outputs: learning curves, episodes over the map, a strip of
// the views along one episode, and the potential fields for one goal.
#include <string>
#include <vector>

#include "o4a/core/observation.h"
#include "o4a/navigator/latent_model.h"
#include "o4a/navigator/navigator.h"
#include "o4a/sim/simulator.h"

namespace o4a::app {

// One panel per CSV in BUNDLE/logs (loss against step, log scale).
Image LearningCurvesFigure(const std::string& bundle);

// An episode as episodes.jsonl stores it.
struct EpisodeRecord {
  std::string method, bin, status;
  Pose2 start, goal;
  double d0 = 0, spl = 0, success = 0;
  int steps = 0, collisions = 0;
  std::vector<Pose2> poses;
  std::vector<int> actions;
  std::vector<int> collided_steps;  // indices into poses where FORWARD hit a wall
};
std::vector<EpisodeRecord> ReadEpisodes(const std::string& jsonl_path);

// The method's path against the shortest path, start and goal over the map.
Image EpisodeFigure(const sim::World& world, const EpisodeRecord& episode);
// Front views every few steps along the episode.
Image EpisodeStrip(const sim::World& world, const EpisodeRecord& episode, int frames);

struct PotentialOptions {
  double cell_m = 0.3;  // grid of the heatmap
  int headings = 8;     // embeddings tried per cell; the one with the lowest total potential is shown
};
// Fig. 3: p+ to the episode's goal, the repulsors of its visited states, and the potential
// the navigator minimises, at every free cell, side by side. Scored by the navigator's own
// terms with `navigator`'s weights and m_r, the buffer holding the episode's last |B| visited
// states.
Image PotentialFieldsFigure(const sim::World& world, const nav::LatentModel& model,
                            const nav::NavigatorOptions& navigator, const EpisodeRecord& episode,
                            const PotentialOptions& options);

}  // namespace o4a::app
