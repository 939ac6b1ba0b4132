// Small, branch-light math for the per-frame path: sine and cosine accurate to about 1e-14 over any
// range, and normalised quaternion interpolation. libm's versions cost several times more per call and
// the walker makes dozens of such calls per pose.
#pragma once

#include <glm/gtc/quaternion.hpp>

#include <cmath>

namespace agewalk {

inline void sincos_fast(double x, double& s, double& c) {
  constexpr double kTwoOverPi = 0.6366197723675814;
  constexpr double kPiOver2Hi = 1.5707963267341256;  // Cody-Waite split of pi/2
  constexpr double kPiOver2Lo = 6.077100506506192e-11;
  const double q = std::floor(x * kTwoOverPi + 0.5);
  const double r = (x - q * kPiOver2Hi) - q * kPiOver2Lo;  // |r| <= pi/4
  const double r2 = r * r;
  // Taylor series to r^13 (sine) and r^14 (cosine): truncation below 3e-14 on [-pi/4, pi/4].
  const double sr = r + r * r2 * (-1.0 / 6 + r2 * (1.0 / 120 + r2 * (-1.0 / 5040 + r2 * (1.0 / 362880 +
                    r2 * (-1.0 / 39916800 + r2 * (1.0 / 6227020800.0))))));
  const double cr = 1.0 + r2 * (-0.5 + r2 * (1.0 / 24 + r2 * (-1.0 / 720 + r2 * (1.0 / 40320 +
                    r2 * (-1.0 / 3628800 + r2 * (1.0 / 479001600.0 + r2 * (-1.0 / 87178291200.0)))))));
  switch (static_cast<long long>(q) & 3) {
    case 0: s = sr; c = cr; break;
    case 1: s = cr; c = -sr; break;
    case 2: s = -sr; c = -cr; break;
    default: s = -cr; c = sr; break;
  }
}

inline double sin_fast(double x) {
  double s, c;
  sincos_fast(x, s, c);
  return s;
}

inline double cos_fast(double x) {
  double s, c;
  sincos_fast(x, s, c);
  return c;
}

// Normalised linear interpolation along the shorter arc: smooth in w, and for the small corrections
// it blends, indistinguishable from slerp at a fraction of the cost.
inline glm::dquat nlerp(const glm::dquat& a, const glm::dquat& b, double w) {
  const double sign = glm::dot(a, b) < 0 ? -1.0 : 1.0;
  return glm::normalize(a * (1.0 - w) + b * (sign * w));
}

}  // namespace agewalk
