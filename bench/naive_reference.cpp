#include "bench/naive_reference.h"

#include <glm/gtc/quaternion.hpp>

#include <cmath>

namespace agewalk::bench {

namespace {

// A periodic uniform Catmull-Rom spline through the knots, at t in [0, 1).
double catmull_rom(const std::array<double, NaiveWalker::kKnots>& k, double t) {
  const int n = NaiveWalker::kKnots;
  const double x = t * n;
  const int i = static_cast<int>(std::floor(x));
  const double u = x - i;
  const double p0 = k[static_cast<std::size_t>((i - 1 + n) % n)], p1 = k[static_cast<std::size_t>(i % n)];
  const double p2 = k[static_cast<std::size_t>((i + 1) % n)], p3 = k[static_cast<std::size_t>((i + 2) % n)];
  return 0.5 * ((2 * p1) + (-p0 + p2) * u + (2 * p0 - 5 * p1 + 4 * p2 - p3) * u * u + (-p0 + 3 * p1 - 3 * p2 + p3) * u * u * u);
}

}  // namespace

NaiveWalker::NaiveWalker() {
  // Smooth gait-like curves: a few harmonics per curve, in degrees.
  for (int c = 0; c < kCurves; ++c)
    for (int i = 0; i < kKnots; ++i) {
      const double a = 2 * M_PI * i / kKnots;
      knots_[static_cast<std::size_t>(c)][static_cast<std::size_t>(i)] =
          (10 + c) * std::sin(a + 0.3 * c) + 4 * std::sin(2 * a + 0.7 * c) + 2 * std::cos(3 * a - 0.2 * c);
    }
  // A 22-joint tree: root, spine (3), neck, head; per side hip, knee, ankle, toe, shoulder, elbow, wrist,
  // hand (16). Parents come first.
  const int parents[kJoints] = {-1, 0, 1, 2, 3, 4, 0, 6, 7, 8, 0, 10, 11, 12, 3, 14, 15, 16, 3, 18, 19, 20};
  for (int j = 0; j < kJoints; ++j) {
    parent_[static_cast<std::size_t>(j)] = parents[j];
    offset_[static_cast<std::size_t>(j)] = glm::dvec3(0.02 * (j % 3), j == 0 ? 0.9 : -0.1 - 0.01 * j, 0.05 * ((j % 2) ? 1 : -1));
    mass_[static_cast<std::size_t>(j)] = 1.0 / kJoints;
  }
}

void NaiveWalker::pose(double phase, double time, double speed) {
  std::array<double, kCurves> angle{};
  for (int c = 0; c < kCurves; ++c) angle[static_cast<std::size_t>(c)] = catmull_rom(knots_[static_cast<std::size_t>(c)], phase);
  const double deg = M_PI / 180;
  com_ = glm::dvec3(0.0);
  for (int j = 0; j < kJoints; ++j) {
    // Joints 0-7 turn about two axes, the others about one: 30 curves in all.
    const auto J = static_cast<std::size_t>(j);
    glm::dquat local = glm::angleAxis(angle[J] * deg, glm::dvec3(0, 0, 1));
    if (j < 8) local = local * glm::angleAxis(angle[22 + J] * deg, glm::dvec3(1, 0, 0));
    if (parent_[J] < 0) {
      world_[J] = local;
      position_[J] = glm::dvec3(speed * time, 0.0, 0.0) + offset_[J];
    } else {
      const auto P = static_cast<std::size_t>(parent_[J]);
      world_[J] = world_[P] * local;
      position_[J] = position_[P] + world_[P] * offset_[J];
    }
    com_ += mass_[J] * position_[J];
  }
}

}  // namespace agewalk::bench
