#include "demo_figures.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app_context.h"
#include "o4a/core/errors.h"
#include "o4a/navigator/potential.h"
#include "o4a/viz/colormap.h"
#include "o4a/viz/image_io.h"
#include "o4a/viz/plot_figure.h"

namespace o4a::app {

namespace fs = std::filesystem;

Image LearningCurvesFigure(const std::string& bundle) {
  std::vector<Image> panels;
  std::vector<fs::path> logs;
  for (const auto& entry : fs::directory_iterator(bundle + "/logs"))
    if (entry.path().extension() == ".csv") logs.push_back(entry.path());
  std::sort(logs.begin(), logs.end());
  for (const auto& path : logs) {
    std::ifstream in(path);
    std::string header, line;
    std::getline(in, header);
    viz::PlotSeries loss{{}, {}, {40, 90, 200}, 2, false};
    while (std::getline(in, line)) {
      std::stringstream s(line);
      std::string step, value;
      std::getline(s, step, ',');
      std::getline(s, value, ',');
      if (step.empty() || value.empty()) continue;
      loss.x.push_back(std::stod(step));
      loss.y.push_back(std::stod(value));
    }
    viz::PlotInput p;
    p.title = "Training: " + path.stem().string();
    p.x_label = "step";
    p.y_label = "loss (log scale)";
    p.log_y = true;
    p.width_px = 420;
    p.height_px = 260;
    p.series.push_back(loss);
    p.notes.push_back(std::to_string(loss.x.size()) + " logged steps, " + path.filename().string());
    panels.push_back(viz::RenderPlot(p));
  }
  if (panels.empty()) throw InputError(bundle + "/logs", "", "no training logs to plot");
  // Equal heights for HStack.
  int h = 0;
  for (const auto& p : panels) h = std::max(h, p.height);
  for (auto& p : panels) {
    Image padded(p.width, h);
    std::fill(padded.rgb.begin(), padded.rgb.end(), 255);
    for (int v = 0; v < p.height; ++v)
      std::copy(p.pixel(0, v), p.pixel(0, v) + 3 * p.width, padded.pixel(0, v));
    p = padded;
  }
  return viz::HStack(panels, 8);
}

std::vector<EpisodeRecord> ReadEpisodes(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot open the episode log");
  std::vector<EpisodeRecord> out;
  std::string line;
  while (std::getline(in, line)) {
    const auto j = nlohmann::json::parse(line);
    EpisodeRecord e;
    e.method = j["method"];
    e.bin = j["bin"];
    e.status = j["status"];
    e.start = {j["start"][0], j["start"][1], j["start"][2]};
    e.goal = {j["goal"][0], j["goal"][1], j["goal"][2]};
    e.d0 = j["d0"];
    e.spl = j["spl"];
    e.success = j["success"];
    e.steps = j["steps"];
    e.collisions = j["collisions"];
    if (j.contains("poses"))
      for (const auto& p : j["poses"]) e.poses.push_back({p[0], p[1], p[2]});
    if (j.contains("actions"))
      for (const auto& a : j["actions"]) e.actions.push_back(a);
    if (j.contains("collided_steps"))
      for (const auto& c : j["collided_steps"]) e.collided_steps.push_back(c);
    out.push_back(std::move(e));
  }
  return out;
}

Image EpisodeFigure(const sim::World& world, const EpisodeRecord& e) {
  viz::MapFigureInput in = MapFigureFor(world, e.method + " on a " + e.bin + " episode: " + e.status);
  double travelled = 0;
  for (std::size_t i = 0; i + 1 < e.poses.size(); ++i)
    travelled += Distance(e.poses[i].position(), e.poses[i + 1].position());
  char note[200];
  std::snprintf(note, sizeof note, "d0 %.2f m, %d steps, %.2f m travelled, SPL %.2f, %d collisions", e.d0,
                e.steps, travelled, e.spl, e.collisions);
  in.notes = {note};
  const viz::Rgb path_colour{30, 110, 220}, shortest{30, 160, 60}, start{250, 160, 0}, goal{220, 30, 30};
  const auto field = world.oracle().FieldFrom(e.goal.position());
  std::vector<Point2> best = field.PathFrom(e.start.position());
  for (std::size_t i = 0; i + 1 < best.size(); ++i) in.lines.push_back({best[i], best[i + 1], shortest, 2});
  for (std::size_t i = 0; i + 1 < e.poses.size(); ++i)
    in.lines.push_back({e.poses[i].position(), e.poses[i + 1].position(), path_colour, 2});
  const viz::Rgb hit{0, 0, 0};
  for (int k : e.collided_steps)
    if (k >= 0 && k < static_cast<int>(e.poses.size())) in.dots.push_back({e.poses[k].position(), hit, 4});
  in.dots.push_back({e.start.position(), start, 6});
  in.dots.push_back({e.goal.position(), goal, 6});
  in.legend = {{"path taken", path_colour},
               {"shortest path", shortest},
               {"start", start},
               {"goal", goal},
               {"collision (" + std::to_string(e.collisions) + ")", hit}};
  return viz::RenderMapFigure(in, 700);
}

Image EpisodeStrip(const sim::World& world, const EpisodeRecord& e, int frames) {
  if (e.poses.empty())
    throw InputError("episodes.jsonl", "poses", "the episode has no trace (run without --no-trace)");
  sim::Simulator sim(world);
  std::vector<Image> views;
  for (int k = 0; k < frames; ++k) {
    const std::size_t i = std::min(e.poses.size() - 1, k * (e.poses.size() - 1) / std::max(1, frames - 1));
    sim.Teleport(e.poses[i]);
    views.push_back(sim.Observe().front);
  }
  sim.Teleport(e.goal);
  views.push_back(sim.Observe().front);  // the goal image last
  return viz::Upscale(viz::HStack(views, 3), 2);
}

Image PotentialFieldsFigure(const sim::World& world, const nav::LatentModel& model,
                            const nav::NavigatorOptions& navigator, const EpisodeRecord& e,
                            const PotentialOptions& o) {
  sim::Simulator sim(world);
  const int dim = model.dim();
  auto embed = [&](const Pose2& pose) {
    sim.Teleport(pose);
    const Observation obs = sim.Observe();
    return model.Embed(obs.front, obs.back);
  };
  const nav::Embedding goal = embed(e.goal);
  // B at the end of the episode, as the navigator filled it: its last |B| visited states, or with
  // nav.buffer: predicted f's prediction of each step's outcome (the action taken from each pose).
  std::deque<nav::Embedding> buffer;
  for (std::size_t t = 0; t < e.poses.size(); ++t) {
    nav::Embedding x = embed(e.poses[t]);
    if (navigator.buffer_predicted) {
      if (t >= e.actions.size() || e.actions[t] == static_cast<int>(Action::kStop)) continue;
      std::vector<float> next;
      model.Forward(x, {static_cast<std::int8_t>(e.actions[t])}, &next);
      x.assign(next.begin(), next.end());
    }
    buffer.push_back(std::move(x));
    while (static_cast<int>(buffer.size()) > navigator.buffer_size) buffer.pop_front();
  }
  const double repulsor_radius = navigator.repulsor_radius * navigator.DistanceScale(model.StepDistance());
  const auto terms = nav::MakePotentialTerms(model, goal, buffer, repulsor_radius, navigator);
  const auto& space = world.space();
  const GridGeometry& g = space.geometry;
  struct Cell {
    Point2 c;
    double attractor, repulsor, total;
  };
  std::vector<Cell> cells;
  for (double y = g.origin.y + 0.5 * o.cell_m; y < g.origin.y + g.height * g.resolution; y += o.cell_m)
    for (double x = g.origin.x + 0.5 * o.cell_m; x < g.origin.x + g.width * g.resolution; x += o.cell_m) {
      if (!space.IsNavigable(Point2{x, y})) continue;
      nav::CandidateBatch batch;  // one candidate per heading, none masked
      batch.dim = dim;
      for (int h = 0; h < o.headings; ++h) {
        const nav::Embedding xh = embed({x, y, 2 * kPi * h / o.headings});
        batch.actions.push_back(Action::kForward);
        batch.collides.push_back(false);
        batch.next.insert(batch.next.end(), xh.begin(), xh.end());
      }
      Cell best{{x, y}, 0, 0, std::numeric_limits<double>::infinity()};
      for (const auto& s : nav::ScoreCandidates(terms, batch))
        if (s.total < best.total) best = {{x, y}, s.attractor, s.repulsor, s.total};
      cells.push_back(best);
    }
  if (cells.empty()) throw InputError("potential fields", "", "no navigable cell");
  std::vector<Image> panels;
  std::string total_title = "potential P = p+ + p-";
  if (navigator.attractor_weight != 1.0 || navigator.repulsor_weight != 1.0) {
    char text[96];
    std::snprintf(text, sizeof text, "potential P = %.3g p+ + %.3g p-", navigator.attractor_weight,
                  navigator.repulsor_weight);
    total_title = text;
  }
  const std::string titles[3] = {"attractor p+(x, x_g)", "repulsors of the episode", total_title};
  for (int which = 0; which < 3; ++which) {
    std::vector<double> v;
    for (const auto& c : cells) v.push_back(which == 0 ? c.attractor : which == 1 ? c.repulsor : c.total);
    const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
    const auto colours = viz::TurboColours(v);
    viz::MapFigureInput in = MapFigureFor(world, std::string("Fig. 3: ") + titles[which]);
    in.notes = {"best of " + std::to_string(o.headings) + " headings per " +
                std::to_string(o.cell_m).substr(0, 4) + " m cell; goal in red, visited path in white"};
    for (std::size_t i = 0; i < cells.size(); ++i) in.rects.push_back({cells[i].c, o.cell_m, colours[i]});
    for (std::size_t i = 0; i + 1 < e.poses.size(); ++i)
      in.lines.push_back({e.poses[i].position(), e.poses[i + 1].position(), {255, 255, 255}, 2});
    in.dots.push_back({e.goal.position(), {220, 30, 30}, 6});
    char lo_text[64], mid_text[64], hi_text[64];
    std::snprintf(lo_text, sizeof lo_text, "low: %.3g", *lo);
    std::snprintf(mid_text, sizeof mid_text, "middle: %.3g", 0.5 * (*lo + *hi));
    std::snprintf(hi_text, sizeof hi_text, "high: %.3g", *hi);
    in.legend = {{lo_text, viz::Turbo(0.0)}, {mid_text, viz::Turbo(0.5)}, {hi_text, viz::Turbo(1.0)}};
    in.layer_legend = false;
    panels.push_back(viz::RenderMapFigure(in, 520));
  }
  return viz::HStack(panels, 8);
}

}  // namespace o4a::app
