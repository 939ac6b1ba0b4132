// The naive reference the engine's throughput is measured against (built -O2, one core): what a first
// implementation of a procedural walker would do per pose, without any of the engine's care. Thirty periodic
// Catmull-Rom splines give the joint angles at a phase; glm quaternions give local rotations; a plain loop
// down a 22-joint tree gives world positions; a weighted sum gives the centre of mass. No foot lock, no
// contacts.
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include <array>

namespace agewalk::bench {

class NaiveWalker {
 public:
  static constexpr int kJoints = 22, kCurves = 30, kKnots = 16;
  NaiveWalker();
  // One pose at the cycle phase in [0, 1): the root travels along +x at `speed` m/s over `time` s.
  void pose(double phase, double time, double speed);
  const glm::dvec3& com() const { return com_; }
  const std::array<glm::dvec3, kJoints>& positions() const { return position_; }

 private:
  std::array<std::array<double, kKnots>, kCurves> knots_{};
  std::array<int, kJoints> parent_{};
  std::array<glm::dvec3, kJoints> offset_{};
  std::array<double, kJoints> mass_{};
  std::array<glm::dquat, kJoints> world_{};
  std::array<glm::dvec3, kJoints> position_{};
  glm::dvec3 com_{0.0};
};

}  // namespace agewalk::bench
