// The walker's internal vocabulary, shared by walker.cpp (gait and clock) and foot_lock.cpp (the foot
// lock): its constants and small rotation helpers. Not part of the engine's interface.
#pragma once

#include "engine/body.h"
#include "engine/fast_math.h"

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>

namespace agewalk::walker_detail {


constexpr double kPi = 3.141592653589793;
constexpr double kDeg = kPi / 180.0;
constexpr double kRvFloor = 1e-3;           // below this the walker stands still
constexpr double kLandBlendStart = 0.75;    // swing fraction where the foot starts to seek the ground
constexpr double kLiftBlendEnd = 0.40;      // swing fraction where the toe-off correction has faded out
constexpr double kToeBlendStart = 0.20;     // swing fractions over which the toes, flat at toe off, straighten
constexpr double kToeBlendEnd = 0.70;
constexpr double kHeightHandover = 0.05;    // fraction of double support over which the height passes to the leading leg
constexpr double kStanceAnkleRange = 6.0;   // deg the stance ankle may depart from the pattern to fit the leg
constexpr double kMaxHeelRise = -75.0;      // deg: the steepest a stance foot pitches on its forefoot
constexpr double kCapShare = 0.25;           // the leading leg's share of what the two legs of double support disagree on
constexpr double kExitFade = 0.10;          // cycle fraction after toe off over which the leading leg takes the full height
constexpr double kLandingApproach = 0.09;   // cycle fraction before heel strike over which the body is let down onto the landing leg
constexpr double kLetDown = 0.7;           // the body's share of the landing leg's shortfall at heel strike (the rest: the leg swings back)
constexpr double kLandingKnee = 6.0;        // deg: the least knee flexion at heel strike
constexpr double kSwingClearance = 0.012;   // m, the swing foot's least height over the floor in mid-swing
constexpr double kClearanceRamp = 0.06;     // swing fraction over which that clearance comes in after toe off
constexpr double kReach = 0.9995;           // stance legs stretch to this fraction of their length at most
constexpr double kSoftStart = 0.985;        // swing legs start to stretch softly at this fraction
constexpr double kToeRollMax = 40.0;        // deg the toes may roll about their tip, the heel high (the toe rocker)
constexpr double kToeRollFrom = 20.0, kToeRollFull = 40.0;  // deg of heel rise over which the toe rocker comes in
constexpr double kHipAdduction = 1.0;       // deg
constexpr double kToeRollRelease = 0.15;    // swing fraction over which toes that left on their tips come back to flat
constexpr double kHeelArc = 25.0;           // deg: the heel arc's extent behind straight down (see Body)

inline glm::dquat rot_x(double deg) {
  double s, c;
  sincos_fast(0.5 * deg * kDeg, s, c);
  return {c, s, 0, 0};
}
inline glm::dquat rot_y(double deg) {
  double s, c;
  sincos_fast(0.5 * deg * kDeg, s, c);
  return {c, 0, s, 0};
}
inline glm::dquat rot_z(double deg) {
  double s, c;
  sincos_fast(0.5 * deg * kDeg, s, c);
  return {c, 0, 0, s};
}

// A soft upper limit: y itself below cap - k, approaching cap from below above that; C1, never above cap.
inline double soft_cap(double y, double cap, double k) {
  const double knee = cap - k;
  return y <= knee ? y : knee + k * (1.0 - std::exp(-(y - knee) / k));
}

// max(d, 0), smoothed over a millimetre.
inline double smooth_positive(double d) { return 0.5 * (d + std::sqrt(d * d + 1e-6)); }


inline double smoothstep(double e0, double e1, double x) {
  const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

// The shortest rotation taking unit vector a onto unit vector b.
inline glm::dquat rotation_between(const glm::dvec3& a, const glm::dvec3& b) {
  const double d = glm::dot(a, b);
  if (d > 1.0 - 1e-15) return {1, 0, 0, 0};
  if (d < -1.0 + 1e-12) {
    glm::dvec3 axis = glm::cross({1, 0, 0}, a);
    if (glm::dot(axis, axis) < 1e-12) axis = glm::cross({0, 1, 0}, a);
    return glm::angleAxis(kPi, glm::normalize(axis));
  }
  const glm::dvec3 c = glm::cross(a, b);
  return glm::normalize(glm::dquat(1.0 + d, c.x, c.y, c.z));
}

constexpr int kHip[2] = {static_cast<int>(Joint::RHip), static_cast<int>(Joint::LHip)};
constexpr int kKnee[2] = {static_cast<int>(Joint::RKnee), static_cast<int>(Joint::LKnee)};
constexpr int kAnkle[2] = {static_cast<int>(Joint::RAnkle), static_cast<int>(Joint::LAnkle)};
constexpr int kMid[2] = {static_cast<int>(Joint::RMidtarsal), static_cast<int>(Joint::LMidtarsal)};
constexpr int kHeel[2] = {static_cast<int>(Site::RHeel), static_cast<int>(Site::LHeel)};
constexpr int kToe[2] = {static_cast<int>(Site::RToe), static_cast<int>(Site::LToe)};


// A rotation's pitch: the angle of its forward axis above the horizontal, deg.
inline double pitch_of(const glm::dquat& q) {
  const glm::dvec3 fwd = q * glm::dvec3(1, 0, 0);
  return std::asin(std::clamp(fwd.y, -1.0, 1.0)) / kDeg;
}

}  // namespace agewalk::walker_detail
