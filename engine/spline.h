// A periodic, shape-preserving cubic (monotone Hermite, "pchip") through control points on the unit
// cycle [0, 1). It never overshoots its control values, and it is C1 across the wrap from 1 to 0.
#pragma once

#include <array>
#include <cstddef>

namespace agewalk {

class PeriodicPchip {
 public:
  static constexpr std::size_t kMaxKnots = 16;

  // Control points (t, v) with any t (wrapped into [0, 1)); at least 2 distinct t.
  // Returns false (and leaves the spline unusable) if fewer than 2 distinct knots remain.
  bool build(const double* t, const double* v, std::size_t n);

  double operator()(double t) const;
  double derivative(double t) const;  // d value / d t (per cycle)
  std::size_t size() const { return n_; }
  double knot_t(std::size_t i) const { return t_[i]; }
  double knot_v(std::size_t i) const { return v_[i]; }

 private:
  std::size_t segment(double t) const;
  std::size_t n_ = 0;
  std::array<double, kMaxKnots> t_{}, v_{}, m_{};
  // Per segment: v = c0 + x (c1 + x (c2 + x c3)), x = t - t_k.
  std::array<std::array<double, 4>, kMaxKnots> c_{};
};

// Wraps t into [0, 1).
inline double wrap01(double t) {
  double w = t - static_cast<double>(static_cast<long long>(t));
  if (w < 0) w += 1.0;
  if (w >= 1.0) w -= 1.0;
  return w;
}

}  // namespace agewalk
