#pragma once
// Raycasting renderer for the occupancy grid: perspective-correct walls, floor and
// ceiling with distance shading. Walls are textured per room (found by segmenting the
// free space at its doorways) and per wall segment (paintings, doors, shelves), so
// views of one room look alike while places stay recognisable.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "o4a/core/observation.h"
#include "o4a/core/pose.h"
#include "o4a/sim/occupancy_map.h"

namespace o4a::sim {

// Where a ray from a point first meets a wall cell.
struct RayHit {
  double distance = 0.0;           // metres along the ray
  bool x_side = false;             // crossed a cell boundary at constant x
  int cell_x = 0, cell_y = 0;      // the wall cell
  int before_x = 0, before_y = 0;  // the last free cell on the ray
  Point2 point;                    // where the ray meets the wall
};
RayHit CastRay(const OccupancyMap& map, const Point2& from, double angle, double max_distance);

class Renderer {
 public:
  struct Options {
    int width = 64;
    int height = 64;
    double hfov_deg = 90.0;  // paper: 90° per camera
    double camera_height_m = 1.0;
    double wall_height_m = 2.5;
    double max_depth_m = 40.0;
    std::uint64_t texture_seed = 0;  // varies the building's palette
    // The light: a multiplier on every surface's brightness, and the direction (degrees in the
    // map frame) the walls are lit from; 1 and 0 are the default look. Another time of day for
    // navigation than for collection: set them differently in the two.
    double light_intensity = 1.0;
    double light_direction_deg = 0.0;
    bool IsValid(std::string* why) const;
  };

  // `rooms_of`: the building whose rooms give the walls, floors and details their looks — the map as
  // collected, when `map` is that building with furniture moved since (moved_furniture.h), so that a
  // box does not repaint the rooms around it; null: `map` itself.
  Renderer(std::shared_ptr<const OccupancyMap> map, Options options,
           std::shared_ptr<const OccupancyMap> rooms_of = nullptr);
  ~Renderer();

  // The camera at `pose` looking along pose.theta (back camera: theta + pi).
  Image Render(const Pose2& pose) const;
  void Render(const Pose2& pose, Image* out) const;
  const Options& options() const { return options_; }
  // Room label of each grid cell (-1 for the rooms' map's walls and unassigned cells).
  const std::vector<std::int32_t>& room_labels() const;
  int num_rooms() const;

  double focal_px() const { return focal_; }

  // The rows a wall covers in column u: pixel row v is wall when top <= v + 0.5 < bottom
  // (perspective: top = H/2 - f (wall_h - cam_h) / z, bottom = H/2 + f cam_h / z, z the
  // depth along the optical axis).
  struct ColumnSpan {
    double depth_m = 0.0;
    double top = 0.0;
    double bottom = 0.0;
  };
  ColumnSpan WallSpan(const Pose2& pose, int u) const;

 private:
  struct Style;
  void ComputeRooms(const OccupancyMap& rooms_of);
  std::shared_ptr<const OccupancyMap> map_;
  Options options_;
  double focal_;
  std::vector<std::int32_t> room_of_cell_;
  std::vector<Style> styles_;
};

}  // namespace o4a::sim
