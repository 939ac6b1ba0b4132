#include "engine/walk_cycle.h"

#include "engine/joint_angles.h"
#include "engine/subject.h"
#include "engine/walker.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace agewalk {

namespace {

void record(const Pose& P, double origin_x, float* row) {
  std::size_t k = 0;
  auto put = [&](const glm::dvec3& p) {
    row[k++] = static_cast<float>(p.x - origin_x);
    row[k++] = static_cast<float>(p.y);
    row[k++] = static_cast<float>(p.z);
  };
  for (const glm::dvec3& p : P.joint_position) put(p);
  for (const glm::dvec3& p : P.site_position) put(p);
  put(P.com);
  const auto& lr = P.local_rotation;
  for (const auto& leg : {std::array<Joint, 3>{Joint::RHip, Joint::RKnee, Joint::RAnkle},
                          std::array<Joint, 3>{Joint::LHip, Joint::LKnee, Joint::LAnkle}}) {
    row[k++] = static_cast<float>(flexion_down(lr[index(leg[0])]));
    row[k++] = static_cast<float>(-flexion_down(lr[index(leg[1])]));
    row[k++] = static_cast<float>(foot_angle(lr[index(leg[2])]));
  }
}

}  // namespace

WalkCycle WalkCycle::bake(const Body& body, const Pattern& pattern, const Profile& profile, double speed, int samples) {
  if (!(speed >= SubjectLimits::kSpeedMin && speed <= SubjectLimits::kSpeedMax)) {
    char b[160];
    std::snprintf(b, sizeof b, "a baked walk's speed is %g-%g m/s, got %g", SubjectLimits::kSpeedMin,
                  SubjectLimits::kSpeedMax, speed);
    throw std::invalid_argument(b);
  }
  if (samples < 256 || samples > 65536) throw std::invalid_argument("a baked walk has 256-65536 samples per cycle");
  // The mean stride: no stride-to-stride variability.
  std::vector<ProfileKey> keys = profile.keys();
  for (ProfileKey& k : keys) k.values.stride_time_cv = 0;
  Profile steady = profile;
  steady.set_keys(keys);
  Walker w(body, pattern, steady);
  w.step(0.0, speed);
  const double f = w.pose().cycle_frequency;
  // Warm up until the stride trim has settled: at least six cycles, and two without the gait re-solved.
  std::size_t solves = w.gait_solves();
  int quiet = 0;
  for (int cycle = 0; cycle < 80 && (cycle < 6 || quiet < 2); ++cycle) {
    for (int i = 0; i < 100; ++i) w.step(0.01 / f, speed);
    quiet = w.gait_solves() == solves ? quiet + 1 : 0;
    solves = w.gait_solves();
  }
  // To a phase, a hair past a gait event (the walker splits its step there and handles the event).
  auto go_to = [&](double target) {
    double d = target - w.pose().phase;
    if (d < -0.5) d += 1.0;  // across the wrap
    for (; d > 0.01; d -= 0.01) w.step(0.01 / f, speed);
    if (d > 0) w.step((d + 1e-9) / f, speed);
  };
  go_to(1.0);
  const double origin_x = w.pose().root_position.x;
  WalkCycle c;
  c.frequency_ = f;
  const double rds = w.pose().stance_fraction;
  c.bounds_ = {0.0, rds - 0.5, 0.5, rds, 1.0};
  std::vector<float> fine, first_row(kFloats);
  record(w.pose(), origin_x, first_row.data());
  std::vector<double> fine_phase;
  for (std::size_t i = 0; i < 4; ++i) {
    // This gait phase, finely: its first row is the previous one's last.
    const double b0 = c.bounds_[i], b1 = c.bounds_[i + 1];
    const std::size_t n = static_cast<std::size_t>(std::max(16.0, std::round(samples * (b1 - b0)))) + 1;
    fine.assign(first_row.begin(), first_row.end());
    fine_phase.assign(1, b0);
    for (std::size_t j = 1; j < n; ++j) {
      const double phase = b0 + (b1 - b0) * static_cast<double>(j) / static_cast<double>(n - 1);
      if (j + 1 == n) go_to(b1);
      else w.step((phase - w.pose().phase) / f, speed);
      fine.resize(fine.size() + kFloats);
      record(w.pose(), origin_x, &fine[fine.size() - kFloats]);
      fine_phase.push_back(phase);
    }
    std::copy_n(&fine[(n - 1) * kFloats], kFloats, first_row.begin());
    // Thinned: from each kept row, the farthest row such that interpolating between the two stays within
    // the tolerance at every fine row between them (found by doubling, then bisection).
    auto fits = [&](std::size_t a, std::size_t b) {
      for (std::size_t k = a + 1; k < b; ++k) {
        const double t = (fine_phase[k] - fine_phase[a]) / (fine_phase[b] - fine_phase[a]);
        const float* ra = &fine[a * kFloats];
        const float* rb = &fine[b * kFloats];
        const float* rk = &fine[k * kFloats];
        for (std::size_t q = 0; q < kFloats; ++q) {
          const double tol = q < 3 * kPoints ? 2e-5 : 2e-3;
          if (std::fabs(ra[q] + t * (rb[q] - ra[q]) - rk[q]) > tol) return false;
        }
      }
      return true;
    };
    c.first_[i] = c.phase_.size();
    std::size_t a = 0;
    auto keep = [&](std::size_t k) {
      c.data_.insert(c.data_.end(), &fine[k * kFloats], &fine[k * kFloats] + kFloats);
      c.phase_.push_back(fine_phase[k]);
    };
    keep(0);
    while (a + 1 < n) {
      std::size_t good = a + 1, step = 1;
      while (good + step < n && fits(a, good + step)) good += step, step *= 2;
      std::size_t bad = std::min(good + step, n);
      while (bad - good > 1) {
        const std::size_t mid = (good + bad) / 2;
        (fits(a, mid) ? good : bad) = mid;
      }
      keep(good);
      a = good;
    }
    c.count_[i] = c.phase_.size() - c.first_[i];
  }
  // The last row is the next stride's first: the root has moved on by one stride.
  c.stride_ = w.pose().root_position.x - origin_x;
  return c;
}

void WalkCycle::locate(double phase, std::size_t& row, float& weight) const {
  const std::size_t i = phase < bounds_[2] ? (phase < bounds_[1] ? 0 : 1) : (phase < bounds_[3] ? 2 : 3);
  // The last row of this gait phase at or before the phase (not its last row).
  const double* begin = phase_.data() + first_[i];
  const double* end = begin + count_[i] - 1;
  const double* at = std::upper_bound(begin, end, phase);
  const std::size_t j = at == begin ? 0 : static_cast<std::size_t>(at - begin) - 1;
  row = first_[i] + j;
  const double p0 = phase_[row], p1 = phase_[row + 1];
  weight = static_cast<float>(std::clamp((phase - p0) / (p1 - p0), 0.0, 1.0));
}

void WalkCycle::sample(double phase, float* out) const {
  std::size_t row;
  float t;
  locate(phase, row, t);
  const float* a = &data_[row * kFloats];
  const float* b = a + kFloats;
  for (std::size_t k = 0; k < kFloats; ++k) out[k] = a[k] + t * (b[k] - a[k]);
}

std::size_t CrowdBatch::add(const WalkCycle& cycle, double phase, double x, double z) {
  cycle_.push_back(&cycle);
  phase_.push_back(phase - std::floor(phase));
  rate_.push_back(cycle.frequency());
  x_.push_back(x);
  z_.push_back(z);
  stride_.push_back(cycle.stride());
  cycles_.push_back(0);
  return phase_.size() - 1;
}

void CrowdBatch::step(double dt) {
  const std::size_t n = phase_.size();
  double* phase = phase_.data();
  const double* rate = rate_.data();
  std::int64_t* cycles = cycles_.data();
  for (std::size_t i = 0; i < n; ++i) {
    const double p = phase[i] + rate[i] * dt;
    const double whole = std::floor(p);
    phase[i] = p - whole;
    cycles[i] += static_cast<std::int64_t>(whole);
  }
}

void CrowdBatch::pose(std::size_t begin, std::size_t end, float* out) const {
  constexpr std::size_t F = WalkCycle::kFloats;
  for (std::size_t i = begin; i < end; ++i, out += F) {
    std::size_t row;
    float t;
    cycle_[i]->locate(phase_[i], row, t);
    const float* a = &cycle_[i]->data_[row * F];
    const float* b = a + F;
    // Two rows blended, then the walker's place added to the points (x and z; the angles stay).
    for (std::size_t k = 0; k < F; ++k) out[k] = a[k] + t * (b[k] - a[k]);
    const float ox = static_cast<float>(x_[i] + static_cast<double>(cycles_[i]) * stride_[i]), oz = static_cast<float>(z_[i]);
    for (std::size_t p = 0; p < WalkCycle::kPoints; ++p) out[3 * p] += ox, out[3 * p + 2] += oz;
  }
}

void CrowdBatch::pose_of(std::size_t i, double* out) const {
  std::size_t row;
  float t;
  cycle_[i]->locate(phase_[i], row, t);
  const float* a = &cycle_[i]->data_[row * WalkCycle::kFloats];
  const float* b = a + WalkCycle::kFloats;
  const double ox = x_[i] + static_cast<double>(cycles_[i]) * stride_[i];
  for (std::size_t p = 0; p < WalkCycle::kPoints; ++p)
    for (std::size_t c = 0; c < 3; ++c) {
      const std::size_t k = 3 * p + c;
      const double v = static_cast<double>(a[k]) + static_cast<double>(t) * (static_cast<double>(b[k]) - a[k]);
      out[k] = v + (c == 0 ? ox : c == 2 ? z_[i] : 0.0);
    }
}

}  // namespace agewalk
