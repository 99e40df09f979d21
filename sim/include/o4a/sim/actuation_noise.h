#pragma once
// Actuation noise: the motion a discrete action really executes, drawn around its nominal
// one with the LoCoBot noise model that habitat-sim ships (PyRobot's measurements of the
// LoCoBot under its ILQR controller: habitat_sim/agent/controls/pyrobot_noisy_controls.py; cite
// PyRobot, https://pyrobot.org). Per axis a normal truncated at ±3σ, and so that an action never
// undoes more than 95 % of itself; the noise has the sign of the action, so FORWARD and turns
// overshoot on average, as the model's authors define it. `scale` multiplies every noise term
// (sim.actuation_noise_scale: 0 exact, 1 the LoCoBot).
#include "o4a/core/pose.h"
#include "o4a/core/rng.h"

namespace o4a::sim {

struct ExecutedMotion {
  double along = 0.0;   // m, along the heading before the action
  double across = 0.0;  // m, to the robot's right
  double turn = 0.0;    // rad, counter-clockwise
};

// LoCoBot, ILQR: means and standard deviations (the model lists variances: σ = sqrt).
struct LocobotNoise {
  // FORWARD: translation along / across, rotation.
  static constexpr double kForwardAlongMean = 0.014, kForwardAlongVar = 0.006;
  static constexpr double kForwardAcrossMean = 0.009, kForwardAcrossVar = 0.005;
  static constexpr double kForwardTurnMean = 0.008, kForwardTurnVar = 0.004;
  // Turns: translation along / across, rotation.
  static constexpr double kTurnAlongMean = 0.003, kTurnAlongVar = 0.002;
  static constexpr double kTurnAcrossMean = 0.003, kTurnAcrossVar = 0.003;
  static constexpr double kTurnTurnMean = 0.023, kTurnTurnVar = 0.012;
};

// The executed motion of `action` (STOP: none) for these nominal step sizes.
ExecutedMotion DrawExecutedMotion(Action action, double step_m, double step_rad, double scale, Rng& rng);

}  // namespace o4a::sim
