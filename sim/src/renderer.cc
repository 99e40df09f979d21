#include "o4a/sim/renderer.h"

#include <algorithm>
#include <cmath>
#include <deque>

#include "o4a/core/errors.h"
#include "o4a/core/grid_topology.h"
#include "o4a/core/rng.h"

namespace o4a::sim {

RayHit CastRay(const OccupancyMap& map, const Point2& from, double angle, double max_distance) {
  const GridGeometry& g = map.geometry();
  const double px = (from.x - g.origin.x) / g.resolution, py = (from.y - g.origin.y) / g.resolution;
  const double dx = std::cos(angle), dy = std::sin(angle);
  int cx = static_cast<int>(std::floor(px)), cy = static_cast<int>(std::floor(py));
  const int sx = dx > 0 ? 1 : -1, sy = dy > 0 ? 1 : -1;
  const double inv_dx = std::abs(dx) > 1e-12 ? std::abs(1.0 / dx) : 1e30;
  const double inv_dy = std::abs(dy) > 1e-12 ? std::abs(1.0 / dy) : 1e30;
  double t_x = (sx > 0 ? (cx + 1 - px) : (px - cx)) * inv_dx;
  double t_y = (sy > 0 ? (cy + 1 - py) : (py - cy)) * inv_dy;
  const double t_limit = max_distance / g.resolution;
  RayHit hit;
  hit.before_x = cx;
  hit.before_y = cy;
  double t = 0.0;
  if (map.IsWall(cx, cy)) {  // starting inside a wall: zero distance
    hit.cell_x = cx;
    hit.cell_y = cy;
    hit.point = from;
    return hit;
  }
  while (t < t_limit) {
    hit.before_x = cx;
    hit.before_y = cy;
    if (t_x < t_y) {
      t = t_x;
      t_x += inv_dx;
      cx += sx;
      hit.x_side = true;
    } else {
      t = t_y;
      t_y += inv_dy;
      cy += sy;
      hit.x_side = false;
    }
    if (map.IsWall(cx, cy)) break;
  }
  t = std::min(t, t_limit);
  hit.cell_x = cx;
  hit.cell_y = cy;
  hit.distance = t * g.resolution;
  hit.point = {from.x + dx * hit.distance, from.y + dy * hit.distance};
  return hit;
}

// -----------------------------------------------------------------------------------
// Styles: a palette and pattern per room.

struct Renderer::Style {
  float wall[3], accent[3], floor_a[3], floor_b[3], ceiling[3];
  int wall_pattern;   // 0 plain, 1 stripes, 2 wainscot, 3 bricks, 4 panels
  int floor_pattern;  // 0 tiles, 1 planks, 2 carpet
  float pattern_scale;
};

namespace {

std::uint64_t Hash(std::uint64_t a, std::uint64_t b = 0, std::uint64_t c = 0, std::uint64_t d = 0) {
  std::uint64_t s = a * 0x9E3779B97F4A7C15ULL ^ (b + 0x632BE59BD9B4E019ULL) * 0xC2B2AE3D27D4EB4FULL;
  s ^= (c + 0x165667B19E3779F9ULL) * 0xD6E8FEB86659FD93ULL;
  s ^= (d + 0x27D4EB2F165667C5ULL) * 0x94D049BB133111EBULL;
  return SplitMix64(s);
}
double Unit(std::uint64_t h) { return static_cast<double>(h >> 11) * 0x1.0p-53; }

void Hsv(double h, double s, double v, float out[3]) {
  h = std::fmod(h, 360.0) / 60.0;
  const int i = static_cast<int>(h);
  const double f = h - i, p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  double r, g, b;
  switch (i) {
    case 0:
      r = v, g = t, b = p;
      break;
    case 1:
      r = q, g = v, b = p;
      break;
    case 2:
      r = p, g = v, b = t;
      break;
    case 3:
      r = p, g = q, b = v;
      break;
    case 4:
      r = t, g = p, b = v;
      break;
    default:
      r = v, g = p, b = q;
      break;
  }
  out[0] = static_cast<float>(r * 255);
  out[1] = static_cast<float>(g * 255);
  out[2] = static_cast<float>(b * 255);
}

inline double Fract(double x) { return x - std::floor(x); }

inline void Put(std::uint8_t* px, const float c[3], float shade) {
  for (int k = 0; k < 3; ++k) px[k] = static_cast<std::uint8_t>(std::clamp(c[k] * shade, 0.0f, 255.0f));
}

// What hangs on one wall segment: a painting, a door, a shelf, or nothing.
struct Detail {
  int kind = 0;  // 0 none, 1 painting, 2 door, 3 shelf
  double u0 = 0, u1 = 0, h0 = 0, h1 = 0;
  float colour[3] = {0, 0, 0};
};

Detail DetailFor(std::uint64_t key) {
  Detail d;
  const double r = Unit(Hash(key, 1));
  if (r < 0.30) {
    d.kind = 1;
    d.u0 = 0.2 + 0.2 * Unit(Hash(key, 2));
    d.u1 = d.u0 + 0.25 + 0.25 * Unit(Hash(key, 3));
    d.h0 = 1.1 + 0.2 * Unit(Hash(key, 4));
    d.h1 = d.h0 + 0.4 + 0.4 * Unit(Hash(key, 5));
    Hsv(360 * Unit(Hash(key, 6)), 0.7, 0.85, d.colour);
  } else if (r < 0.42) {
    d.kind = 2;
    d.u0 = 0.15;
    d.u1 = 0.85;
    d.h0 = 0.0;
    d.h1 = 2.0;
    Hsv(25 + 20 * Unit(Hash(key, 7)), 0.6, 0.35 + 0.15 * Unit(Hash(key, 8)), d.colour);
  } else if (r < 0.52) {
    d.kind = 3;
    d.u0 = 0.05;
    d.u1 = 0.95;
    d.h0 = 0.0;
    d.h1 = 0.9 + 0.6 * Unit(Hash(key, 9));
    Hsv(30, 0.3, 0.3 + 0.3 * Unit(Hash(key, 10)), d.colour);
  }
  return d;
}

}  // namespace

bool Renderer::Options::IsValid(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (width < 4 || height < 4 || width > 2048 || height > 2048) return fail("image size must be 4..2048 px");
  if (!(hfov_deg > 10 && hfov_deg < 170)) return fail("hfov_deg must lie in (10, 170)");
  if (!(light_intensity > 0 && light_intensity <= 4)) return fail("light_intensity must lie in (0, 4]");
  if (!std::isfinite(light_direction_deg)) return fail("light_direction_deg must be finite");
  if (!(camera_height_m > 0 && camera_height_m < wall_height_m))
    return fail("camera_height_m must be positive and below wall_height_m");
  if (!(max_depth_m > 0)) return fail("max_depth_m must be positive");
  return true;
}

Renderer::Renderer(std::shared_ptr<const OccupancyMap> map, Options options,
                   std::shared_ptr<const OccupancyMap> rooms_of)
    : map_(std::move(map)), options_(options) {
  std::string why;
  O4A_CHECK(options_.IsValid(&why), why);
  O4A_CHECK(!rooms_of || (rooms_of->geometry().width == map_->geometry().width &&
                          rooms_of->geometry().height == map_->geometry().height),
            "the rooms' map has another grid");
  focal_ = (options_.width / 2.0) / std::tan(DegToRad(options_.hfov_deg) / 2.0);
  ComputeRooms(rooms_of ? *rooms_of : *map_);
}

Renderer::~Renderer() = default;

const std::vector<std::int32_t>& Renderer::room_labels() const { return room_of_cell_; }
int Renderer::num_rooms() const { return static_cast<int>(styles_.size()); }

void Renderer::ComputeRooms(const OccupancyMap& rooms_of) {
  // Rooms: free space eroded past doorway half-widths splits at the doors; each part
  // seeds a room that then grows back over all free cells (breadth first), of either map.
  const GridGeometry& g = map_->geometry();
  const size_t n = static_cast<size_t>(g.width) * g.height;
  NavigableReport ignored;
  std::vector<std::uint8_t> core(n, 0);
  {
    // Clearance ≥ 0.55 m closes doorways up to 1.1 m wide.
    NavigableSpace wide = ComputeNavigableSpace(rooms_of, 0.05, "rooms", &ignored);
    for (size_t i = 0; i < n; ++i) core[i] = wide.clearance[i] >= 0.55f;
  }
  const ComponentLabels seeds = LabelComponents(core, g.width, g.height, 8);
  const std::int64_t min_seed = static_cast<std::int64_t>(0.3 / g.CellArea());
  room_of_cell_.assign(n, -1);
  std::deque<std::int32_t> frontier;
  std::vector<std::int32_t> remap(seeds.sizes.size(), -1);
  int rooms = 0;
  for (size_t l = 0; l < seeds.sizes.size(); ++l)
    if (seeds.sizes[l] >= min_seed) remap[l] = rooms++;
  for (size_t i = 0; i < n; ++i) {
    if (seeds.label[i] >= 0 && remap[seeds.label[i]] >= 0) {
      room_of_cell_[i] = remap[seeds.label[i]];
      frontier.push_back(static_cast<std::int32_t>(i));
    }
  }
  if (rooms == 0) rooms = 1;
  // Over the free cells of the rooms' map, then on into those only `map` has free (furniture taken
  // away since): the rooms' map's labels stay as they are.
  const auto grow = [&](const OccupancyMap& through) {
    while (!frontier.empty()) {
      const int c = frontier.front();
      frontier.pop_front();
      const int cx = c % g.width, cy = c / g.width;
      static const int kDx[4] = {1, -1, 0, 0}, kDy[4] = {0, 0, 1, -1};
      for (int k = 0; k < 4; ++k) {
        const int nx = cx + kDx[k], ny = cy + kDy[k];
        if (!g.Contains(nx, ny) || through.IsWall(nx, ny)) continue;
        const int id = g.Index(nx, ny);
        if (room_of_cell_[id] >= 0) continue;
        room_of_cell_[id] = room_of_cell_[c];
        frontier.push_back(id);
      }
    }
  };
  grow(rooms_of);
  if (&rooms_of != map_.get()) {
    for (size_t i = 0; i < n; ++i)
      if (room_of_cell_[i] >= 0) frontier.push_back(static_cast<std::int32_t>(i));
    grow(*map_);
  }
  styles_.resize(static_cast<size_t>(rooms));
  for (int r = 0; r < rooms; ++r) {
    // Salted by the map's name, so that buildings differ as well as rooms.
    std::uint64_t salt = 1469598103934665603ULL;
    for (char ch : map_->name()) salt = (salt ^ static_cast<unsigned char>(ch)) * 1099511628211ULL;
    const std::uint64_t k = Hash(options_.texture_seed, salt, static_cast<std::uint64_t>(r));
    Style& s = styles_[r];
    const double hue = 360.0 * Unit(Hash(k, 1));
    Hsv(hue, 0.18 + 0.4 * Unit(Hash(k, 2)), 0.6 + 0.3 * Unit(Hash(k, 3)), s.wall);
    Hsv(hue + 150 + 60 * Unit(Hash(k, 4)), 0.45, 0.5 + 0.3 * Unit(Hash(k, 5)), s.accent);
    const double floor_hue = 20 + 40 * Unit(Hash(k, 6)) + (Unit(Hash(k, 7)) < 0.3 ? 180 : 0);
    Hsv(floor_hue, 0.35 + 0.2 * Unit(Hash(k, 8)), 0.45 + 0.2 * Unit(Hash(k, 9)), s.floor_a);
    Hsv(floor_hue + 10, 0.3, 0.3 + 0.15 * Unit(Hash(k, 10)), s.floor_b);
    Hsv(hue, 0.06, 0.85 + 0.1 * Unit(Hash(k, 11)), s.ceiling);
    s.wall_pattern = static_cast<int>(Hash(k, 12) % 5);
    s.floor_pattern = static_cast<int>(Hash(k, 13) % 3);
    s.pattern_scale = static_cast<float>(0.25 + 0.35 * Unit(Hash(k, 14)));
  }
}

Renderer::ColumnSpan Renderer::WallSpan(const Pose2& pose, int u) const {
  const double offset = std::atan((options_.width / 2.0 - (u + 0.5)) / focal_);
  const RayHit hit = CastRay(*map_, pose.position(), pose.theta + offset, options_.max_depth_m);
  ColumnSpan span;
  span.depth_m = std::max(hit.distance * std::cos(offset), 1e-3);
  span.top =
      options_.height / 2.0 - focal_ * (options_.wall_height_m - options_.camera_height_m) / span.depth_m;
  span.bottom = options_.height / 2.0 + focal_ * options_.camera_height_m / span.depth_m;
  return span;
}

Image Renderer::Render(const Pose2& pose) const {
  Image img(options_.width, options_.height);
  Render(pose, &img);
  return img;
}

void Renderer::Render(const Pose2& pose, Image* out) const {
  const int W = options_.width, H = options_.height;
  if (out->width != W || out->height != H) *out = Image(W, H);
  const GridGeometry& g = map_->geometry();
  const double cx = W / 2.0, cy = H / 2.0, f = focal_;
  const double cam_h = options_.camera_height_m, wall_h = options_.wall_height_m;
  const Point2 eye = pose.position();
  int eye_cx, eye_cy;
  g.ToCell(eye, &eye_cx, &eye_cy);
  static const Style kDefault = [] {
    Style s{};
    Hsv(0, 0, 0.6, s.wall);
    Hsv(0, 0, 0.4, s.accent);
    Hsv(30, 0.3, 0.4, s.floor_a);
    Hsv(30, 0.3, 0.3, s.floor_b);
    Hsv(0, 0, 0.85, s.ceiling);
    return s;
  }();
  auto RoomAt = [&](int x, int y) { return g.Contains(x, y) ? room_of_cell_[g.Index(x, y)] : -1; };
  auto style_at = [&](int x, int y) -> const Style& {
    const int r = RoomAt(x, y);
    return r >= 0 ? styles_[r] : kDefault;
  };

  for (int u = 0; u < W; ++u) {
    const double offset = std::atan((cx - (u + 0.5)) / f);  // left of centre is positive
    const double angle = pose.theta + offset;
    const double cos_off = std::cos(offset);
    const RayHit hit = CastRay(*map_, eye, angle, options_.max_depth_m);
    const double z = std::max(hit.distance * cos_off, 1e-3);
    const Style& wall_style = style_at(hit.before_x, hit.before_y);
    // Position along the wall face, and the segment (for details) it belongs to.
    const double s = hit.x_side ? hit.point.y : hit.point.x;
    const double seg_len = 1.2;
    const double seg = std::floor(s / seg_len), local = s / seg_len - seg;
    const int line = hit.x_side ? hit.cell_x : hit.cell_y;
    const std::uint64_t key = Hash(
        options_.texture_seed,
        static_cast<std::uint64_t>(hit.x_side * 2 + (hit.before_x < hit.cell_x || hit.before_y < hit.cell_y)),
        static_cast<std::uint64_t>(line + 100000) * 131 + static_cast<std::uint64_t>(seg + 100000),
        static_cast<std::uint64_t>(RoomAt(hit.before_x, hit.before_y) + 1));
    const Detail detail = DetailFor(key);
    const bool detail_column = detail.kind != 0 && local >= detail.u0 && local < detail.u1;
    // Walls facing the light are brightest: by default the light comes along x (x-facing 1.0,
    // y-facing 0.82); another direction shades them by how squarely they face it.
    double facing = hit.x_side ? 1.0 : 0.82;
    if (options_.light_direction_deg != 0.0) {
      const double phi = DegToRad(options_.light_direction_deg);
      facing = 0.82 + 0.18 * std::abs(hit.x_side ? std::cos(phi) : std::sin(phi));
    }
    const float wall_shade = static_cast<float>(options_.light_intensity * facing / (1.0 + 0.09 * z));
    const double dir_x = std::cos(angle), dir_y = std::sin(angle);

    for (int v = 0; v < H; ++v) {
      std::uint8_t* px = out->pixel(u, v);
      const double row = (v + 0.5) - cy;     // positive below the horizon
      const double h = cam_h - row * z / f;  // world height where this pixel meets the wall plane
      if (h >= 0.0 && h < wall_h) {
        const float* colour = wall_style.wall;
        float local_shade = 1.0f;
        if (detail_column && h >= detail.h0 && h < detail.h1) {
          colour = detail.colour;
          // A frame around paintings, shelf boards every 0.3 m.
          if (detail.kind == 1 && (local - detail.u0 < 0.03 || detail.u1 - local < 0.03 ||
                                   h - detail.h0 < 0.04 || detail.h1 - h < 0.04))
            local_shade = 0.45f;
          if (detail.kind == 3 && Fract(h / 0.3) < 0.12) local_shade = 0.6f;
        } else {
          const double sc = wall_style.pattern_scale;
          switch (wall_style.wall_pattern) {
            case 1:  // vertical stripes
              if (Fract(s / sc) < 0.5) colour = wall_style.accent;
              break;
            case 2:  // wainscot below a rail
              if (h < 0.9) colour = wall_style.accent;
              if (std::abs(h - 0.9) < 0.04) local_shade = 0.5f;
              break;
            case 3: {  // bricks
              const double brick_row = std::floor(h / 0.2);
              const double bu = Fract(s / 0.45 + 0.5 * std::fmod(brick_row, 2.0));
              if (Fract(h / 0.2) < 0.12 || bu < 0.05) local_shade = 0.7f;
              break;
            }
            case 4:  // tall panels
              if (Fract(s / (2 * sc)) < 0.04) local_shade = 0.55f;
              if (h > 2.1) colour = wall_style.accent;
              break;
            default:
              break;
          }
          if (h < 0.08) local_shade *= 0.5f;  // skirting board
        }
        Put(px, colour, wall_shade * local_shade);
      } else if (h < 0.0) {
        // Floor: the point on the ground this pixel sees.
        const double depth = f * cam_h / row;
        const double along = depth / cos_off;
        const double wx = eye.x + dir_x * along, wy = eye.y + dir_y * along;
        int fx, fy;
        g.ToCell({wx, wy}, &fx, &fy);
        const Style& st = style_at(fx, fy);
        bool alt;
        switch (st.floor_pattern) {
          case 0:
            alt = (static_cast<long>(std::floor(wx / 0.5)) + static_cast<long>(std::floor(wy / 0.5))) & 1;
            break;
          case 1:
            alt = Fract(wy / 0.18) < 0.08 || Fract(wx / 1.1 + 0.37 * std::floor(wy / 0.18)) < 0.03;
            break;
          default:
            alt = (static_cast<long>(std::floor(wx / 2.0)) + static_cast<long>(std::floor(wy / 2.0))) & 1;
            break;
        }
        Put(px, alt ? st.floor_b : st.floor_a,
            static_cast<float>(options_.light_intensity / (1.0 + 0.12 * depth)));
      } else {
        // Ceiling, with light panels on a 1.5 m grid.
        const double depth = f * (wall_h - cam_h) / (-row);
        const double along = depth / cos_off;
        const double wx = eye.x + dir_x * along, wy = eye.y + dir_y * along;
        int fx, fy;
        g.ToCell({wx, wy}, &fx, &fy);
        const Style& st = style_at(fx, fy);
        const bool lamp = Fract(wx / 1.5) < 0.25 && Fract(wy / 1.5) < 0.25;
        Put(px, st.ceiling,
            static_cast<float>(options_.light_intensity * (lamp ? 1.15 : 0.9) / (1.0 + 0.1 * depth)));
      }
    }
  }
}

}  // namespace o4a::sim
