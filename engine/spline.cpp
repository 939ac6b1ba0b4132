#include "engine/spline.h"

#include <algorithm>
#include <cmath>

namespace agewalk {

bool PeriodicPchip::build(const double* t, const double* v, std::size_t n) {
  n_ = 0;
  if (n > kMaxKnots) return false;
  // Insertion sort of the wrapped knots (n is small); coincident knots keep the later value.
  for (std::size_t i = 0; i < n; ++i) {
    double ti = wrap01(t[i]);
    std::size_t k = 0;
    while (k < n_ && t_[k] < ti) ++k;
    if (k < n_ && std::fabs(t_[k] - ti) < 1e-12) {
      v_[k] = v[i];
      continue;
    }
    for (std::size_t j = n_; j > k; --j) {
      t_[j] = t_[j - 1];
      v_[j] = v_[j - 1];
    }
    t_[k] = ti;
    v_[k] = v[i];
    ++n_;
  }
  if (n_ < 2) {
    n_ = 0;
    return false;
  }
  // Fritsch-Carlson slopes with every knot interior thanks to the wrap.
  std::array<double, kMaxKnots> h{}, d{};
  for (std::size_t i = 0; i < n_; ++i) {
    std::size_t j = (i + 1) % n_;
    h[i] = (j == 0 ? t_[0] + 1.0 : t_[j]) - t_[i];
    d[i] = (v_[j] - v_[i]) / h[i];
  }
  for (std::size_t i = 0; i < n_; ++i) {
    std::size_t p = (i + n_ - 1) % n_;
    if (d[p] * d[i] <= 0.0) {
      m_[i] = 0.0;
    } else {
      double w1 = 2.0 * h[i] + h[p];
      double w2 = h[i] + 2.0 * h[p];
      m_[i] = (w1 + w2) / (w1 / d[p] + w2 / d[i]);
    }
  }
  for (std::size_t i = 0; i < n_; ++i) {
    const std::size_t j = (i + 1) % n_;
    c_[i] = {v_[i], m_[i], (3 * d[i] - 2 * m_[i] - m_[j]) / h[i], (m_[i] + m_[j] - 2 * d[i]) / (h[i] * h[i])};
  }
  return true;
}

std::size_t PeriodicPchip::segment(double t) const {
  // Last knot at or before t; t below the first knot belongs to the wrapping segment.
  std::size_t k = n_ - 1;
  for (std::size_t i = 0; i < n_; ++i) {
    if (t_[i] <= t) k = i; else break;
  }
  return k;
}

double PeriodicPchip::operator()(double t) const {
  t = wrap01(t);
  const std::size_t k = segment(t);
  double x = t - t_[k];
  if (x < 0) x += 1.0;
  const auto& c = c_[k];
  return c[0] + x * (c[1] + x * (c[2] + x * c[3]));
}

double PeriodicPchip::derivative(double t) const {
  t = wrap01(t);
  std::size_t k = segment(t);
  std::size_t j = (k + 1) % n_;
  double t0 = t_[k];
  double h = (j == 0 ? t_[0] + 1.0 : t_[j]) - t0;
  double x = t - t0;
  if (x < 0) x += 1.0;
  double s = x / h;
  double s2 = s * s;
  double d00 = 6 * s2 - 6 * s, d10 = 3 * s2 - 4 * s + 1, d01 = -6 * s2 + 6 * s, d11 = 3 * s2 - 2 * s;
  return (d00 * v_[k] + d01 * v_[j]) / h + d10 * m_[k] + d11 * m_[j];
}

}  // namespace agewalk
