#include "analysis/spatiotemporal.h"

#include "analysis/trial.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace agewalk {

SpatioTemporal measure_spatiotemporal(Walker& w, double speed, int strides, double rate_hz, int warmup) {
  const double dt = 1.0 / rate_hz;
  struct Strike { double t; glm::dvec3 heel; };
  std::vector<Strike> right_hs, all_hs;  // all_hs: both feet's heel strikes in time order, for the steps
  std::vector<int> all_side;             // the foot of each
  std::array<std::vector<double>, 2> hs_times, to_times;
  // Slip: while the heel (or the toe tip) is on the ground it must not move.
  const Site points[2][2] = {{Site::RHeel, Site::RToe}, {Site::LHeel, Site::LToe}};
  std::array<std::array<bool, 2>, 2> down{};
  std::array<std::array<glm::dvec3, 2>, 2> down_at{};
  double slip = 0;

  int right_strikes = 0;
  const double max_time = 600.0;
  w.step(0.0, speed);
  while (right_strikes < warmup + strides + 1 && w.pose().time < max_time) {
    w.step(dt, speed);
    const Pose& p = w.pose();
    for (int s = 0; s < 2; ++s) {
      for (int k = 0; k < 2; ++k) {
        const glm::dvec3 x = p.site(points[s][k]);
        const bool on = p.stance[s] && x.y < 0.002;
        if (on && !down[s][k]) down_at[s][k] = x;
        if (on) slip = std::max(slip, std::hypot(x.x - down_at[s][k].x, x.z - down_at[s][k].z));
        down[s][k] = on;
      }
      const unsigned hs = s == 0 ? kRightHeelStrike : kLeftHeelStrike;
      const unsigned to = s == 0 ? kRightToeOff : kLeftToeOff;
      if (p.events & hs) {
        if (s == 0) {
          ++right_strikes;
          if (right_strikes > warmup) right_hs.push_back({p.time, p.site(Site::RHeel)});
        }
        if (right_strikes > warmup) {
          hs_times[s].push_back(p.time);
          all_hs.push_back({p.time, p.site(s == 0 ? Site::RHeel : Site::LHeel)});
          all_side.push_back(s);
        }
      }
      if ((p.events & to) && right_strikes > warmup) to_times[s].push_back(p.time);
    }
  }

  SpatioTemporal m;
  m.foot_slip_m = slip;
  if (right_hs.size() < 2) return m;
  const std::size_t n = right_hs.size() - 1;
  m.strides = static_cast<int>(n);
  const double time = right_hs.back().t - right_hs.front().t;
  const glm::dvec3 d = right_hs.back().heel - right_hs.front().heel;
  const double dist = std::sqrt(d.x * d.x + d.z * d.z);
  m.stride_time_s = time / static_cast<double>(n);
  m.stride_length_m = dist / static_cast<double>(n);
  // Steps: from each heel strike to the next of the other foot, along the direction of progression, between
  // the first and the last right heel strike (whole strides), by the foot they end on.
  {
    const glm::dvec3 ahead = dist > 0 ? glm::dvec3(d.x / dist, 0, d.z / dist) : glm::dvec3(1, 0, 0);
    double sum[2] = {0, 0};
    int count[2] = {0, 0};
    for (std::size_t k = 1; k < all_hs.size(); ++k) {  // in time order, as they happened
      if (all_hs[k - 1].t < right_hs.front().t - 1e-9 || all_hs[k].t > right_hs.back().t + 1e-9) continue;
      const int side = all_side[k];
      if (side == all_side[k - 1]) continue;
      sum[side] += glm::dot(all_hs[k].heel - all_hs[k - 1].heel, ahead);
      ++count[side];
    }
    if (count[0] > 0) m.step_length_right_m = sum[0] / count[0];
    if (count[1] > 0) m.step_length_left_m = sum[1] / count[1];
    m.step_length_m = count[0] + count[1] > 0 ? (sum[0] + sum[1]) / (count[0] + count[1]) : 0.0;
  }
  m.speed_mps = dist / time;
  m.cadence_spm = 120.0 / m.stride_time_s;

  // Stance: from each heel strike to the next toe off of the same foot.
  double stance_sum = 0;
  int stance_n = 0;
  for (int s = 0; s < 2; ++s) {
    for (double hs : hs_times[s]) {
      auto it = std::upper_bound(to_times[s].begin(), to_times[s].end(), hs);
      if (it == to_times[s].end()) continue;
      stance_sum += *it - hs;
      ++stance_n;
    }
  }
  if (stance_n > 0) {
    const double stance_time = stance_sum / stance_n;
    m.stance_pct = 100.0 * stance_time / m.stride_time_s;
    // Double support from the events of both feet: from each heel strike to the other foot's next toe off.
    double ds_sum = 0;
    int ds_n = 0;
    for (int s = 0; s < 2; ++s) {
      const auto& other_off = to_times[1 - s];
      for (double hs : hs_times[s]) {
        auto it = std::upper_bound(other_off.begin(), other_off.end(), hs);
        if (it == other_off.end()) continue;
        ds_sum += *it - hs;
        ++ds_n;
      }
    }
    // Two double-support periods per cycle.
    if (ds_n > 0) m.double_support_pct = 100.0 * 2.0 * (ds_sum / ds_n) / m.stride_time_s;
  }
  return m;
}

PatternFidelity measure_pattern_fidelity(Walker& w, double speed, double seconds, double warmup) {
  const double dt = 0.01;
  w.step(0.0, speed);
  for (double t = 0; t < warmup; t += dt) w.step(dt, speed);
  double se[3] = {0, 0, 0};
  int n = 0;
  const Joint hips[2] = {Joint::RHip, Joint::LHip}, knees[2] = {Joint::RKnee, Joint::LKnee};
  const Joint ankles[2] = {Joint::RAnkle, Joint::LAnkle};
  for (double t = 0; t < seconds; t += dt) {
    w.step(dt, speed);
    const Pose& p = w.pose();
    for (int s = 0; s < 2; ++s) {
      const double dh = flexion_down(p.local_rotation[index(hips[s])]) - p.asked[s][0];
      const double dk = -flexion_down(p.local_rotation[index(knees[s])]) - p.asked[s][1];
      const double da = foot_angle(p.local_rotation[index(ankles[s])]) - p.asked[s][2];
      se[0] += dh * dh, se[1] += dk * dk, se[2] += da * da;
      ++n;
    }
  }
  PatternFidelity f;
  if (n == 0) return f;
  f.hip_rms_deg = std::sqrt(se[0] / n);
  f.knee_rms_deg = std::sqrt(se[1] / n);
  f.ankle_rms_deg = std::sqrt(se[2] / n);
  return f;
}

}  // namespace agewalk
