#pragma once
// Planar poses and the discrete action set of the paper (§IV-A).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace o4a {

constexpr double kPi = 3.14159265358979323846;
inline double DegToRad(double deg) { return deg * kPi / 180.0; }
inline double RadToDeg(double rad) { return rad * 180.0 / kPi; }
// Wraps an angle to (-pi, pi].
double WrapAngle(double rad);

struct Point2 {
  double x = 0.0;
  double y = 0.0;
};

// Position in metres (map frame) and heading in radians, counter-clockwise from +x.
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;
  Point2 position() const { return {x, y}; }
};

double Distance(const Point2& a, const Point2& b);

// Action ids match Habitat's (0 STOP, 1 FORWARD, 2 LEFT, 3 RIGHT); the IK head's class
// of an action is its id + 1, class 0 being NOT_CONNECTED.
enum class Action : std::int8_t { kStop = 0, kForward = 1, kRotateLeft = 2, kRotateRight = 3 };
constexpr int kNumActions = 4;
// Stored in datasets for the last frame of a trajectory, which has no next action.
constexpr std::int8_t kNoAction = -1;

std::string_view ActionName(Action a);
std::optional<Action> ActionFromId(int id);

}  // namespace o4a
