#include "analysis_figures.h"

#include <algorithm>
#include <cmath>

#include "app_context.h"
#include "o4a/core/shuffle.h"
#include "o4a/viz/colormap.h"
#include "o4a/viz/plot_figure.h"

namespace o4a::app {
namespace {

constexpr viz::Rgb kH0{40, 90, 200}, kH1{210, 40, 40}, kGrey{120, 120, 120};

viz::Rgb ClassColour(analysis::EdgeClass c) {
  switch (c) {
    case analysis::EdgeClass::kChain:
      return {150, 150, 150};
    case analysis::EdgeClass::kClosure:
      return {30, 160, 60};
    case analysis::EdgeClass::kNearMiss:
      return {150, 100, 30};
    case analysis::EdgeClass::kSpurious:
      return {220, 40, 40};
    case analysis::EdgeClass::kWormhole:
      return {200, 0, 200};
  }
  return {};
}

}  // namespace

std::vector<viz::Rgb> ColoursByXPlusY(const std::vector<Pose2>& poses) {
  std::vector<double> v;
  v.reserve(poses.size());
  for (const auto& p : poses) v.push_back(p.x + p.y);
  return viz::TurboColours(v);
}

Image PersistenceFigure(const analysis::PersistenceDiagram& diagram, const std::string& title,
                        double min_persistence) {
  viz::PlotInput in;
  in.title = title;
  in.x_label = "birth (alpha radius)";
  in.y_label = "death (alpha radius)";
  double top = 0;
  for (const auto& b : diagram.bars)
    if (std::isfinite(b.death)) top = std::max(top, b.death);
  top = top > 0 ? 1.1 * top : 1.0;
  int h0 = 0, h1 = 0;
  for (const auto& b : diagram.bars) {
    const bool essential = !std::isfinite(b.death);
    in.points.push_back({b.birth, essential ? top : b.death, b.dim == 0 ? kH0 : kH1, essential ? 5 : 3});
    (b.dim == 0 ? h0 : h1)++;
  }
  in.series.push_back({{0, top}, {0, top}, kGrey, 1, false});
  if (min_persistence >= 0)
    in.series.push_back({{0, top - min_persistence}, {min_persistence, top}, kH1, 1, true});
  in.notes.push_back(std::to_string(diagram.num_points) +
                     " points; the essential component is drawn at the top");
  in.legend = {{"H0 (components): " + std::to_string(h0) + " bars", kH0},
               {"H1 (holes): " + std::to_string(h1) + " bars", kH1}};
  if (min_persistence >= 0)
    in.legend.push_back(
        {"significance: death = birth + " + std::to_string(min_persistence).substr(0, 5), kH1});
  in.width_px = in.height_px = 480;
  return viz::RenderPlot(in);
}

Image GraphFigure(const sim::World* world, const analysis::GraphAudit& audit,
                  const analysis::NodeTruth& truth, const std::string& title,
                  const std::vector<std::string>& notes) {
  // Draw order: chain, closures, near misses, then the errors on top. Very dense classes are
  // sub-sampled so the picture stays readable; the legend gives the true counts.
  // Wormholes are long and would cover the map: few of them say enough.
  constexpr std::size_t kMaxPerClass[analysis::kNumEdgeClasses] = {20000, 3000, 3000, 1500, 300};
  std::vector<std::vector<const analysis::AuditedEdge*>> by_class(analysis::kNumEdgeClasses);
  for (const auto& e : audit.edges)
    if (truth.env[e.source] == 0 && truth.env[e.target] == 0) by_class[static_cast<int>(e.cls)].push_back(&e);
  Rng rng(1);
  std::vector<viz::MapLine> lines;
  std::vector<viz::LegendEntry> legend;
  for (int c = 0; c < analysis::kNumEdgeClasses; ++c) {
    auto& v = by_class[c];
    const std::size_t total = v.size();
    if (v.size() > kMaxPerClass[c]) {
      Shuffle(&rng, &v);
      v.resize(kMaxPerClass[c]);
    }
    const auto cls = static_cast<analysis::EdgeClass>(c);
    for (const auto* e : v)
      lines.push_back(
          {truth.poses[e->source].position(), truth.poses[e->target].position(), ClassColour(cls), 1});
    std::string text =
        std::string(analysis::EdgeClassName(cls)) + ": " + std::to_string(audit.class_counts[c]);
    if (total > kMaxPerClass[c]) text += " (" + std::to_string(kMaxPerClass[c]) + " drawn at random)";
    legend.push_back({text, ClassColour(cls)});
  }
  std::vector<Pose2> env0;
  for (std::size_t i = 0; i < truth.poses.size(); ++i)
    if (truth.env[i] == 0) env0.push_back(truth.poses[i]);
  const auto colours = ColoursByXPlusY(env0);
  std::vector<viz::MapDot> dots;
  for (std::size_t i = 0; i < env0.size(); ++i) dots.push_back({env0[i].position(), colours[i], 1});
  legend.push_back({"nodes at GT poses, coloured by x + y", viz::Turbo(0.8)});
  if (world) {
    viz::MapFigureInput in = MapFigureFor(*world, title);
    in.notes = notes;
    in.lines = std::move(lines);
    in.dots = std::move(dots);
    in.legend = std::move(legend);
    return viz::RenderMapFigure(in, 900);
  }
  viz::PlotInput in;  // no map: the same drawing on plain axes
  in.title = title;
  in.notes = notes;
  in.x_label = "x (m)";
  in.y_label = "y (m)";
  in.equal_aspect = true;
  for (const auto& l : lines)
    in.series.push_back({{l.a.x, l.b.x}, {l.a.y, l.b.y}, l.colour, l.thickness, false});
  for (const auto& d : dots) in.points.push_back({d.p.x, d.p.y, d.colour, 1});
  in.legend = std::move(legend);
  return viz::RenderPlot(in);
}

Image ScatterFigure(const PointTable& points, const std::vector<viz::Rgb>& colours, const std::string& title,
                    const std::string& x_label, const std::string& y_label,
                    const std::vector<std::string>& notes) {
  viz::PlotInput in;
  in.title = title;
  in.notes = notes;
  in.x_label = x_label;
  in.y_label = y_label;
  in.equal_aspect = true;
  in.width_px = in.height_px = 520;
  for (std::int64_t i = 0; i < points.rows; ++i)
    in.points.push_back({points.at(i, 0), points.at(i, 1), colours[i], 2});
  in.legend = {{"coloured by ground-truth x + y", viz::Turbo(0.8)}};
  return viz::RenderPlot(in);
}

Image PointsOverMap(const sim::World& world, const PointTable& points, const std::vector<viz::Rgb>& colours,
                    const std::string& title, const std::vector<std::string>& notes,
                    const std::vector<viz::LegendEntry>& legend, const std::vector<viz::MapLine>& lines) {
  viz::MapFigureInput in = MapFigureFor(world, title);
  in.notes = notes;
  in.lines = lines;
  for (std::int64_t i = 0; i < points.rows; ++i)
    in.dots.push_back({{points.at(i, 0), points.at(i, 1)}, colours[i], 2});
  in.legend = legend;
  return viz::RenderMapFigure(in, 900);
}

}  // namespace o4a::app
