// Sagittal angles from a joint's local rotation (degrees, clinical signs), as a gait lab reports them: the
// flexion of a child segment pointing down its -Y axis in the parent's frame (the hip; the knee is its
// negative), and the foot's forward axis in the shank's frame (dorsiflexion +).
#pragma once

#include <glm/gtc/quaternion.hpp>

#include <cmath>

namespace agewalk {

inline double flexion_down(const glm::dquat& local) {
  const glm::dvec3 d = local * glm::dvec3(0, -1, 0);
  return std::atan2(d.x, -d.y) * 57.29577951308232;
}

inline double foot_angle(const glm::dquat& local) {
  const glm::dvec3 f = local * glm::dvec3(1, 0, 0);
  return std::atan2(f.y, f.x) * 57.29577951308232;
}

}  // namespace agewalk
