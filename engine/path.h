// A walker's way across the floor, and the steps a user changes on it (the seed paper's system lets the
// animator give a path and override single steps).
//
// The path is a polyline of floor points (x, z in metres; the walkers walk along +x when there is none),
// its corners rounded by circular arcs, walked by arc length: the heading is continuous, so the pelvis and
// the feet turn into a corner instead of snapping round. Beyond its last point the path goes straight on.
#pragma once

#include <glm/vec2.hpp>

#include <string>
#include <vector>

namespace agewalk {

struct PathLimits {
  static constexpr std::size_t kPointsMax = 256;
  static constexpr double kCoordinateMax = 1000;   // m from the origin
  static constexpr double kTurnRadiusMin = 0.5;    // m: tighter than this people turn on the spot, which the walker does not
  static constexpr double kTurnRadiusMax = 20;     // m
  static constexpr double kTurnRadiusDefault = 1.5;
  static constexpr double kTurnMax = 135;          // deg at one point: a U-turn takes two points
  static constexpr int kStepIndexMax = 100000;
  static constexpr double kStepScaleMin = 0.6, kStepScaleMax = 1.5;  // a step 0.6-1.5 times the gait's own
  static constexpr std::size_t kStepsMax = 1000;
};

// A single step made longer or shorter. Step 1 is the first step of the walk, taken with the left foot (the
// walk starts at a right heel strike); the left foot takes the odd steps and the right foot the even ones.
struct StepOverride {
  int index = 1;
  double length_scale = 1;
};

class WalkPath {
 public:
  // No path: straight along +x from the origin.
  WalkPath();
  // Straight along +x from a floor point.
  static WalkPath straight(double x, double z);
  // Through floor points (x, z), at least two, with corners rounded by arcs of `turn_radius` (less where the
  // points are too close for it). Throws std::invalid_argument saying what is wrong, the point's number
  // (from 1) and the allowed range (callers name the key).
  static WalkPath through(const std::vector<glm::dvec2>& points, double turn_radius = PathLimits::kTurnRadiusDefault);

  // The user's points (empty for a straight walk), and the radius asked of the corners.
  const std::vector<glm::dvec2>& points() const { return points_; }
  double turn_radius() const { return turn_radius_; }
  bool turns() const { return turns_; }
  double length() const;  // to the last point, m (0 for a straight walk)

  // Floor point (x, z) at arc length s (m); before 0 and beyond the end, straight on.
  glm::dvec2 point(double s) const;
  // Heading at s, radians: 0 along +x, positive turning left (towards -z, the walkers' left).
  double heading(double s) const;
  // Whether any part of [s0, s1] lies on a corner's arc.
  bool curved_between(double s0, double s1) const;

  // Path coordinates: the floor point `across` m to the right of the path at s, and back (the nearest point of
  // the path: s, and the signed distance to the right of it). A point planted on the floor keeps its
  // coordinates, so a walk straightened by them keeps its feet still.
  glm::dvec2 at(double s, double across) const;
  glm::dvec2 coordinates(const glm::dvec2& floor_point) const;

 private:
  struct Piece {
    double s0 = 0, length = 0;  // arc length at its start; its length (the last piece runs on for ever)
    glm::dvec2 start{0.0};
    double heading = 0;         // at its start, rad
    double curvature = 0;       // 1/m, positive turning left; 0 on a straight piece
  };
  const Piece& piece_at(double s) const;

  std::vector<Piece> pieces_;
  std::vector<glm::dvec2> points_;
  double turn_radius_ = PathLimits::kTurnRadiusDefault;
  bool turns_ = false;
};

// What is wrong with a list of step overrides, or "" (indices 1..kStepIndexMax, each once; scales in range).
std::string steps_problem(const std::vector<StepOverride>& steps);

}  // namespace agewalk
