#include "analysis/trial.h"

#include "engine/jobs.h"

#include <stdexcept>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace agewalk {

int angle_side(Angle a) {
  switch (a) {
    case Angle::HipFlexionR: case Angle::KneeFlexionR: case Angle::AnkleFlexionR:
    case Angle::ShoulderFlexionR: case Angle::ElbowFlexionR: return 0;
    case Angle::HipFlexionL: case Angle::KneeFlexionL: case Angle::AnkleFlexionL:
    case Angle::ShoulderFlexionL: case Angle::ElbowFlexionL: return 1;
    default: return -1;
  }
}

Trial record_trial(const ResolvedSubject& subject, const Pattern& pattern, const RecordOptions& o) {
  // The trial is what follows the warm-up: a session's step 1 is the first step recorded, and a walk along a
  // path starts its warm-up that far before the path's first point, so that the recorded walk starts on it.
  // A walk of a set duration (a clock's, a ramp's) is warmed up as a walk of a set number of strides is, so
  // that it is the same walk recorded for longer: its first strides are the ones `metrics` measures.
  const int warm = o.warmup_strides;
  WalkerOptions walk(o.seed);
  walk.path = subject.subject.path;
  for (StepOverride s : subject.subject.steps) {
    s.index += 2 * warm;
    walk.steps.push_back(s);
  }
  if (!walk.path.points().empty()) {
    walk.start_progress = o.path_start;
    if (warm > 0) {
      GaitSolution g;
      GaitSolveJob{&subject.body, &pattern, &subject.profile, subject.speed_at(0.0), &g}.run();
      walk.start_progress -= warm * g.stride_length;
    }
  }
  Walker w(subject.body, pattern, subject.profile, walk);
  Trial tr;
  tr.label = subject.subject.label;
  tr.rate = o.rate;
  const double dt = 1.0 / o.rate;
  const double v0 = subject.speed_at(0.0);
  w.step(0.0, v0);
  // Warm up (not recorded) so the trial starts in steady gait.
  int strikes = 0;
  double t = 0;
  while (strikes < warm && t < 120) {
    t += dt;
    w.step(dt, subject.speed_at(0.0));
    if (w.pose().events & kRightHeelStrike) ++strikes;
  }
  const double t_start = w.pose().time;
  strikes = 0;
  const std::size_t max_frames = static_cast<std::size_t>(o.rate * 3600);
  // Room for the whole trial at once: grown frame by frame, the per-frame arrays (joints, sites and
  // rotations, about 1.5 kB a frame) are copied again and again, into fresh pages each time, which cost
  // about half the time of recording.
  {
    const double f = w.pose().cycle_frequency;
    const double seconds = o.duration > 0 ? o.duration : (f > 0 ? (o.strides + 1.5) / f + 0.2 : 10.0);
    const auto frames = std::min(max_frames, static_cast<std::size_t>(seconds * 1.1 * o.rate) + 8);
    for (auto* v : {&tr.time, &tr.phase, &tr.speed}) v->reserve(frames);
    for (auto& a : tr.angle) a.reserve(frames);
    tr.com.reserve(frames);
    tr.joints.reserve(frames);
    tr.sites.reserve(frames);
    tr.local_rotation.reserve(frames);
    tr.engine_stance.reserve(frames);
  }
  double tail_end = -1;
  for (std::size_t f = 0; f < max_frames; ++f) {
    const double trial_time = w.pose().time - t_start;
    if (f > 0) w.step(dt, subject.speed_at(trial_time + dt));
    const Pose& p = w.pose();
    const int frame = static_cast<int>(tr.time.size());
    tr.time.push_back(p.time - t_start);
    tr.phase.push_back(p.phase);
    tr.speed.push_back(p.speed);
    auto& a = tr.angle;
    const auto& lr = p.local_rotation;
    a[index(Angle::HipFlexionR)].push_back(flexion_down(lr[index(Joint::RHip)]));
    a[index(Angle::HipFlexionL)].push_back(flexion_down(lr[index(Joint::LHip)]));
    a[index(Angle::KneeFlexionR)].push_back(-flexion_down(lr[index(Joint::RKnee)]));
    a[index(Angle::KneeFlexionL)].push_back(-flexion_down(lr[index(Joint::LKnee)]));
    a[index(Angle::AnkleFlexionR)].push_back(foot_angle(lr[index(Joint::RAnkle)]));
    a[index(Angle::AnkleFlexionL)].push_back(foot_angle(lr[index(Joint::LAnkle)]));
    a[index(Angle::PelvisTilt)].push_back(p.dof[0][index(Dof::PelvisTilt)]);
    // The 1990 pattern's list and torsions are negative when the right side is up or forward; the angles
    // are the right side's in the clinical convention (up +, forward +), as the charts and C3D name them.
    a[index(Angle::PelvisObliquity)].push_back(-p.dof[0][index(Dof::PelvisObliquity)]);
    a[index(Angle::PelvisRotation)].push_back(-p.dof[0][index(Dof::PelvisRotation)]);
    a[index(Angle::TrunkRotation)].push_back(-p.dof[0][index(Dof::TrunkRotation)]);
    a[index(Angle::TrunkFlexion)].push_back(p.dof[0][index(Dof::TrunkFlexion)]);
    a[index(Angle::ShoulderFlexionR)].push_back(p.dof[0][index(Dof::ShoulderFlexion)]);
    a[index(Angle::ShoulderFlexionL)].push_back(p.dof[1][index(Dof::ShoulderFlexion)]);
    a[index(Angle::ElbowFlexionR)].push_back(p.dof[0][index(Dof::ElbowFlexion)]);
    a[index(Angle::ElbowFlexionL)].push_back(p.dof[1][index(Dof::ElbowFlexion)]);
    tr.com.push_back(p.com);
    tr.heading.push_back(w.heading());
    tr.joints.push_back(p.joint_position);
    tr.sites.push_back(p.site_position);
    tr.local_rotation.push_back(p.local_rotation);
    tr.engine_stance.push_back(p.stance);
    const unsigned ev[4] = {kRightHeelStrike, kRightToeOff, kLeftHeelStrike, kLeftToeOff};
    for (int k = 0; k < 4; ++k)
      if (f > 0 && (p.events & ev[k]))
        tr.engine_events.push_back({k < 2 ? Side::Right : Side::Left, k % 2 == 0, frame, tr.time.back()});
    if (f > 0 && (p.events & kRightHeelStrike)) ++strikes;
    // A walk of a set duration ends there (the clock a session shows); a walk of strides goes on 0.1 s after
    // its last heel strike, so that the event detector can confirm it.
    if (o.duration > 0 && tr.time.back() >= o.duration - 1e-9) break;
    if (o.duration <= 0 && strikes > o.strides) {
      if (tail_end < 0) tail_end = tr.time.back() + 0.1;
      if (tr.time.back() >= tail_end - 1e-9) break;
    }
  }
  tr.events = detect_events(tr);
  return tr;
}

std::vector<GaitEventRecord> detect_events(const Trial& tr) {
  std::vector<GaitEventRecord> out;
  const std::size_t heel[2] = {index(Site::RHeel), index(Site::LHeel)};
  const std::size_t toe[2] = {index(Site::RToe), index(Site::LToe)};
  const std::size_t ball[2] = {index(Site::RBall), index(Site::LBall)};
  // The heel point stands a few millimetres off the floor while the foot rolls on its heel to flat.
  constexpr double kPlantedHeight = 0.010;
  const double dt = 1.0 / tr.rate;
  // A change of state counts once it has held for 40 ms, so that a foot slowing through the threshold as
  // it lands does not flicker; the event's frame is the first of the new state.
  const std::size_t hold = std::max<std::size_t>(2, static_cast<std::size_t>(std::lround(0.04 * tr.rate)));
  constexpr double kStillSpeed = 0.2;   // m/s
  constexpr double kDescending = 0.05;  // m/s downwards
  const double none = std::numeric_limits<double>::infinity();
  for (int s = 0; s < 2; ++s) {
    // Per frame, the slowest of the foot's marked points within the height: planted while it is still,
    // in any direction (rolling on to the toes, the ball rises while the toe tip stays put), and not coming
    // down (a heel still coming down, however slowly, has not landed). Still coming into the frame or going
    // out of it: the frame a foot lands on is still after it, the frame it leaves from before it.
    std::vector<double> slowest(tr.frames(), none);
    std::vector<std::size_t> slowest_point(tr.frames(), heel[s]);
    auto speed = [&](const glm::dvec3& from, const glm::dvec3& to) {
      return (to.y - from.y) / dt < -kDescending ? none : glm::length(to - from) / dt;
    };
    for (std::size_t f = 0; f + 1 < tr.frames(); ++f) {
      for (std::size_t k : {heel[s], ball[s], toe[s]}) {
        const glm::dvec3& at = tr.sites[f][k];
        if (at.y >= kPlantedHeight) continue;
        const double out_of = speed(at, tr.sites[f + 1][k]);
        const double into = f > 0 ? speed(tr.sites[f - 1][k], at) : out_of;
        if (std::min(into, out_of) < slowest[f]) slowest[f] = std::min(into, out_of), slowest_point[f] = k;
      }
    }
    // A landing point's speed over frame interval i (from frame i to i + 1), whichever way it moves.
    auto travel = [&](std::size_t i, std::size_t k) { return glm::length(tr.sites[i + 1][k] - tr.sites[i][k]) / dt; };
    // When a foot lands: the point that is still comes to rest within the last interval it moves in (the
    // one before the slowest it then makes, within two frames); it moved until then at about the speed it
    // had over the interval before (a little faster where it was speeding up), so the share of the interval
    // it moved is the ratio of the speeds. The speed threshold alone dates a landing up to a frame early (a
    // heel let down slowly is under it before it touches) or late.
    auto landed_at = [&](std::size_t f) -> double {
      const std::size_t k = slowest_point[f];
      if (f < 2 || f + 3 >= tr.frames()) return -1.0;
      std::size_t rest = f;
      for (std::size_t r = f + 1; r <= f + 2; ++r)
        if (travel(r, k) < travel(rest, k) - 1e-3) rest = r;  // 1 mm/s: the earliest of equals
      const std::size_t j = rest - 1;
      const double before = travel(j - 1, k), within = travel(j, k);
      if (before < kStillSpeed || travel(rest, k) >= kStillSpeed) return -1.0;
      const double speed = within > before ? within + 0.5 * (within - before) : before;
      return tr.time[j] + (within / speed) * (tr.time[j + 1] - tr.time[j]);
    };
    if (tr.frames() > 1) slowest[tr.frames() - 1] = slowest[tr.frames() - 2];
    auto still = [&](std::size_t f) { return slowest[f] < kStillSpeed; };
    bool planted = tr.frames() > 0 && still(0);
    for (std::size_t f = 1; f + hold <= tr.frames(); ++f) {
      if (still(f) == planted) continue;
      bool held = true;
      for (std::size_t k = f; k < f + hold; ++k) held = held && (still(k) != planted);
      if (!held) continue;
      planted = !planted;
      // Dated between frames where the speed crosses the threshold (linearly), as a gait lab dates events
      // between its frames; half-way where on one side no point was within the height and still or rising.
      const double a = slowest[f - 1], b = slowest[f];
      const double frac = a == none || b == none ? 0.5 : std::clamp((a - kStillSpeed) / (a - b), 0.0, 1.0);
      double when = tr.time[f - 1] + frac * (tr.time[f] - tr.time[f - 1]);
      std::size_t first = f;  // the first frame of the new state, the one at or after the event
      if (planted) {
        const double landed = landed_at(f);
        if (landed > tr.time[f - 1] && landed <= tr.time[std::min(f + 1, tr.frames() - 1)]) {
          when = landed;
          if (landed > tr.time[f]) ++first;
        }
      }
      out.push_back({static_cast<Side>(s), planted, static_cast<int>(first), when});
    }
  }
  std::sort(out.begin(), out.end(), [](const GaitEventRecord& a, const GaitEventRecord& b) { return a.frame < b.frame; });
  return out;
}

FrameSpan right_stride(const Trial& t, int k, const std::string& what) {
  std::vector<std::size_t> hs;
  for (const GaitEventRecord& e : t.events)
    if (e.side == Side::Right && e.heel_strike) hs.push_back(static_cast<std::size_t>(e.frame));
  if (hs.size() < 2) throw std::invalid_argument(what + ": subject '" + t.label + "' has no complete stride");
  const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(std::max(k, 0)), hs.size() - 2);
  return {hs[i], hs[i + 1]};
}

}  // namespace agewalk
