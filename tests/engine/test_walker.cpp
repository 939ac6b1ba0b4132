#include "engine/walker.h"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <vector>

using namespace agewalk;

// Counts heap allocations so that a test can show the per-frame path allocates nothing.
static std::atomic<long> g_allocations{0};
void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace {

constexpr double kRate = 100.0;
constexpr double kHeight = 1.75;

const Pattern& classic() {
  static const Pattern p = Pattern::builtin("classic");
  return p;
}

Profile hip_scaled(double s) {
  ProfileKey k;
  k.values.scale[index(Dof::HipFlexion)] = s;
  Profile p;
  p.set_name("hip");
  p.set_keys({k});
  return p;
}

// Slip of the planted part of a foot: while the heel is on the ground it must not move, nor the tip of
// the toes while that is on the ground. Tracks, per side, where each went down.
struct SlipMeter {
  static constexpr double kDown = 0.002;  // a point within 2 mm of the ground is on it
  std::array<std::array<bool, 2>, 2> down{};
  std::array<std::array<glm::dvec3, 2>, 2> at{};
  double max_slip = 0;
  void update(const Pose& p) {
    const Site pts[2][2] = {{Site::RHeel, Site::RToe}, {Site::LHeel, Site::LToe}};
    for (int s = 0; s < 2; ++s)
      for (int k = 0; k < 2; ++k) {
        const glm::dvec3 x = p.site(pts[s][k]);
        const bool on = p.stance[s] && x.y < kDown;
        if (on && !down[s][k]) at[s][k] = x;
        if (on) max_slip = std::max(max_slip, std::hypot(x.x - at[s][k].x, x.z - at[s][k].z));
        down[s][k] = on;
      }
  }
};

struct Walk {
  double speed = 0, cadence = 0, stride = 0, stance_pct = 0, max_slip = 0;
  std::vector<double> stride_times;
};

// Walks at a constant speed and measures like a gait lab: the stance foot's positions at successive
// heel strikes, the event times, and the slip of the planted part of each foot.
Walk walk(const Profile& profile, double speed, int strides, double height = kHeight, std::uint32_t seed = 1) {
  Walker w(Body::from_height(height), classic(), profile, WalkerOptions{seed});
  w.step(0.0, speed);
  struct Hs { double t; glm::dvec3 a; };
  std::vector<Hs> hs;
  std::vector<double> stance;
  std::array<double, 2> hs_time{-1, -1};
  SlipMeter slip;
  Walk out;
  while (static_cast<int>(hs.size()) < strides + 2) {
    w.step(1.0 / kRate, speed);
    const Pose& p = w.pose();
    slip.update(p);
    for (int s = 0; s < 2; ++s) {
      if (p.events & (s == 0 ? kRightHeelStrike : kLeftHeelStrike)) {
        hs_time[s] = p.time;
        if (s == 0) hs.push_back({p.time, p.site(Site::RHeel)});
      }
      if ((p.events & (s == 0 ? kRightToeOff : kLeftToeOff)) && hs_time[s] >= 0) stance.push_back(p.time - hs_time[s]);
    }
  }
  out.max_slip = slip.max_slip;
  // Drop the first stride (start-up), measure over the next `strides`.
  const Hs& a = hs[1];
  const Hs& b = hs[static_cast<std::size_t>(strides) + 1];
  for (std::size_t i = 2; i < hs.size(); ++i) out.stride_times.push_back(hs[i].t - hs[i - 1].t);
  const double time = b.t - a.t;
  out.speed = std::hypot(b.a.x - a.a.x, b.a.z - a.a.z) / time;
  out.stride = out.speed * time / strides;
  out.cadence = 120.0 * strides / time;
  double st = 0;
  for (double s : stance) st += s;
  out.stance_pct = 100.0 * (st / static_cast<double>(stance.size())) / (time / strides);
  return out;
}

}  // namespace

TEST(Walker, IdentityRealisesTheRequestedSpeedAndTheGlobalLaws) {
  const double ht = 0.530 * kHeight;
  for (double v : {0.4, 0.8, 1.2, 1.6}) {
    const Walk m = walk(Profile::identity(), v, 10);
    const double rv = v / ht;
    EXPECT_NEAR(m.speed / v, 1.0, 0.01) << "speed " << v;
    EXPECT_NEAR(m.cadence / (120 * 0.743 * std::sqrt(rv)), 1.0, 0.005) << "cadence at " << v;
    EXPECT_NEAR(m.stride / (1.346 * std::sqrt(rv) * ht), 1.0, 0.01) << "stride at " << v;
    const double dc = 1.346 / std::sqrt(rv);
    EXPECT_NEAR(m.stance_pct, 100 * (0.752 * dc - 0.143) / dc, 1.0) << "stance at " << v;
    std::printf("identity %.1f m/s: realised %.4f m/s, cadence %.2f, stride %.4f m, stance %.2f %%, slip %.2e m\n", v,
                m.speed, m.cadence, m.stride, m.stance_pct, m.max_slip);
  }
}

TEST(Walker, ReducedHipFlexionGivesShorterStridesAndHigherCadence) {
  for (double v : {0.4, 0.8, 1.2, 1.6}) {
    const Walk id = walk(Profile::identity(), v, 10);
    const Walk hip = walk(hip_scaled(0.8), v, 10);
    EXPECT_LT(hip.stride, id.stride * 0.98) << v;
    EXPECT_GT(hip.cadence, id.cadence * 1.02) << v;
    EXPECT_NEAR(hip.speed / v, 1.0, 0.01) << v;
    std::printf("hip x0.8 at %.1f m/s: stride %.3f vs %.3f m (%+.1f %%), cadence %.1f vs %.1f (%+.1f %%)\n", v,
                hip.stride, id.stride, 100 * (hip.stride / id.stride - 1), hip.cadence, id.cadence,
                100 * (hip.cadence / id.cadence - 1));
  }
}

TEST(Walker, ControlLoopSolvesForTheTheoreticalVelocity) {
  Walker w(Body::from_height(kHeight), classic(), hip_scaled(0.8));
  const GaitSolution g = w.solve(1.2);
  // L'(RV_t) f(RV_t) = V.
  EXPECT_NEAR(g.stride_length * g.frequency, 1.2, 1e-9);
  EXPECT_NEAR(g.rv_theory * g.excursion_ratio, g.rv, 1e-9);
  EXPECT_GT(g.rv_theory, g.rv);
  EXPECT_LT(g.excursion_ratio, 1.0);
  const GaitSolution id = Walker(Body::from_height(kHeight), classic(), Profile::identity()).solve(1.2);
  EXPECT_DOUBLE_EQ(id.rv_theory, id.rv);
  EXPECT_DOUBLE_EQ(id.excursion_ratio, 1.0);
}

TEST(Walker, StanceFootDoesNotSlide) {
  double worst = 0;
  for (double v : {0.4, 0.8, 1.2, 1.6, 2.4})
    for (double s : {1.0, 0.8, 0.6}) {
      const Walk m = walk(hip_scaled(s), v, 6);
      EXPECT_LT(m.max_slip, 0.01) << "speed " << v << " hip scale " << s;
      worst = std::max(worst, m.max_slip);
    }
  std::printf("largest horizontal travel of a planted heel or toe tip: %.3g m\n", worst);
  RecordProperty("max_foot_slip_m", std::to_string(worst));
}

namespace {

struct RampResult {
  double max_joint_step = 0, max_dof_step = 0, max_phase_step = 0, max_slip = 0;
  bool phase_monotone = true;
};

// Walks a speed ramp 0.5 -> 1.6 m/s over 10 s, sampled at `rate`.
RampResult ramp(double rate, const Pattern& pattern) {
  Walker w(Body::from_height(kHeight), pattern, Profile::identity());
  w.step(0.0, 0.5);
  Pose prev = w.pose();
  RampResult r;
  SlipMeter slip;
  const int frames = static_cast<int>(10.0 * rate);
  for (int i = 1; i <= frames; ++i) {
    w.step(1.0 / rate, 0.5 + 1.1 * i / frames);
    const Pose& p = w.pose();
    slip.update(p);
    double dphase = p.phase - prev.phase;
    if (dphase < 0) dphase += 1.0;
    r.phase_monotone = r.phase_monotone && dphase > 0;
    r.max_phase_step = std::max(r.max_phase_step, dphase);
    for (std::size_t j = 0; j < kJointCount; ++j) {
      const glm::dquat d = glm::inverse(prev.local_rotation[j]) * p.local_rotation[j];
      r.max_joint_step = std::max(r.max_joint_step, 2 * std::acos(std::min(1.0, std::fabs(d.w))) * 180 / M_PI);
    }
    for (int s = 0; s < 2; ++s)
      for (std::size_t d = 0; d < kDofCount; ++d)
        if (!is_translation(static_cast<Dof>(d)))
          r.max_dof_step = std::max(r.max_dof_step, std::fabs(p.dof[s][d] - prev.dof[s][d]));
    prev = p;
  }
  r.max_slip = slip.max_slip;
  return r;
}

}  // namespace

TEST(Walker, SpeedRampKeepsPhaseMonotoneAndAnglesContinuous) {
  for (const char* name : {"classic", "normative"}) {
    const Pattern pattern = Pattern::builtin(name);
    const RampResult a = ramp(100.0, pattern), b = ramp(400.0, pattern);
    EXPECT_TRUE(a.phase_monotone) << name;
    EXPECT_TRUE(b.phase_monotone) << name;
    EXPECT_LT(a.max_phase_step, 0.02) << name;
    // The pattern's fastest DOF (the knee in swing, about 500 deg/s at 1.6 m/s) moves about 5 deg per 10 ms.
    // The joints move faster where the foot lock fits the legs to the floor: in loading response and in
    // pre-swing, when the classic pattern's ankle lifts the heel fast and the toes, flat on the floor, bend
    // at the midtarsal joint as fast (about 1300 deg/s for a few milliseconds at 1.6 m/s).
    EXPECT_LT(a.max_dof_step, 6.0) << name;
    EXPECT_LT(a.max_joint_step, 14.0) << name;
    // Continuity: sampled four times as often, the largest change between frames shrinks about four times.
    // A jump would not shrink at all.
    EXPECT_LT(b.max_dof_step, 0.35 * a.max_dof_step) << name;
    EXPECT_LT(b.max_joint_step, 0.4 * a.max_joint_step) << name;
    EXPECT_LT(a.max_slip, 0.01) << name;
    std::printf("%s, ramp 0.5->1.6 m/s: largest change per frame at 100 Hz %.2f deg (DOFs), %.2f deg (joints); "
                "at 400 Hz %.2f / %.2f deg; phase step %.4f; slip %.2e m\n",
                name, a.max_dof_step, a.max_joint_step, b.max_dof_step, b.max_joint_step, a.max_phase_step, a.max_slip);
  }
}

TEST(Walker, ComStaysBetweenTheFeetAndWithinTheBody) {
  for (double v : {0.4, 1.2, 2.0}) {
    Walker w(Body::from_height(kHeight), classic(), Profile::identity());
    w.step(0.0, v);
    for (int i = 0; i < 600; ++i) {
      w.step(0.01, v);
      const Pose& p = w.pose();
      const double zl = p.joint(Joint::LAnkle).z, zr = p.joint(Joint::RAnkle).z;
      EXPECT_GT(p.com.z, std::min(zl, zr)) << v;
      EXPECT_LT(p.com.z, std::max(zl, zr)) << v;
      EXPECT_GT(p.com.y, 0.0);
      EXPECT_LT(p.com.y, kHeight);
      // Standing adults carry the COM at about 55 % of height; walking keeps it near there.
      EXPECT_NEAR(p.com.y / kHeight, 0.55, 0.06) << v;
    }
  }
}

TEST(Walker, FeetStayOnOrAboveTheGround) {
  for (double v : {0.4, 1.2, 2.0}) {
    Walker w(Body::from_height(kHeight), classic(), Profile::identity());
    w.step(0.0, v);
    double lowest = 1;
    for (int i = 0; i < 500; ++i) {
      w.step(0.01, v);
      for (Site a : {Site::RHeel, Site::RToe, Site::LHeel, Site::LToe}) lowest = std::min(lowest, w.pose().site(a).y);
    }
    EXPECT_GT(lowest, -1e-6) << v;
  }
}

TEST(Walker, LeftSideRunsHalfACycleBehind) {
  Walker w(Body::from_height(kHeight), classic(), Profile::identity());
  w.step(0.0, 1.0);
  for (int i = 0; i < 77; ++i) w.step(0.01, 1.0);
  const Pose& p = w.pose();
  const Pattern& pat = classic();
  const double rds = p.stance_fraction;
  EXPECT_NEAR(p.dof[1][index(Dof::KneeFlexion)], pat.evaluate(Dof::KneeFlexion, p.rv, rds, wrap01(p.phase + 0.5)), 1e-9);
  EXPECT_NEAR(p.dof[0][index(Dof::KneeFlexion)], pat.evaluate(Dof::KneeFlexion, p.rv, rds, p.phase), 1e-9);
}

TEST(Walker, StrideTimeVariabilityIsSeededAndReproducible) {
  ProfileKey k;
  k.values.stride_time_cv = 0.08;
  Profile arrhythmic;
  arrhythmic.set_keys({k});
  const Walk a = walk(arrhythmic, 1.0, 20, kHeight, 7);
  const Walk b = walk(arrhythmic, 1.0, 20, kHeight, 7);
  const Walk c = walk(arrhythmic, 1.0, 20, kHeight, 8);
  EXPECT_EQ(a.stride_times, b.stride_times);
  EXPECT_NE(a.stride_times, c.stride_times);
  double mean = 0, var = 0;
  for (double t : a.stride_times) mean += t;
  mean /= static_cast<double>(a.stride_times.size());
  for (double t : a.stride_times) var += (t - mean) * (t - mean);
  const double cv = std::sqrt(var / (static_cast<double>(a.stride_times.size()) - 1)) / mean;
  EXPECT_GT(cv, 0.04);
  EXPECT_LT(cv, 0.15);
  const Walk steady = walk(Profile::identity(), 1.0, 20);
  double lo = 1e9, hi = 0;
  for (double t : steady.stride_times) lo = std::min(lo, t), hi = std::max(hi, t);
  EXPECT_LT(hi - lo, 0.0101);  // one 100 Hz frame
}

TEST(Walker, SteppingAllocatesNothing) {
  Walker w(Body::from_height(kHeight), classic(), hip_scaled(0.8));
  w.step(0.0, 1.0);
  w.step(0.01, 1.0);
  const long before = g_allocations.load();
  for (int i = 0; i < 2000; ++i) w.step(1.0 / 60, 0.6 + 0.0005 * i);  // changing speed: re-solves every frame
  EXPECT_EQ(g_allocations.load(), before);
}

TEST(Walker, FootprintsMarkEachHeelStrike) {
  Walker w(Body::from_height(kHeight), classic(), Profile::identity());
  w.step(0.0, 1.2);
  for (int i = 0; i < 1000; ++i) w.step(0.01, 1.2);
  const FootprintTrail& f = w.footprints();
  ASSERT_GT(f.size(), 10u);
  for (std::size_t i = 1; i < f.size(); ++i) {
    EXPECT_NE(f[i].side, f[i - 1].side);  // alternate
    EXPECT_GT(f[i].heel_strike_time, f[i - 1].heel_strike_time);
  }
  const Footprint& a = f[f.size() - 3];
  const Footprint& b = f[f.size() - 1];
  const GaitSolution g = w.solve(1.2);
  EXPECT_NEAR(b.ankle.x - a.ankle.x, g.stride_length, 0.01);
  EXPECT_GT(a.toe_off_time, a.heel_strike_time);
}

TEST(Walker, ConstantSpeedSolvesTheGaitOnceWhateverTheFrameRate) {
  for (double rate : {30.0, 60.0, 100.0, 240.0}) {
    Walker w(Body::from_height(kHeight), classic(), hip_scaled(0.85));
    w.step(0.0, 1.2);
    for (int i = 0; i < static_cast<int>(20 * rate); ++i) w.step(1.0 / rate, 1.2);
    EXPECT_EQ(w.gait_solves(), 1u) << rate;
    // And the realised stride is the personified one at every frame rate.
    const FootprintTrail& f = w.footprints();
    const double stride = f[f.size() - 1].ankle.x - f[f.size() - 3].ankle.x;
    EXPECT_NEAR(stride / w.pose().stride_length, 1.0, 0.003) << rate;
  }
}

TEST(Walker, TwentyFourHoursAtOneHundredHertzStayFiniteAndOnSpeed) {
  Walker w(Body::from_height(kHeight), Pattern::builtin("normative"), hip_scaled(0.9));
  const double dt = 0.01;
  const long frames = 24L * 3600 * 100;
  w.step(0.0, 1.1);
  const long allocations = g_allocations.load();
  double speed = 1.1;
  bool finite = true, phase_ok = true, height_ok = true;
  for (long i = 1; i <= frames; ++i) {
    if (i % 1000 == 0) speed = 1.1 + 0.5 * std::sin(2 * M_PI * static_cast<double>(i) * dt / 600.0);  // every 10 s
    w.step(dt, speed);
    if (i % 97 == 0) {
      const Pose& p = w.pose();
      finite = finite && std::isfinite(p.com.x) && std::isfinite(p.com.y) && std::isfinite(p.com.z) &&
               std::isfinite(p.joint(Joint::LAnkle).x) && std::isfinite(p.phase);
      phase_ok = phase_ok && p.phase >= 0 && p.phase < 1;
      height_ok = height_ok && p.com.y > 0.6 && p.com.y < 1.2;
    }
  }
  EXPECT_TRUE(finite);
  EXPECT_TRUE(phase_ok);
  EXPECT_TRUE(height_ok);
  EXPECT_EQ(g_allocations.load(), allocations);  // memory does not grow
  EXPECT_NEAR(w.pose().time, 24 * 3600.0, 1e-4);
  // After a day, at a constant 1.2 m/s, the realised speed over ten strides is still the requested one.
  for (int i = 0; i < 3000; ++i) w.step(dt, 1.2);
  const FootprintTrail& f = w.footprints();
  const Footprint& a = f[f.size() - 21];
  const Footprint& b = f[f.size() - 1];
  const double v = (b.ankle.x - a.ankle.x) / (b.heel_strike_time - a.heel_strike_time);
  EXPECT_NEAR(v / 1.2, 1.0, 0.01);
  std::printf("after 24 h: %.0f km walked, realised %.4f m/s at 1.2 requested\n", b.ankle.x / 1000, v);
}
