#pragma once
// The figures of the audit and topology reports, built from analysis results and drawn by viz.
#include <string>
#include <vector>

#include "o4a/analysis/alpha_persistence.h"
#include "o4a/analysis/graph_audit.h"
#include "o4a/core/observation.h"
#include "o4a/core/point_table.h"
#include "o4a/sim/simulator.h"
#include "o4a/viz/map_figure.h"

namespace o4a::app {

// Birth against death of every bar (H0 blue, H1 red), the diagonal, and the significance
// line death = birth + min_persistence when that is ≥ 0.
Image PersistenceFigure(const analysis::PersistenceDiagram& diagram, const std::string& title,
                        double min_persistence);

// The graph at ground-truth poses: chain, closures, near misses, spurious edges and wormholes
// in distinct colours over the map (or a blank frame when `world` is null), nodes by x + y.
Image GraphFigure(const sim::World* world, const analysis::GraphAudit& audit,
                  const analysis::NodeTruth& truth, const std::string& title,
                  const std::vector<std::string>& notes);

// A scatter plot with equal axes, each point in its colour.
Image ScatterFigure(const PointTable& points, const std::vector<viz::Rgb>& colours, const std::string& title,
                    const std::string& x_label, const std::string& y_label,
                    const std::vector<std::string>& notes);

// Points drawn over the map in map coordinates, each in its colour.
Image PointsOverMap(const sim::World& world, const PointTable& points, const std::vector<viz::Rgb>& colours,
                    const std::string& title, const std::vector<std::string>& notes,
                    const std::vector<viz::LegendEntry>& legend = {},
                    const std::vector<viz::MapLine>& lines = {});

// Colour per point from its ground-truth x + y (the paper's Fig. 4 colouring).
std::vector<viz::Rgb> ColoursByXPlusY(const std::vector<Pose2>& poses);

}  // namespace o4a::app
