// Kinetics: the leg's Newton-Euler solver against the ISB inverse-dynamics test data (a simulation, so the
// true joint moments are known), hand cases, and the physics a walker's forces must obey.
#include "analysis/kinetics.h"
#include "analysis/study.h"
#include "engine/speed_law.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace agewalk;

namespace {

std::vector<std::vector<double>> read_rows(const std::string& name) {
  const std::string path = std::string(AGEWALK_SOURCE_DIR) + "/tests/data/isb-inverse-dynamics/" + name;
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  std::vector<std::vector<double>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::vector<double> row;
    double v;
    while (s >> v) row.push_back(v);
    if (!row.empty()) rows.push_back(row);
  }
  return rows;
}

double rms(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(s / static_cast<double>(a.size()));
}

}  // namespace

TEST(Kinetics, LegSolverReproducesTheIsbTestDataMoments) {
  const auto kin = read_rows("all.kin"), frc = read_rows("all.frc"), mom = read_rows("all.mom");
  ASSERT_EQ(kin.size(), frc.size());
  ASSERT_EQ(kin.size(), mom.size());
  ASSERT_GT(kin.size(), 1000u);
  LegMotion m;
  m.rate = 10000;
  for (std::size_t i = 0; i < kin.size(); ++i) {
    m.hip.push_back({kin[i][0], kin[i][1]});
    m.knee.push_back({kin[i][2], kin[i][3]});
    m.ankle.push_back({kin[i][4], kin[i][5]});
    m.toe.push_back({kin[i][6], kin[i][7]});
    m.force.push_back({frc[i][0], frc[i][1]});
    m.cop.push_back({frc[i][2], 0.0});
  }
  const std::array<LegSegment, 3> seg = {LegSegment{6.85, 0.145361267, 0.4323725}, LegSegment{2.86, 0.042996389, 0.4334975},
                                         LegSegment{1.00, 0.0200, 0.0}};
  const LegDynamics d = leg_inverse_dynamics(m, seg, 9.80665);
  std::vector<double> hip, knee, ankle;
  for (const auto& r : mom) hip.push_back(r[0]), knee.push_back(r[1]), ankle.push_back(r[2]);
  // The end samples have one-sided differences; the rest is the solver.
  auto inner = [](std::vector<double> v) { return std::vector<double>(v.begin() + 2, v.end() - 2); };
  EXPECT_LT(rms(inner(d.hip), inner(hip)), 0.5);
  EXPECT_LT(rms(inner(d.knee), inner(knee)), 0.5);
  EXPECT_LT(rms(inner(d.ankle), inner(ankle)), 0.5);
  // Not trivially: the moments span tens of N m.
  EXPECT_GT(*std::max_element(knee.begin(), knee.end()), 100.0);
  EXPECT_LT(*std::min_element(ankle.begin(), ankle.end()), -100.0);
  std::printf("ISB test data, RMS error N m: hip %.3f knee %.3f ankle %.3f\n", rms(inner(d.hip), inner(hip)),
              rms(inner(d.knee), inner(knee)), rms(inner(d.ankle), inner(ankle)));
}

// A leg standing still, the ground pushing up under the forefoot: each joint's moment is what balances
// everything below it (the ground force and the weights of the segments below), taken about that joint.
TEST(Kinetics, StaticLegMomentsBalanceTheLoadsBelowEachJoint) {
  const glm::dvec2 hip(0, 0.9), knee(0.05, 0.5), ankle(0, 0.1), toe(0.15, 0.0), cop(0.1, 0.0), grf(20.0, 500.0);
  LegMotion m;
  m.rate = 100;
  for (int i = 0; i < 9; ++i) {
    m.hip.push_back(hip), m.knee.push_back(knee), m.ankle.push_back(ankle), m.toe.push_back(toe);
    m.force.push_back(grf), m.cop.push_back(cop);
  }
  const std::array<LegSegment, 3> seg = {LegSegment{7.0, 0.1, 0.43}, LegSegment{3.0, 0.04, 0.43}, LegSegment{1.0, 0.01, 0.5}};
  const double g = 9.81;
  const LegDynamics d = leg_inverse_dynamics(m, seg, g);
  auto moment_about = [](const glm::dvec2& about, const glm::dvec2& at, const glm::dvec2& f) {
    return (at.x - about.x) * f.y - (at.y - about.y) * f.x;
  };
  const glm::dvec2 foot_com = ankle + 0.5 * (toe - ankle), shank_com = knee + 0.43 * (ankle - knee);
  const glm::dvec2 w_foot(0, -1.0 * g), w_shank(0, -3.0 * g);
  const double ankle_expected = -(moment_about(ankle, cop, grf) + moment_about(ankle, foot_com, w_foot));
  const double knee_expected = -(moment_about(knee, cop, grf) + moment_about(knee, foot_com, w_foot) + moment_about(knee, shank_com, w_shank));
  const glm::dvec2 thigh_com = hip + 0.43 * (knee - hip), w_thigh(0, -7.0 * g);
  const double hip_expected = -(moment_about(hip, cop, grf) + moment_about(hip, foot_com, w_foot) +
                                moment_about(hip, shank_com, w_shank) + moment_about(hip, thigh_com, w_thigh));
  EXPECT_NEAR(d.ankle[4], ankle_expected, 1e-9);
  EXPECT_NEAR(d.knee[4], knee_expected, 1e-9);
  EXPECT_NEAR(d.hip[4], hip_expected, 1e-9);
  // By hand: the ground pushes 500 N up 10 cm ahead of the ankle and 20 N forward at the floor, 10 cm below
  // it: the foot needs a plantarflexor (clockwise) moment of 50 - 2 - 0.74 = 47.3 N m.
  EXPECT_NEAR(d.ankle[4], -(0.1 * 500 + 0.1 * 20 - 0.075 * 9.81), 1e-9);
}

namespace {

const SubjectResult& young() {
  static const SubjectResult r = walk_at(25, 1.3);
  return r;
}

// A trial of a walker standing still on both feet: frames of its pose, no gait events.
Trial standing_trial() {
  Subject sub;
  sub.age = 30;
  const ResolvedSubject rs = resolve(sub, SpeedLaw::builtin("bohannon-andrews-2011"));
  Walker w(rs.body, Pattern::builtin("normative"), rs.profile);
  Trial t;
  t.rate = 100;
  w.step(0.0, 0.0);
  for (int i = 0; i < 50; ++i) {
    w.step(0.01, 0.0);
    const Pose& p = w.pose();
    t.time.push_back(0.01 * i);
    for (auto& a : t.angle) a.push_back(0.0);
    t.com.push_back(p.com);
    t.joints.push_back(p.joint_position);
    t.sites.push_back(p.site_position);
  }
  return t;
}

}  // namespace

TEST(Kinetics, AWalkerStandingStillCarriesExactlyItsWeightOnBothFeet) {
  const Trial t = standing_trial();
  const Kinetics k = compute_kinetics(t);
  for (std::size_t f = 0; f < t.frames(); ++f) {
    EXPECT_NEAR(k.total_vertical[f], 1.0, 1e-9);
    EXPECT_NEAR(k.frame[index(Kinetic::GrfVerticalR)][f], 0.5, 1e-9);
    EXPECT_NEAR(k.frame[index(Kinetic::GrfVerticalL)][f], 0.5, 1e-9);
    EXPECT_NEAR(k.frame[index(Kinetic::GrfApR)][f], 0.0, 1e-9);
  }
}

TEST(Kinetics, OverWholeStridesTheFeetCarryTheBodyWeightAndNoNetForwardForce) {
  const SubjectResult& r = young();
  const Trial& t = r.trial;
  EXPECT_NEAR(r.metrics.grf_vertical_mean_bw, 1.0, 0.01);
  // Whole right strides: the feet's forces add up to the total, frame by frame, and the fore-aft force
  // averages out (the walker keeps its speed).
  int first = -1, last = -1;
  for (const GaitEventRecord& e : t.events)
    if (e.side == Side::Right && e.heel_strike) {
      if (first < 0) first = e.frame;
      last = e.frame;
    }
  ASSERT_GT(last - first, 300);
  double ap = 0;
  for (int f = first; f < last; ++f) {
    const auto i = static_cast<std::size_t>(f);
    const auto& k = r.kinetics;
    EXPECT_NEAR(k.frame[index(Kinetic::GrfVerticalR)][i] + k.frame[index(Kinetic::GrfVerticalL)][i], k.total_vertical[i], 1e-9);
    EXPECT_NEAR(k.frame[index(Kinetic::GrfApR)][i] + k.frame[index(Kinetic::GrfApL)][i], k.total_ap[i], 1e-9);
    ap += k.total_ap[i];
  }
  EXPECT_NEAR(ap / (last - first), 0.0, 0.005);
  // A foot in the air carries nothing; one on the ground alone carries it all.
  const auto& vr = r.kinetics.curve[index(Kinetic::GrfVerticalR)].mean;
  EXPECT_DOUBLE_EQ(vr[85], 0.0);
  EXPECT_GT(vr[30], 0.5);
}

// The trial starts at a right heel strike, in the double support the left foot ends at its toe off: the
// right foot takes the body's weight over it from nothing, as at every later heel strike, and neither foot's
// force jumps when the left one lifts (the two used to share it half and half until then).
TEST(Kinetics, TheDoubleSupportUnderWayAtTheTrialStartPassesTheLoadSmoothly) {
  const SubjectResult& r = young();
  const Trial& t = r.trial;
  const auto& k = r.kinetics;
  int left_off = -1;
  for (const GaitEventRecord& e : t.events)
    if (e.side == Side::Left && !e.heel_strike) {
      left_off = e.frame;
      break;
    }
  ASSERT_GT(left_off, 3);
  const std::vector<double>& right = k.frame[index(Kinetic::GrfVerticalR)];
  const std::vector<double>& left = k.frame[index(Kinetic::GrfVerticalL)];
  EXPECT_LT(right[0], 0.1 * k.total_vertical[0]);  // the right foot has just landed
  EXPECT_GT(left[0], 0.9 * k.total_vertical[0]);
  for (int f = 1; f <= left_off + 2; ++f) {
    const auto i = static_cast<std::size_t>(f);
    EXPECT_LT(std::fabs(right[i] - right[i - 1]), 0.2) << "frame " << f;  // body weights per 10 ms frame
    EXPECT_LT(std::fabs(left[i] - left[i - 1]), 0.2) << "frame " << f;
  }
  EXPECT_NEAR(left[static_cast<std::size_t>(left_off)], 0.0, 0.02);
}

// The power the ground forces put into the centre of mass equals the rate of change of its kinetic plus
// potential energy (per kg).
TEST(Kinetics, ComPowerFromTheForcesIsTheRateOfChangeOfTheComEnergy) {
  const SubjectResult& r = young();
  const Trial& t = r.trial;
  const std::vector<glm::dvec3> com = low_pass(t.com, t.rate, KineticsOptions{}.cutoff_hz);
  const std::size_t n = com.size();
  std::vector<glm::dvec3> v(n);
  for (std::size_t i = 1; i + 1 < n; ++i) v[i] = (com[i + 1] - com[i - 1]) * (0.5 * t.rate);
  double se = 0, sp = 0;
  int count = 0;
  for (std::size_t i = 3; i + 3 < n; ++i) {
    const auto& k = r.kinetics;
    const glm::dvec3 force = kGravity * glm::dvec3(k.frame[index(Kinetic::GrfApR)][i] + k.frame[index(Kinetic::GrfApL)][i],
                                                   k.frame[index(Kinetic::GrfVerticalR)][i] + k.frame[index(Kinetic::GrfVerticalL)][i],
                                                   k.frame[index(Kinetic::GrfMlR)][i] + k.frame[index(Kinetic::GrfMlL)][i]);
    const double power = glm::dot(force, v[i]);
    auto energy = [&](std::size_t j) { return 0.5 * glm::dot(v[j], v[j]) + kGravity * com[j].y; };
    const double de_dt = (energy(i + 1) - energy(i - 1)) * (0.5 * t.rate);
    se += (power - de_dt) * (power - de_dt);
    sp += power * power;
    ++count;
  }
  ASSERT_GT(count, 500);
  EXPECT_GT(std::sqrt(sp / count), 0.1);  // W/kg: the centre of mass does work
  EXPECT_LT(std::sqrt(se / count), 0.05 * std::sqrt(sp / count));
}

// The frontal plane, seen from behind: in mid-stance the stance hip's abductors hold the pelvis up over a
// foot that stands inside the hip. Quasi-statically (the leg's accelerations are small there) the hip's
// abductor moment is what the ground force at the centre of pressure and the leg's own weight turn about
// the hip, and the knee's what they turn about the knee: checked on both sides, whose signs mirror.
TEST(Kinetics, InMidStanceTheHipAbductorsCarryWhatTheGroundForceTurnsAboutTheHip) {
  const SubjectResult& r = young();
  const Trial& t = r.trial;
  const Kinetics& k = r.kinetics;
  const SegmentMass mass;
  auto cross = [](const glm::dvec3& a, const glm::dvec3& b) { return a.z * b.y - a.y * b.z; };  // seen from behind: z, y
  const Joint hip[2] = {Joint::RHip, Joint::LHip}, knee[2] = {Joint::RKnee, Joint::LKnee},
              ankle[2] = {Joint::RAnkle, Joint::LAnkle}, mid[2] = {Joint::RMidtarsal, Joint::LMidtarsal};
  int checked[2] = {0, 0};
  for (std::size_t f = t.frames() / 10; f < t.frames(); ++f)
    for (int s = 0; s < 2; ++s) {
      const double phase = s == 0 ? t.phase[f] : std::fmod(t.phase[f] + 0.5, 1.0);
      if (phase < 0.25 || phase > 0.40) continue;  // single support, between loading and heel off
      const auto side = static_cast<std::size_t>(s);
      const auto& J = t.joints[f];
      const glm::dvec3 H = J[index(hip[s])], K = J[index(knee[s])], A = J[index(ankle[s])], M = J[index(mid[s])];
      const glm::dvec3 force = kGravity * glm::dvec3(0, k.frame[index(Kinetic::GrfVerticalR) + side][f],
                                                     k.frame[index(Kinetic::GrfMlR) + side][f]);
      const glm::dvec3 cop = k.cop[side][f];
      const glm::dvec3 weight(0, -kGravity, 0);
      const glm::dvec3 thigh = H + mass.thigh_com * (K - H), shank = K + mass.shank_com * (A - K), foot = A + mass.foot_com * (M - A);
      const double about_knee = cross(cop - K, force) + mass.shank * cross(shank - K, weight) + mass.foot * cross(foot - K, weight);
      const double about_hip = cross(cop - H, force) + mass.thigh * cross(thigh - H, weight) + mass.shank * cross(shank - H, weight) +
                               mass.foot * cross(foot - H, weight);
      // The right leg's abductors turn its foot outwards (+z), the left's theirs (-z).
      const double outwards = s == 0 ? 1.0 : -1.0;
      EXPECT_NEAR(k.frame[index(Kinetic::HipAbductorMomentR) + side][f], -outwards * about_hip, 0.1) << "side " << s << " frame " << f;
      EXPECT_NEAR(k.frame[index(Kinetic::KneeAbductorMomentR) + side][f], -outwards * about_knee, 0.1) << "side " << s << " frame " << f;
      EXPECT_GT(k.frame[index(Kinetic::HipAbductorMomentR) + side][f], 0.3);
      ++checked[s];
    }
  EXPECT_GT(checked[0], 50);
  EXPECT_GT(checked[1], 50);
  // Mirror images: the two sides' mean curves agree.
  const auto& right = k.curve[index(Kinetic::HipAbductorMomentR)].mean;
  const auto& left = k.curve[index(Kinetic::HipAbductorMomentL)].mean;
  for (std::size_t i = 0; i <= 100; ++i) EXPECT_NEAR(right[i], left[i], 0.1) << i << " % of the cycle";
}

// A leg held still: one frame gives the moments that two identical frames give (no motion, only the
// segments' weights and the ground's force), and the hip carries the whole leg's weight moment by hand.
TEST(Kinetics, ALegHeldStillForOneFrameCarriesItsWeights) {
  LegMotion one;
  one.rate = 100;
  one.hip = {{0.0, 0.9}};
  one.knee = {{0.3, 0.6}};
  one.ankle = {{0.3, 0.2}};
  one.toe = {{0.45, 0.15}};
  const std::array<LegSegment, 3> seg = {LegSegment{7.0, 0.15, 0.43}, LegSegment{3.0, 0.05, 0.43}, LegSegment{1.0, 0.01, 0.5}};
  LegMotion two = one;
  for (auto* v : {&two.hip, &two.knee, &two.ankle, &two.toe}) v->push_back(v->front());
  const LegDynamics a = leg_inverse_dynamics(one, seg, 9.81), b = leg_inverse_dynamics(two, seg, 9.81);
  ASSERT_EQ(a.hip.size(), 1u);
  EXPECT_NEAR(a.hip[0], b.hip[0], 1e-12);
  EXPECT_NEAR(a.knee[0], b.knee[0], 1e-12);
  EXPECT_NEAR(a.ankle[0], b.ankle[0], 1e-12);
  // By hand, about the hip (counter-clockwise +): each segment's weight at its centre's x.
  const double thigh_x = 0.43 * 0.3, shank_x = 0.3, foot_x = 0.3 + 0.5 * 0.15;
  const double by_hand = 9.81 * (7.0 * thigh_x + 3.0 * shank_x + 1.0 * foot_x);
  EXPECT_NEAR(a.hip[0], by_hand, 1e-9);
  EXPECT_GT(std::fabs(a.hip[0]), 10.0);
}
