#include "analysis/reference_data.h"

#include "engine/error.h"
#include "engine/json_reader.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace agewalk {

namespace {
constexpr double kRadToDeg = 57.29577951308232;

double angle_of(double dx, double dy) { return std::atan2(dy, dx) * kRadToDeg; }

// Linear resampling of y(x) at n points spanning [x0, x1].
std::vector<double> resample(const std::vector<double>& x, const std::vector<double>& y, double x0, double x1,
                             int n) {
  std::vector<double> out;
  std::size_t k = 0;
  for (int i = 0; i < n; ++i) {
    const double xi = x0 + (x1 - x0) * i / (n - 1);
    while (k + 2 < x.size() && x[k + 1] < xi) ++k;
    const double w = (xi - x[k]) / (x[k + 1] - x[k]);
    out.push_back(y[k] + w * (y[k + 1] - y[k]));
  }
  return out;
}
}  // namespace

WinterStride load_winter_stride(const std::string& path) {
  const std::string text = read_text_file(path);
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  std::getline(in, line);
  struct Row { double t, rib[2], hip[2], knee[2], fib[2], ankle[2], heel[2], mt5[2], toe[2]; };
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    double frame;
    Row r{};
    if (!(ls >> frame >> r.t)) continue;
    double* cols[] = {r.rib, r.hip, r.knee, r.fib, r.ankle, r.heel, r.mt5, r.toe};
    bool ok = true;
    for (double* c : cols) ok = ok && static_cast<bool>(ls >> c[0] >> c[1]);
    if (!ok) throw LoadError(path, "", "row " + std::to_string(rows.size() + 1) + " does not hold 18 numbers");
    rows.push_back(r);
  }
  if (rows.size() < 20) throw LoadError(path, "", "holds too few rows for a stride");
  WinterStride w;
  double hip_height = 0;
  for (const Row& r : rows) {
    const double thigh = angle_of(r.knee[0] - r.hip[0], r.knee[1] - r.hip[1]);
    const double shank = angle_of(r.ankle[0] - r.knee[0], r.ankle[1] - r.knee[1]);
    const double foot = angle_of(r.toe[0] - r.heel[0], r.toe[1] - r.heel[1]);
    w.time.push_back(r.t);
    w.hip.push_back(thigh + 90.0);
    w.knee.push_back(thigh - shank);
    w.ankle.push_back(foot - shank - 90.0);
    hip_height += r.hip[1] / 100.0;
  }
  w.hip_height = hip_height / static_cast<double>(rows.size());
  // Events from the foot markers' forward velocities (central differences): heel strike when, after a
  // swing, the heel marker slows below kEventSpeed; toe off when, after the foot has been planted, the toe
  // marker speeds up past it. Each event is dated to the interpolated crossing, between frames.
  constexpr double kEventSpeed = 0.5;  // m/s
  const int n = static_cast<int>(rows.size());
  auto velocity = [&](int i, bool heel_marker) {
    const Row& a = rows[static_cast<std::size_t>(std::max(i - 1, 0))];
    const Row& b = rows[static_cast<std::size_t>(std::min(i + 1, n - 1))];
    const double xa = heel_marker ? a.heel[0] : a.toe[0], xb = heel_marker ? b.heel[0] : b.toe[0];
    return (xb - xa) / 100.0 / (b.t - a.t);
  };
  // Crossing of kEventSpeed between frames i and i+1, as a time.
  auto crossing = [&](int i, bool heel_marker) {
    const double v0 = velocity(i, heel_marker), v1 = velocity(i + 1, heel_marker);
    const double frac = std::clamp((kEventSpeed - v0) / (v1 - v0), 0.0, 1.0);
    const double t0 = rows[static_cast<std::size_t>(i)].t, t1 = rows[static_cast<std::size_t>(i + 1)].t;
    return t0 + frac * (t1 - t0);
  };
  // From `from`: the first frame i where the marker's speed goes from fast (>= 2 kEventSpeed before) to
  // below kEventSpeed at i + 1 (slowing), or from still to above it (speeding up).
  auto find = [&](int from, bool heel_marker, bool slowing) {
    bool armed = false;
    for (int i = std::max(from, 1); i + 2 < n; ++i) {
      const double v = velocity(i, heel_marker);
      if (slowing ? v > 2 * kEventSpeed : v < 0.5 * kEventSpeed) armed = true;
      const double next = velocity(i + 1, heel_marker);
      if (armed && (slowing ? v >= kEventSpeed && next < kEventSpeed : v <= kEventSpeed && next > kEventSpeed)) return i;
    }
    return -1;
  };
  const int hs = find(0, true, true);
  const int to = hs < 0 ? -1 : find(hs + 1, false, false);
  const int hs2 = to < 0 ? -1 : find(to + 1, true, true);
  if (hs < 0 || to < 0 || hs2 < 0) throw LoadError(path, "", "no complete stride (heel strike to heel strike) found");
  w.heel_strike = hs;
  w.toe_off = to;
  w.next_heel_strike = hs2;
  w.heel_strike_time = crossing(hs, true);
  w.toe_off_time = crossing(to, false);
  w.next_heel_strike_time = crossing(hs2, true);
  w.stride_time = w.next_heel_strike_time - w.heel_strike_time;
  // Stride length from the heel marker where it is planted, one frame after each strike.
  w.stride_length = (rows[static_cast<std::size_t>(hs2 + 1)].heel[0] - rows[static_cast<std::size_t>(hs + 1)].heel[0]) / 100.0;
  w.speed = w.stride_length / w.stride_time;
  w.stance_fraction = (w.toe_off_time - w.heel_strike_time) / w.stride_time;
  const double t0 = w.heel_strike_time, t1 = w.next_heel_strike_time;
  w.normalised[0] = resample(w.time, w.hip, t0, t1, 101);
  w.normalised[1] = resample(w.time, w.knee, t0, t1, 101);
  w.normalised[2] = resample(w.time, w.ankle, t0, t1, 101);
  return w;
}

std::vector<FukuchiTrial> load_fukuchi_table(const std::string& path) {
  const std::string text = read_text_file(path);
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  std::vector<FukuchiTrial> out;
  int row = 1;
  while (std::getline(in, line)) {
    ++row;
    if (line.empty()) continue;
    std::vector<std::string> f;
    std::stringstream ls(line);
    std::string cell;
    while (std::getline(ls, cell, ',')) f.push_back(cell);
    if (f.size() < 13) throw LoadError(path, "", "row " + std::to_string(row) + " has " + std::to_string(f.size()) + " columns; expected 16");
    FukuchiTrial t;
    try {
      t.subject = std::stoi(f[0]);
      t.older = f[1] == "Older" || f[1] == "1";
      t.sex = f[2].empty() ? 'F' : f[2][0];
      t.age = std::stod(f[3]);
      t.height = std::stod(f[4]);
      t.leg_length = std::stod(f[7]);
      t.speed_category = f[8];
      t.comfortable_speed = std::stod(f[9]);
      t.speed = std::stod(f[10]);
      t.step_length = std::stod(f[11]);
      t.cadence = std::stod(f[12]);
    } catch (const std::exception&) {
      throw LoadError(path, "", "row " + std::to_string(row) + " holds a value that is not a number");
    }
    out.push_back(t);
  }
  return out;
}

StrideLawFit fit_stride_law(const std::vector<FukuchiTrial>& trials) {
  // log(RLc) = log(a) + b log(RV), ordinary least squares.
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (const FukuchiTrial& t : trials) {
    const double rv = t.speed / t.leg_length, rlc = 2.0 * t.step_length / t.leg_length;
    const double x = std::log(rv), y = std::log(rlc);
    sx += x; sy += y; sxx += x * x; sxy += x * y;
    ++n;
  }
  StrideLawFit fit;
  fit.n = n;
  if (n < 2) return fit;
  fit.exponent = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  fit.coef = std::exp((sy - fit.exponent * sx) / n);
  double e2 = 0;
  for (const FukuchiTrial& t : trials) {
    const double rv = t.speed / t.leg_length, rlc = 2.0 * t.step_length / t.leg_length;
    const double r = (fit.coef * std::pow(rv, fit.exponent) - rlc) / rlc;
    e2 += r * r;
  }
  fit.rms_relative = std::sqrt(e2 / n);
  return fit;
}

}  // namespace agewalk
