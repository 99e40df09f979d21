#pragma once
// Colours for values: the perceptual "turbo" map (OpenCV's), for nodes coloured by GT x + y.
#include <vector>

#include "o4a/viz/map_figure.h"

namespace o4a::viz {

// t in [0, 1] (clamped).
Rgb Turbo(double t);
// Each value mapped through Turbo after min-max normalisation.
std::vector<Rgb> TurboColours(const std::vector<double>& values);

}  // namespace o4a::viz
