#include "o4a/sim/random_floor_plan.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "o4a/core/errors.h"
#include "o4a/core/rng.h"

namespace o4a::sim {

namespace {

constexpr double kWall = 0.10;  // interior wall thickness
constexpr double kOuterWall = 0.15;
constexpr double kDoor = 0.9;
constexpr double kDoorKeepOut = 0.6;  // no wall may meet another wall this close to a door

struct Rect {
  double x0, y0, x1, y1;
  double w() const { return x1 - x0; }
  double h() const { return y1 - y0; }
};

struct Door {
  bool vertical_wall;  // the wall runs along y (a split at constant x)
  double at;           // the wall's coordinate
  double from, to;     // the opening along the wall
};

class Canvas {
 public:
  Canvas(double w, double h, double res) {
    geometry_.resolution = res;
    geometry_.width = static_cast<int>(std::ceil(w / res)) + 8;
    geometry_.height = static_cast<int>(std::ceil(h / res)) + 8;
    geometry_.origin = {-4 * res, -4 * res};
    cells_.assign(static_cast<size_t>(geometry_.width) * geometry_.height, Cell::kUnknown);
  }
  void Fill(const Rect& r, Cell c) {
    int x0, y0, x1, y1;
    geometry_.ToCell({r.x0 + 1e-9, r.y0 + 1e-9}, &x0, &y0);
    geometry_.ToCell({r.x1 - 1e-9, r.y1 - 1e-9}, &x1, &y1);
    for (int y = std::max(0, y0); y <= std::min(geometry_.height - 1, y1); ++y)
      for (int x = std::max(0, x0); x <= std::min(geometry_.width - 1, x1); ++x)
        cells_[geometry_.Index(x, y)] = c;
  }
  OccupancyMap Finish(const std::string& name) { return OccupancyMap(name, geometry_, cells_); }

 private:
  GridGeometry geometry_;
  std::vector<Cell> cells_;
};

// How far the partition goes and what a room gets: the layouts' knobs.
struct PlanStyle {
  double min_split_area = 14.0;  // m²: a room larger than this (and long enough) is split
  double min_split_side = 3.6;   // m
  int max_islands = 1;           // per large room
  bool loops = true;             // double doors and islands
};

PlanStyle StyleOf(const RandomFloorPlanSpec& spec) {
  PlanStyle style;
  if (spec.layout == RandomLayout::kOpen)
    style.min_split_area = 45.0, style.min_split_side = 7.0, style.max_islands = 3;
  style.loops = spec.loops;
  return style;
}

class Planner {
 public:
  Planner(Rng& rng, Canvas& canvas, PlanStyle style) : rng_(rng), canvas_(canvas), style_(style) {}

  void Split(const Rect& r, int depth) {
    const bool can_split =
        r.w() * r.h() > style_.min_split_area && std::max(r.w(), r.h()) > style_.min_split_side && depth < 6;
    if (!can_split) {
      rooms_.push_back(r);
      return;
    }
    const bool along_x = r.w() >= r.h();  // split the longer side with a wall at constant x
    const double lo = along_x ? r.x0 : r.y0, len = along_x ? r.w() : r.h();
    double at = 0;
    bool found = false;
    for (int attempt = 0; attempt < 12 && !found; ++attempt) {
      at = lo + len * rng_.Uniform(0.35, 0.65);
      found = !NearDoor(along_x, at, r);
    }
    if (!found) {
      rooms_.push_back(r);
      return;
    }
    Rect a = r, b = r;
    if (along_x) {
      a.x1 = at - kWall / 2;
      b.x0 = at + kWall / 2;
      canvas_.Fill({at - kWall / 2, r.y0, at + kWall / 2, r.y1}, Cell::kOccupied);
    } else {
      a.y1 = at - kWall / 2;
      b.y0 = at + kWall / 2;
      canvas_.Fill({r.x0, at - kWall / 2, r.x1, at + kWall / 2}, Cell::kOccupied);
    }
    const double span_lo = along_x ? r.y0 : r.x0, span = along_x ? r.h() : r.w();
    const int doors = span > 4.5 && rng_.Bernoulli(0.5) && style_.loops ? 2 : 1;
    const double slot = span / doors;
    for (int d = 0; d < doors; ++d) {
      const double from = span_lo + d * slot + 0.3 + rng_.Uniform() * std::max(0.0, slot - kDoor - 0.6);
      doors_.push_back({along_x, at, from, from + kDoor});
    }
    Split(a, depth + 1);
    Split(b, depth + 1);
  }

  void CarveDoors() {
    for (const auto& d : doors_) {
      const double t = kWall / 2 + 0.01;
      if (d.vertical_wall)
        canvas_.Fill({d.at - t, d.from, d.at + t, d.to}, Cell::kFree);
      else
        canvas_.Fill({d.from, d.at - t, d.to, d.at + t}, Cell::kFree);
    }
  }

  void Furnish() {
    if (!style_.loops) return;  // an island is a hole: a loop around it
    for (const auto& room : rooms_) {
      if (room.w() * room.h() < 9.0 || std::min(room.w(), room.h()) < 2.8 || !rng_.Bernoulli(0.7)) continue;
      // One island in a room, more in a hall, each in its own strip of the room so that they
      // neither touch nor close a passage.
      const int islands = std::max(1, std::min(style_.max_islands, static_cast<int>(room.w() / 4.0)));
      const double strip = room.w() / islands;
      for (int i = 0; i < islands; ++i) {
        const Rect cell{room.x0 + i * strip, room.y0, room.x0 + (i + 1) * strip, room.y1};
        const double fw = rng_.Uniform(0.5, std::min(1.6, cell.w() - 2.0));
        const double fh = rng_.Uniform(0.5, std::min(1.6, cell.h() - 2.0));
        const double cx = rng_.Uniform(cell.x0 + 1.0 + fw / 2, cell.x1 - 1.0 - fw / 2);
        const double cy = rng_.Uniform(cell.y0 + 1.0 + fh / 2, cell.y1 - 1.0 - fh / 2);
        canvas_.Fill({cx - fw / 2, cy - fh / 2, cx + fw / 2, cy + fh / 2}, Cell::kOccupied);
      }
    }
  }

 private:
  // A new wall at `at` would end on r's bounding walls: keep it clear of their doors.
  bool NearDoor(bool along_x, double at, const Rect& r) const {
    for (const auto& d : doors_) {
      if (d.vertical_wall == along_x) continue;  // parallel walls never meet
      const double wall = d.at;
      const bool bounds = along_x ? (std::abs(wall - r.y0) < 0.2 || std::abs(wall - r.y1) < 0.2)
                                  : (std::abs(wall - r.x0) < 0.2 || std::abs(wall - r.x1) < 0.2);
      if (bounds && at > d.from - kDoorKeepOut && at < d.to + kDoorKeepOut) return true;
    }
    return false;
  }

  Rng& rng_;
  Canvas& canvas_;
  PlanStyle style_;
  std::vector<Door> doors_;
  std::vector<Rect> rooms_;
};

}  // namespace

bool RandomFloorPlanSpec::IsValid(std::string* why) const {
  if (!(area_m2 >= 20.0 && area_m2 <= 2000.0)) {
    if (why) *why = "area must be between 20 and 2000 m²";
    return false;
  }
  if (!(resolution >= 0.01 && resolution <= 0.2)) {
    if (why) *why = "resolution must be between 0.01 and 0.2 m";
    return false;
  }
  return true;
}

RandomFloorPlanSpec ParseRandomFloorPlanSpec(const std::string& spec) {
  RandomFloorPlanSpec out;
  if (spec == "random") return out;
  if (spec.rfind("random:", 0) != 0) throw InputError("--map", spec, "expected random:seed=S,area=A");
  std::stringstream ss(spec.substr(7));
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto eq = item.find('=');
    if (eq == std::string::npos) throw InputError("--map", spec, "expected key=value in '" + item + "'");
    const std::string key = item.substr(0, eq), value = item.substr(eq + 1);
    try {
      size_t used = 0;
      if (key == "seed") {
        out.seed = std::stoull(value, &used);
      } else if (key == "area") {
        out.area_m2 = std::stod(value, &used);
      } else if (key == "resolution") {
        out.resolution = std::stod(value, &used);
      } else if (key == "layout" && (value == "rooms" || value == "open")) {
        out.layout = value == "open" ? RandomLayout::kOpen : RandomLayout::kRooms;
        used = value.size();
      } else if (key == "loops" && (value == "yes" || value == "no")) {
        out.loops = value == "yes";
        used = value.size();
      } else if (key == "layout" || key == "loops") {
        throw InputError("--map", spec, key + " takes " + (key == "layout" ? "rooms or open" : "yes or no"));
      } else {
        throw InputError("--map", spec, "unknown key '" + key + "' (seed, area, resolution, layout, loops)");
      }
      if (used != value.size()) throw std::invalid_argument(value);
    } catch (const std::logic_error&) {
      throw InputError("--map", spec, "bad value for " + key + ": '" + value + "'");
    }
  }
  std::string why;
  if (!out.IsValid(&why)) throw InputError("--map", spec, why);
  return out;
}

OccupancyMap GenerateRandomFloorPlan(const RandomFloorPlanSpec& spec) {
  std::string why;
  O4A_CHECK(spec.IsValid(&why), why);
  Rng rng = Rng(spec.seed).Derive(streams::kMapGen);
  // Walls and furniture take roughly a tenth of the footprint.
  const double footprint = spec.area_m2 * 1.12;
  const double aspect = rng.Uniform(1.0, 1.7);
  const double w = std::sqrt(footprint * aspect), h = footprint / w;
  Canvas canvas(w + 2 * kOuterWall, h + 2 * kOuterWall, spec.resolution);
  canvas.Fill({0, 0, w + 2 * kOuterWall, h + 2 * kOuterWall}, Cell::kOccupied);
  const Rect inside{kOuterWall, kOuterWall, kOuterWall + w, kOuterWall + h};
  canvas.Fill(inside, Cell::kFree);
  Planner planner(rng, canvas, StyleOf(spec));
  planner.Split(inside, 0);
  planner.CarveDoors();
  planner.Furnish();
  std::ostringstream name;
  name << "random_s" << spec.seed << "_a" << static_cast<int>(std::lround(spec.area_m2));
  if (spec.layout == RandomLayout::kOpen) name << "_open";
  if (!spec.loops) name << "_noloops";
  return canvas.Finish(name.str());
}

}  // namespace o4a::sim
