// The foot lock (see foot_lock.h): the stance foot rolling on its rockers without sliding, the root carried
// by the stance legs, the leg IK that keeps each planted foot on its footprint, and the swing leg that clears
// the floor and lands.
#include "engine/foot_lock.h"

#include "engine/jobs.h"
#include "engine/walker.h"
#include "engine/walker_internal.h"

#include <algorithm>
#include <cmath>

namespace agewalk {

using namespace walker_detail;

namespace {

// One frame of the foot lock: the job's inputs and state under the names the walker gave them.
class FootLockRun {
 public:
  explicit FootLockRun(const FootLockJob& j)
      : body_(*j.body), path_(*j.path), pose_(*j.pose), lock_(j.state->feet), legs_height_(j.state->legs_height),
        exit_offset_(j.state->exit_offset), exit_lead_(j.state->exit_lead), pattern_foot_(j.pattern->foot),
        pattern_hip_(j.pattern->hip), pattern_knee_(j.pattern->knee), pattern_ankle_rot_(j.pattern->ankle),
        pattern_leg_(j.pattern->leg), pattern_vertical_(j.pattern->vertical), s_(*j.progress), heading_(*j.heading),
        last_dt_(j.dt), landing_now_{j.landing_height} {}

  void forward_kinematics(const std::array<bool, 2>& struck, const std::array<bool, 2>& lifted);
  void plant_feet();

 private:
  struct Landing {
    double height;
  };
  void stance_foot(int side);
  void reach(int side);
  void swing_leg(int side, double tau);
  void land(int side);
  // max_length > 0: the hip-to-ankle distance the leg reaches at most (else kReach of its length).
  // twist (rad): the leg turned about its hip-to-ankle line, so that a stance leg's knee follows its foot
  // when the body has turned since it landed.
  // keep_length > 0: the soft reach shortens the leg no further than this (the pattern's own length).
  void solve_leg(int side, const glm::dvec3& ankle, const glm::dquat& foot, double softness, double max_length = 0,
                 double twist = 0, double keep_length = 0);
  void leg_chain(int side);
  void plant(int side, const glm::dvec3& ankle, const glm::dquat& foot);
  void place_stance_foot(int side, double pitch, double toe_roll = 0);
  glm::dvec2 ankle_over_floor(double pitch) const { return agewalk::ankle_over_floor(body_, pitch); }
  glm::dvec2 toe_roll_lift(double toe_roll) const;
  glm::dvec3 stance_ankle(const FootLock& lock, double pitch, double toe_roll = 0) const;
  static double ankle_range(double pattern_pitch);
  static double toe_roll_range(double pattern_pitch);
  double foot_lowest(const glm::dvec3& ankle, const glm::dquat& foot, double toe_bend) const {
    return agewalk::foot_lowest(body_, ankle, foot, toe_bend);
  }
  double landing_leg_length() const { return agewalk::landing_leg_length(body_); }
  void compute_sites();
  glm::dvec3 forward_dir() const { return {std::cos(heading_), 0.0, -std::sin(heading_)}; }

  const Body& body_;
  const WalkPath& path_;
  Pose& pose_;
  std::array<FootLock, 2>& lock_;
  double& legs_height_;
  double& exit_offset_;
  int& exit_lead_;
  const std::array<glm::dquat, 2>& pattern_foot_;
  const std::array<glm::dquat, 2>& pattern_hip_;
  const std::array<glm::dquat, 2>& pattern_knee_;
  const std::array<glm::dquat, 2>& pattern_ankle_rot_;
  const std::array<double, 2>& pattern_leg_;
  const double pattern_vertical_;
  double& s_;
  double& heading_;
  const double last_dt_;
  const Landing landing_now_;
};

}  // namespace

// The foot's contact with the floor (sagittal, in the frame of its heading: x forward, y up), after the
// rockers of stance: the heel rolls on an arc centred at the ankle with the ankle's height as radius, the
// heel point (kHeelArc behind straight down) being its end, so that the ankle stays at the same height
// from heel strike to foot flat (as Winter's ankle marker does) instead of rising with the pitch; a foot
// pitched further up than the arc pivots on its heel point. With the heel lifted, the foot turns about the
// midtarsal joint, which stays put while the toes stay flat on the floor. Where the ankle is
// relative to the point of the floor under it at foot flat, for a pitch (deg, toe up +): path-independent,
// so that rolling forth and back is consistent and nothing slips.
glm::dvec2 ankle_over_floor(const Body& body_, double pitch) {
  const BodyDimensions& d = body_.dims();
  const double r = d.ankle_height, arc = kHeelArc * kDeg, p = pitch * kDeg;
  if (p >= 0 && p < arc) return {-r * p, r};
  double sp, cp;
  sincos_fast(p, sp, cp);
  if (p >= arc) {
    // Pivot on the heel point, which lies at (-r arc, 0) from the flat-foot reference.
    double sa, ca;
    sincos_fast(arc, sa, ca);
    const double hx = r * sa, hy = r * ca;  // heel point -> ankle, foot frame
    return {-r * arc + hx * cp - hy * sp, hx * sp + hy * cp};
  }
  const glm::dvec3 m = body_.offset(Joint::RMidtarsal);  // midtarsal joint in the ankle frame
  const double rho = r + m.y;                              // its height over the sole
  return {m.x - (m.x * cp - m.y * sp), rho - (m.x * sp + m.y * cp)};
}

// The toe rocker: how far the midtarsal joint (and with it the whole foot) moves, forward and up, when the
// toes pitch down from flat by `toe_roll` deg about their tip, which stays where it is on the floor (the
// ball lifts). People roll on to the tips of their toes in pre-swing (Perry's fourth rocker).
glm::dvec2 FootLockRun::toe_roll_lift(double toe_roll) const {
  if (toe_roll <= 0) return {0.0, 0.0};
  const glm::dvec3 t = body_.site_offset(Site::RToe);  // the tip, from the midtarsal joint: forward, down
  double s, c;
  sincos_fast(toe_roll * kDeg, s, c);
  // The midtarsal joint relative to the tip, before (-t) and after the toes pitch down (turn clockwise,
  // seen from the walker's right) by the roll.
  const glm::dvec2 before(-t.x, -t.y), after(-(t.x * c + t.y * s), t.x * s - t.y * c);
  return after - before;
}

// Where a planted foot's ankle is at a pitch and toe roll: over its floor reference, along its heading.
glm::dvec3 FootLockRun::stance_ankle(const FootLock& L, double pitch, double toe_roll) const {
  const glm::dvec2 a = ankle_over_floor(pitch) + toe_roll_lift(toe_roll);
  return L.pivot + a.x * L.heading + glm::dvec3(0, a.y, 0);
}

// The lowest point of a foot (m, world height) with the ankle at `ankle`, oriented `foot`, its toes bent by
// `toe_bend` deg at the midtarsal joint: the heel arc, the heel point, the ball and the toe tip.
double foot_lowest(const Body& body_, const glm::dvec3& ankle, const glm::dquat& foot, double toe_bend) {
  const double r = body_.dims().ankle_height;
  const double p = pitch_of(foot);
  const double arc_bottom = ankle.y - r * std::cos((p - std::clamp(p, 0.0, kHeelArc)) * kDeg);
  const double heel = ankle.y + (foot * body_.site_offset(Site::RHeel)).y;
  const glm::dvec3 mid = body_.offset(Joint::RMidtarsal);
  const glm::dquat toes = rot_z(toe_bend);
  const double ball = ankle.y + (foot * (mid + toes * body_.site_offset(Site::RBall))).y;
  const double toe = ankle.y + (foot * (mid + toes * body_.site_offset(Site::RToe))).y;
  return std::min({arc_bottom, heel, ball, toe});
}

// Stance: where the ankle must be this frame for the foot to roll without slipping. The foot pitch follows
// the pattern, but while the heel is down it never pitches the toes into the floor, and once the pattern
// lifts the heel it never comes down again in this stance.
void FootLockRun::stance_foot(int s) {
  FootLock& L = lock_[s];
  if (L.solved) return;
  L.solved = true;
  const double pattern_pitch = pitch_of(pattern_foot_[s]);
  if (!L.ball && pattern_pitch < 0) L.ball = true;
  place_stance_foot(s, L.ball ? std::min(pattern_pitch, 0.0) : std::max(pattern_pitch, 0.0));
}

void FootLockRun::place_stance_foot(int s, double pitch, double toe_roll) {
  FootLock& L = lock_[s];
  L.pitch = pitch;
  L.toe_roll = L.ball ? toe_roll : 0.0;
  L.foot = L.landing * rot_z(pitch - L.landing_pitch);
  L.ankle = stance_ankle(L, pitch, L.toe_roll);
  L.toe_bend = L.ball ? -pitch - L.toe_roll : 0.0;
}

// How far the stance ankle may depart from the pattern's pitch to fit the leg: nothing while the heel is
// down, growing to kStanceAnkleRange as the pattern lifts it (so that nothing jumps when it does). A foot pitched nearly upright (some patterns raise the heel that far before toe off) is given none either:
// raising its heel further barely brings the ankle nearer the hip, so the knee takes it.
double FootLockRun::ankle_range(double pattern_pitch) {
  return kStanceAnkleRange * smoothstep(0.0, 10.0, -pattern_pitch) * (1.0 - smoothstep(55.0, 70.0, -pattern_pitch));
}

// How far the toes may roll about their tip: nothing until the heel is well up, then up to kToeRollMax.
double FootLockRun::toe_roll_range(double pattern_pitch) {
  return kToeRollMax * smoothstep(kToeRollFrom, kToeRollFull, -pattern_pitch);
}

namespace {

// Bracketed (Illinois) regula falsi for a root of f between x0 and x1, where f(x0) = f0 and f(x1) = f1 have
// opposite signs: on the smooth, monotone distances of the foot lock a few steps reach a micro-degree where
// bisection needs twenty. Returns `start` if the bracket is already that narrow.
template <class F>
double illinois(F f, double x0, double x1, double f0, double f1, double start) {
  double x = start;
  int side = 0;
  for (int i = 0; i < 24 && x1 - x0 > 1e-6; ++i) {
    x = (x0 * f1 - x1 * f0) / (f1 - f0);
    const double fx = f(x);
    if (std::fabs(fx) < 1e-12) break;
    if ((fx > 0) == (f1 > 0)) {
      x1 = x, f1 = fx;
      if (side == -1) f0 *= 0.5;
      side = -1;
    } else {
      x0 = x, f0 = fx;
      if (side == 1) f1 *= 0.5;
      side = 1;
    }
  }
  return x;
}

}  // namespace

// Fits the stance leg to the root the carry chose. Out of reach, the heel rises further; on the forefoot,
// the heel rises or comes down (never below flat) until the hip-to-ankle distance is the pattern's, so
// that the knee keeps the pattern's flexion and the ankle, which moves the hip least for a degree, takes
// what the two legs of double support disagree on. On the heel the knee takes it (solve_leg).
void FootLockRun::reach(int s) {
  FootLock& L = lock_[s];
  const glm::dvec3 hip = pose_.joint_position[kHip[s]];
  const double lmax = kReach * (body_.dims().thigh + body_.dims().shank);
  auto dist2 = [&](const glm::dvec3& a) { return glm::dot(a - hip, a - hip); };
  const bool too_far = dist2(L.ankle) > lmax * lmax;
  double roll = 0;  // the toe roll, on the forefoot (below)
  auto ankle_at = [&](double p) { return stance_ankle(L, p, roll); };
  if (!L.ball) {
    if (!too_far) return;
    // On the heel and out of reach: the foot rolls forward towards flat, and on to its forefoot if that is
    // not enough (the ankle's place is continuous across flat).
    double reachable = kMaxHeelRise, unreachable = L.pitch;
    // Rolling forward helps only once the hip is ahead of the ankle (it then brings the ankle nearer);
    // early in stance the leg is stretched instead.
    if (dist2(ankle_at(reachable)) > lmax * lmax || dist2(ankle_at(0.0)) >= dist2(L.ankle)) {
      L.ankle = hip + (L.ankle - hip) * (lmax / glm::length(L.ankle - hip));
      return;
    }
    for (int i = 0; i < 24; ++i) {
      const double mid = 0.5 * (reachable + unreachable);
      (dist2(ankle_at(mid)) > lmax * lmax ? unreachable : reachable) = mid;
    }
    if (reachable < 0) L.ball = true;
    place_stance_foot(s, reachable);
    return;
  }
  const double target = std::min(pattern_leg_[s], lmax);
  // The distance falls as the heel rises (the ankle comes up and forward, towards the hip). A leg too short
  // at the pattern's pitch rolls on to the tips of its toes first, when the heel is high enough for it (no
  // joint angle changes); then the ankle takes up to kStanceAnkleRange degrees; the knee what is left,
  // unless the leg is out of reach.
  const double pattern_pitch = std::min(pitch_of(pattern_foot_[s]), 0.0);
  const double range = ankle_range(pattern_pitch);
  const double roll_max = toe_roll_range(pattern_pitch);
  if (roll_max > 0 && dist2(ankle_at(pattern_pitch)) > target * target) {
    auto rolled = [&](double r) { return stance_ankle(L, pattern_pitch, r); };
    const double t2 = target * target;
    double fb = dist2(rolled(roll_max)) - t2;
    if (fb <= 0) {  // out of reach without the roll, within with all of it
      const double r = illinois([&](double x) { return dist2(rolled(x)) - t2; }, 0.0, roll_max,
                                dist2(ankle_at(pattern_pitch)) - t2, fb, roll_max);
      place_stance_foot(s, pattern_pitch, r);
      return;
    }
    roll = roll_max;
  }
  auto place = [&](double p) { place_stance_foot(s, p, roll); };
  double lo = std::max(pattern_pitch - range, kMaxHeelRise);
  double hi = std::max(std::min(pattern_pitch + range, 0.0), lo);
  if (dist2(ankle_at(hi)) <= target * target) {
    place(hi);
    return;
  }
  if (dist2(ankle_at(lo)) > target * target) {
    // Out of reach at that: the heel rises as far as it must for the leg to reach.
    if (dist2(ankle_at(lo)) <= lmax * lmax) {
      place(lo);
      return;
    }
    double far = std::min(lo, kMaxHeelRise);
    if (dist2(ankle_at(far)) > lmax * lmax) {
      place(far);
      L.ankle = hip + (L.ankle - hip) * (lmax / glm::length(L.ankle - hip));
      return;
    }
    hi = lo;
    lo = far;
    for (int i = 0; i < 30; ++i) {
      const double mid = 0.5 * (lo + hi);
      (dist2(ankle_at(mid)) > lmax * lmax ? hi : lo) = mid;
    }
    place(lo);
    return;
  }
  // The distance is smooth and monotone in the pitch: within reach at lo, out of it at hi.
  const double t2 = target * target;
  auto f = [&](double x) { return dist2(ankle_at(x)) - t2; };
  place(illinois(f, lo, hi, f(lo), f(hi), lo));
}

// Re-runs one leg's chain (hip, knee, ankle, midtarsal) after its local rotations changed.
void FootLockRun::leg_chain(int s) {
  Pose& P = pose_;
  for (int j : {kHip[s], kKnee[s], kAnkle[s], kMid[s]}) {
    const auto ju = static_cast<std::size_t>(j);
    const auto pi = static_cast<std::size_t>(kJointParent[ju]);
    P.world_rotation[ju] = P.world_rotation[pi] * P.local_rotation[ju];
    P.joint_position[ju] = P.joint_position[pi] + P.world_rotation[pi] * body_.offset(static_cast<Joint>(j));
  }
}

// Swing: the pattern's joint angles carrying the toe-off correction, which fades out early in swing; late
// in swing the leg reaches for the ground so that the foot's lowest point meets it at heel strike, and it
// never goes below it. Corrections are blended in joint space, so no angle ever jumps.
void FootLockRun::swing_leg(int s, double tau) {
  Pose& P = pose_;
  FootLock& L = lock_[s];
  const glm::dquat identity(1, 0, 0, 0);
  const double fade = 1.0 - smoothstep(0.0, kLiftBlendEnd, tau);
  // Eased in, so that the heel comes down onto the floor at the end rather than skimming along it.
  const double u = std::clamp((tau - kLandBlendStart) / (1.0 - kLandBlendStart), 0.0, 1.0);
  const double seek = u * u;
  if (fade > 0) {
    P.local_rotation[kHip[s]] = nlerp(identity, L.lift_hip, fade) * pattern_hip_[s];
    P.local_rotation[kKnee[s]] = nlerp(identity, L.lift_knee, fade) * pattern_knee_[s];
    P.local_rotation[kAnkle[s]] = nlerp(identity, L.lift_ankle, fade) * pattern_ankle_rot_[s];
    leg_chain(s);
  }
  // The toes straighten as the foot leaves the floor; a foot that will land on its forefoot flattens its
  // toes for the landing.
  const double pitch_now = pitch_of(P.world_rotation[kAnkle[s]]);
  const double toe_fade = 1.0 - smoothstep(kToeBlendStart, kToeBlendEnd, tau);
  // A foot that left the floor on the tips of its toes lifts them back to where they lay flat first (over
  // the first kToeRollRelease of swing), so that they do not hang into the floor as it swings through.
  const double lifted_bend = L.lift_toe_bend + L.lift_toe_roll * smoothstep(0.0, kToeRollRelease, tau);
  const double bend = toe_fade * lifted_bend + seek * std::max(0.0, -pitch_now);
  P.local_rotation[kMid[s]] = rot_z(bend);
  leg_chain(s);
  const glm::dvec3 ankle = P.joint_position[kAnkle[s]];
  const glm::dquat foot = P.world_rotation[kAnkle[s]];
  const double lowest = foot_lowest(ankle, foot, bend);
  // Late in swing, bring the lowest point to the ground; at any time, keep it out of the ground, and
  // through mid-swing at least kSwingClearance above it (people clear the floor by about 1.3 cm at the
  // lowest, Winter 1992), by bending the hip and knee a little more. The correction starts 2 mm above the
  // limit, so that it comes in smoothly.
  // The clearance comes in at once after toe off (eased out), so that the toe rises as it leaves the floor
  // instead of skimming it forward.
  const double ramp = 1.0 - std::clamp(tau / kClearanceRamp, 0.0, 1.0);
  const double margin = kSwingClearance * (1.0 - ramp * ramp) * (1.0 - smoothstep(0.88, 1.0, tau));
  const double clear = smoothstep(margin + 0.002, margin, lowest);
  const double w = std::max(seek, clear);
  if (w <= 0.0) return;
  const double lift = -seek * lowest + (1.0 - seek) * std::max(0.0, margin - lowest);
  const glm::dquat hip0 = P.local_rotation[kHip[s]], knee0 = P.local_rotation[kKnee[s]];
  const glm::dquat ankle0 = P.local_rotation[kAnkle[s]];
  // The swing leg reaches no further than a knee bent kLandingKnee: it lands with the knee a little
  // flexed, as people do, instead of snapping out of full extension at heel strike.
  const double max_len = landing_leg_length();
  glm::dvec3 target = ankle + glm::dvec3(0, lift, 0);
  {
    // The landing leg's share of what the two legs of double support disagree on (see landing()): out
    // of the bent leg's reach, it swings back (the hip flexes less) until the foot reaches the floor.
    const glm::dvec3 ahead = forward_dir();
    target -= swing_back_to_reach(target - P.joint_position[kHip[s]], ahead, max_len) * ahead;
  }
  // The soft reach comes in over early swing, so that a leg that leaves stance nearly straight is not
  // squeezed into a bent knee at once; it never bends the knee past the pattern's own, which is smooth, when
  // the correction only holds the foot where the pattern has it (a slow walker's foot skims the clearance
  // margin through late swing).
  solve_leg(s, target, foot, (1.0 - seek) * smoothstep(0.0, kLiftBlendEnd, tau), max_len, 0.0,
            glm::length(ankle - P.joint_position[kHip[s]]));
  if (w < 1.0) {
    P.local_rotation[kHip[s]] = nlerp(hip0, P.local_rotation[kHip[s]], w);
    P.local_rotation[kKnee[s]] = nlerp(knee0, P.local_rotation[kKnee[s]], w);
    P.local_rotation[kAnkle[s]] = nlerp(ankle0, P.local_rotation[kAnkle[s]], w);
    leg_chain(s);
  }
}

// Heel strike: the foot is planted where its swing brought it, on the point that touches first.
void FootLockRun::land(int s) {
  swing_leg(s, 1.0);
  plant(s, pose_.joint_position[kAnkle[s]], pose_.world_rotation[kAnkle[s]]);
}

// Plants a foot with its ankle at `ankle` and orientation `foot`: the floor reference under the ankle at
// foot flat follows from the pitch.
void FootLockRun::plant(int s, const glm::dvec3& ankle, const glm::dquat& foot) {
  FootLock& L = lock_[s];
  L.landing = foot;
  L.landing_pitch = pitch_of(foot);
  L.ball = L.landing_pitch < 0;
  const glm::dvec3 fwd = foot * glm::dvec3(1, 0, 0);
  const double h = std::hypot(fwd.x, fwd.z);
  L.heading = h > 1e-9 ? glm::dvec3(fwd.x / h, 0, fwd.z / h) : glm::dvec3(1, 0, 0);
  const glm::dvec2 a = ankle_over_floor(L.landing_pitch);
  L.pivot = ankle - a.x * L.heading;
  L.pivot.y = 0;
  L.pitch = L.landing_pitch;
  L.toe_bend = L.ball ? -L.landing_pitch : 0.0;
  L.solved = false;
  L.carry_offset_set = false;
  L.path_heading = heading_;
}

// Two-bone hip/knee correction aiming the ankle at `ankle`, then the ankle turned so that the foot has
// orientation `foot` in the world. Soft: close to full extension the reach is compressed smoothly towards
// the leg length, so the knee never snaps straight (the singularity of two-bone IK); stance targets are
// kept within reach by the foot roll instead, and solved exactly.
void FootLockRun::solve_leg(int s, const glm::dvec3& ankle, const glm::dquat& foot, double softness, double max_length,
                       double twist, double keep_length) {
  Pose& P = pose_;
  const double l1 = body_.dims().thigh, l2 = body_.dims().shank;
  const glm::dvec3 hip = P.joint_position[kHip[s]];
  const glm::dvec3 d = ankle - hip;
  const double full = l1 + l2;
  double dist = glm::length(d);
  const double start = kSoftStart * full, band = kReach * full - start;
  if (softness > 0 && dist > start) {
    const double soft = dist - softness * (dist - (start + band * (1.0 - std::exp(-(dist - start) / band))));
    dist = std::max(soft, std::min(keep_length, dist));
  }
  dist = std::clamp(dist, std::fabs(l1 - l2) + 1e-6, max_length > 0 ? std::min(max_length, kReach * full) : kReach * full);
  const double cos_inner = std::clamp((l1 * l1 + l2 * l2 - dist * dist) / (2 * l1 * l2), -1.0, 1.0);
  // Knee flexion = pi - inner angle; its half-angle rotation follows from cos(inner) without trig.
  const glm::dquat knee(std::sqrt(0.5 * (1.0 - cos_inner)), 0, 0, -std::sqrt(0.5 * (1.0 + cos_inner)));

  const glm::dquat thigh = P.world_rotation[kHip[s]];
  const glm::dquat shank = thigh * knee;
  const glm::dvec3 a1 = hip + thigh * glm::dvec3(0, -l1, 0) + shank * glm::dvec3(0, -l2, 0);
  glm::dquat q = rotation_between(glm::normalize(a1 - hip), glm::normalize(d));
  if (twist != 0.0) q = glm::angleAxis(twist, glm::normalize(-d)) * q;
  const glm::dquat pelvis = P.world_rotation[index(Joint::Sacroiliac)];
  const glm::dquat new_thigh = q * thigh, new_shank = q * shank;
  P.local_rotation[kHip[s]] = glm::inverse(pelvis) * new_thigh;
  P.local_rotation[kKnee[s]] = knee;
  P.local_rotation[kAnkle[s]] = glm::inverse(new_shank) * foot;
  leg_chain(s);
}

void FootLockRun::compute_sites() {
  Pose& P = pose_;
  SitesJob{&body_, {&P.world_rotation, 1}, {&P.joint_position, 1}, {&P.site_position, 1}}.run();
}

// Plants both feet where the pattern puts them, for the first frame.
void FootLockRun::plant_feet() {
  Pose& P = pose_;
  for (int s = 0; s < 2; ++s) {
    lock_[s] = FootLock{};
    plant(s, P.joint_position[kAnkle[s]], pattern_foot_[s]);
  }
}

void FootLockRun::forward_kinematics(const std::array<bool, 2>& struck, const std::array<bool, 2>& lifted) {
  Pose& P = pose_;
  lock_[0].solved = lock_[1].solved = false;
  // The root is carried by the stance foot: placed so that the planted point is where the pattern's pose
  // puts it relative to the root; across double support it passes smoothly from the trailing foot to the
  // leading one. Its speed therefore varies within the cycle as in real gait.
  {
    // Along the path: x is the distance walked, measured along the body's heading.
    const glm::dvec3 ahead = forward_dir();
    std::array<double, 2> x_from{};
    std::array<bool, 2> carries{};
    // A foot lifting this frame still carries in it: the frame is double support's last, at the exact toe
    // off, so what double support hands on to single support does not depend on the frame rate.
    for (int s = 0; s < 2; ++s) {
      carries[s] = (P.stance[s] || lifted[s]) && !struck[s];
      if (!carries[s]) continue;
      stance_foot(s);
      x_from[s] = s_ + glm::dot(lock_[s].ankle - P.joint_position[kAnkle[s]], ahead);
    }
    double x = s_ + P.speed * last_dt_;
    // Height: the root is as high as the stance leg, keeping the pattern's hip-to-ankle distance, holds
    // it over the planted foot, wherever the pelvis has swayed to sideways (the pattern has no hip
    // abduction, so its leg hangs under the hip; the planted foot stays where it landed).
    // A profile's scale or offset of the vertical translation moves the body by the difference from the
    // pattern's own, before the landing approach, so that the landing leg still reaches the floor.
    const double vertical_personification = P.dof[0][index(Dof::BodyVertical)] - pattern_vertical_;
    // (length > 0: a leg of that hip-to-ankle length instead of the pattern's.)
    auto height_over = [&](int s, double root_x, const glm::dvec3& ankle, double length = 0) {
      const glm::dvec3 hip = P.joint_position[kHip[s]] + (root_x - s_) * ahead;
      const glm::dvec3 leg = P.joint_position[kAnkle[s]] - P.joint_position[kHip[s]];
      const double dx = ankle.x - hip.x, dz = ankle.z - hip.z;
      const double l2 = length > 0 ? length * length : glm::dot(leg, leg);
      const double vertical = std::sqrt(std::max(l2 - dx * dx - dz * dz, 0.25 * leg.y * leg.y));
      return ankle.y + vertical - (hip.y - P.root_position.y) + vertical_personification;
    };
    auto height_from = [&](int s, double root_x) { return height_over(s, root_x, lock_[s].ankle); };
    double y_legs = legs_height_;
    if (carries[0] && carries[1]) {
      const double phase_of[2] = {P.phase, wrap01(P.phase + 0.5)};
      const int lead = phase_of[0] < phase_of[1] ? 0 : 1;
      // The leading foot takes over in the first third of double support: the trailing foot, already on
      // its toes, absorbs what the two disagree on by raising its heel (see reach()).
      const double w = smoothstep(0.0, 0.35, phase_of[lead] / std::max(P.stance_fraction - 0.5, 1e-6));
      // Where the two feet disagree on the root when the leading one takes over (the pattern's own double
      // support is not exactly consistent, and the landing reach moves the foot), the difference is
      // handed over with the carry rather than imposed on the landing leg at once.
      FootLock& L = lock_[lead];
      if (!L.carry_offset_set) {
        L.carry_offset = x_from[lead] - x_from[1 - lead];
        L.carry_offset_set = true;
      }
      x = (1.0 - w) * x_from[1 - lead] + w * (x_from[lead] - (1.0 - w) * L.carry_offset);
    } else if (carries[0] || carries[1]) {
      x = x_from[carries[0] ? 0 : 1];
    }
    // The height passes from the trailing leg to the leading one early in double support (over
    // kHeightHandover of it, eased out): the leading leg, which lands nearly straight, carries the body up as
    // the hip passes over its heel, so that its knee does not snap further and back.
    
    if (carries[0] && carries[1]) {
      const double phase_of[2] = {P.phase, wrap01(P.phase + 0.5)};
      const int lead = phase_of[0] < phase_of[1] ? 0 : 1;
      const double ty = std::clamp(phase_of[lead] / std::max(P.stance_fraction - 0.5, 1e-6) / kHeightHandover, 0.0, 1.0);
      const double wy = 1.0 - (1.0 - ty) * (1.0 - ty);
      const double trail = height_from(1 - lead, x);
      const double landed = trail - kLetDown * smooth_positive(trail - landing_now_.height);
      // The leading leg keeps at least the knee it landed with (a straighter pattern knee is let into
      // over loading response as the pattern's own flexion passes it).
      const double lead_height = height_over(lead, x, lock_[lead].ankle, std::min(pattern_leg_[lead], landing_leg_length()));
      y_legs = (1.0 - wy) * landed + wy * lead_height;
      // Above what the trailing leg reaches with its heel raised as far as reach() lets the ankle go, the
      // two legs share the difference: the leading leg's knee flexes more (loading response), the trailing
      // leg stretches.
      const FootLock& T = lock_[1 - lead];
      const double pp = std::min(pitch_of(pattern_foot_[1 - lead]), 0.0);
      const double cap =
          height_over(1 - lead, x, stance_ankle(T, std::max(pp - ankle_range(pp), kMaxHeelRise), toe_roll_range(pp)));
      // The share holds to toe off; what it leaves the leading leg is let go over early single support.
      y_legs -= kCapShare * (y_legs - soft_cap(y_legs, cap, 0.004));
      // And never higher than the trailing leg reaches at all (its heel as high as it goes, on the tips of its
      // toes, the knee straight), so that its foot stays on the floor to toe off.
      const double pp_far = kMaxHeelRise + 10.0;
      const double lmax_trail = kReach * (body_.dims().thigh + body_.dims().shank);
      const double far_cap = height_over(1 - lead, x, stance_ankle(T, pp_far, toe_roll_range(pp_far)), lmax_trail);
      y_legs = soft_cap(y_legs, far_cap, 0.004);
      exit_offset_ = y_legs - lead_height;
      exit_lead_ = lead;
    } else if (carries[0] || carries[1]) {
      const int st = carries[0] ? 0 : 1, sw = 1 - st;
      y_legs = height_from(st, x);
      if (st == exit_lead_) {
        const double ds = std::max(P.stance_fraction - 0.5, 1e-6);
        const double phase_st = st == 0 ? P.phase : wrap01(P.phase + 0.5);
        y_legs += exit_offset_ * (1.0 - smoothstep(ds, ds + kExitFade, phase_st));
      }
      // Late in single support the body is let down, if it must be, to where the swinging leg with the
      // pattern's angles will meet the floor at heel strike: smoothly over the last kLandingApproach of its
      // swing, so that the height passes to it without a dip.
      const double phase_sw = sw == 0 ? P.phase : wrap01(P.phase + 0.5);
      const double c = struck[sw] ? 1.0 : smoothstep(1.0 - kLandingApproach, 1.0, phase_sw);
      if (c > 0) y_legs -= c * kLetDown * smooth_positive(y_legs - landing_now_.height);
    }
    legs_height_ = y_legs;
    const glm::dvec2 from = path_.point(s_), to = path_.point(x);
    const glm::dvec3 shift(to.x - from.x, 0.0, to.y - from.y);
    s_ = x;
    P.root_position += shift;
    for (auto& p : P.joint_position) p += shift;
  }
  // The legs' height (moved by a personified vertical translation, if the profile has one), but never
  // higher than the stance legs can reach with the foot pose the pattern gives them; the landing leg is
  // let down to by the landing approach (above). A soft cap keeps the height C1.
  double y = legs_height_;
  const double cap_len = kReach * (body_.dims().thigh + body_.dims().shank);
  for (int s = 0; s < 2; ++s) {
    if (!P.stance[s] || struck[s]) continue;
    stance_foot(s);
    const glm::dvec3 a = lock_[s].ankle;
    // A foot rolling on its toes can reach further by raising its heel (see reach()), so its limit is
    // let go smoothly as the heel rises over the first 15 degrees.
    double weight = lock_[s].ball ? 1.0 - smoothstep(0.0, 15.0, -pitch_of(lock_[s].foot)) : 1.0;
    // A leg that has just landed is let into the limit over the first tenth of double support.
    const double phase_s = s == 0 ? P.phase : wrap01(P.phase + 0.5);
    weight *= smoothstep(0.0, 0.1, phase_s / std::max(P.stance_fraction - 0.5, 1e-6));
    if (weight <= 0) continue;
    const glm::dvec3 hip = P.joint_position[kHip[s]];
    const double dxz2 = (a.x - hip.x) * (a.x - hip.x) + (a.z - hip.z) * (a.z - hip.z);
    const double ymax = a.y + std::sqrt(std::max(cap_len * cap_len - dxz2, 0.0)) - hip.y;
    y += weight * (soft_cap(y, ymax, 0.003) - y);
  }
  P.root_position.y = y;
  for (auto& p : P.joint_position) p.y += y;

  const glm::dvec3 ahead = forward_dir();
  for (int s = 0; s < 2; ++s) {
    FootLock& L = lock_[s];
    if (struck[s]) {
      // Where the landing foot disagrees with the trailing one on the root, taken at the exact heel strike
      // (the pattern's ankle against where the foot landed), to be handed over with the carry.
      const glm::dvec3 pattern_ankle = P.joint_position[kAnkle[s]];
      land(s);
      L.carry_offset = glm::dot(P.joint_position[kAnkle[s]] - pattern_ankle, ahead);
      L.carry_offset_set = true;
    }
    if (P.stance[s] || lifted[s]) {
      stance_foot(s);
      reach(s);
      P.local_rotation[kMid[s]] = rot_z(L.toe_bend);
      // Turning, the hip turns the leg so that its knee keeps pointing over the foot as it landed.
      double twist = L.path_heading - heading_;
      twist -= 2 * kPi * std::floor((twist + kPi) / (2 * kPi));
      solve_leg(s, L.ankle, L.foot, 0.0, 0.0, twist);
    }
    if (lifted[s]) {
      L.lift_hip = P.local_rotation[kHip[s]] * glm::inverse(pattern_hip_[s]);
      L.lift_knee = P.local_rotation[kKnee[s]] * glm::inverse(pattern_knee_[s]);
      L.lift_ankle = P.local_rotation[kAnkle[s]] * glm::inverse(pattern_ankle_rot_[s]);
      L.lift_toe_bend = L.toe_bend;
      L.lift_toe_roll = L.toe_roll;
    }
    if (!P.stance[s]) {
      const double phase = s == 0 ? P.phase : wrap01(P.phase + 0.5), rds = P.stance_fraction;
      swing_leg(s, (phase - rds) / (1.0 - rds));
    }
  }
  compute_sites();
  heading_ = path_.heading(s_);
}

// The swing leg lands with its knee bent at least kLandingKnee.
double landing_leg_length(const Body& body) {
  const double l1 = body.dims().thigh, l2 = body.dims().shank;
  return std::sqrt(l1 * l1 + l2 * l2 + 2 * l1 * l2 * std::cos(kLandingKnee * kDeg));
}

double swing_back_to_reach(const glm::dvec3& d, const glm::dvec3& ahead, double reach) {
  const double fwd = glm::dot(d, ahead);
  const double rest = reach * reach - (glm::dot(d, d) - fwd * fwd);  // what the forward part may be, squared
  return fwd > 0 && fwd * fwd > rest && rest > 0 ? fwd - std::sqrt(rest) : 0.0;
}

std::string FootLockJob::validate() const {
  if (!body || !path || !pattern || !progress || !heading || !state || !pose) return "a body, path, pattern, progress, heading, state and pose are required";
  if (!(dt >= 0) || !std::isfinite(dt)) return "dt must be finite and >= 0";
  if (!std::isfinite(*progress) || !std::isfinite(*heading)) return "the progress and the heading must be finite";
  if (!std::isfinite(landing_height)) return "the landing height must be finite";
  return "";
}

bool FootLockJob::run() const {
  if (!validate().empty()) return false;
  FootLockRun r(*this);
  if (plant) r.plant_feet();
  r.forward_kinematics(struck, lifted);
  return true;
}

}  // namespace agewalk
