// The classic pattern against the formulas and control points of docs/MODEL.md, written out here
// independently of the data file.
#include "engine/pattern.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <utility>
#include <vector>

using namespace agewalk;

namespace {

constexpr double kTwoPi = 6.283185307179586;

const Pattern& classic() {
  static const Pattern p = Pattern::builtin("classic");
  return p;
}

double rds_of(double rv) { return classic().laws().relative_support(classic().laws().cycle_duration(rv)); }

// docs/MODEL.md section 2, the formula DOFs.
double vertical(double rv, double t) {
  const double av = 0.015 * rv;
  return -av + av * std::sin(kTwoPi * (2 * t - 0.35));
}
double lateral(double rv, double t) {
  const double al = rv >= 0.5 ? -0.032 : 0.128 * rv * rv - 0.128 * rv;
  return al * std::sin(kTwoPi * (t - 0.1));
}
double forward(double rv, double t) {
  const double aa = rv >= 0.5 ? -0.021 : 0.084 * rv * rv - 0.084 * rv;
  const double phi = 0.625 - rds_of(rv);
  return aa * std::sin(kTwoPi * (2 * t + 2 * phi));
}
double back_rotation(double rv, double t) {
  const double a1 = rv >= 0.5 ? 2.0 : -8 * rv * rv + 8 * rv;
  return -a1 + a1 * std::sin(kTwoPi * (2 * t - 0.1));
}
double list(double rv, double t) {
  const double a2 = 1.66 * rv;
  if (t < 0.15) return -a2 + a2 * std::cos(kTwoPi * (10.0 / 3.0) * t);
  if (t < 0.5) return -a2 - a2 * std::cos(kTwoPi * (10.0 / 7.0) * (t - 0.15));
  if (t < 0.65) return a2 - a2 * std::cos(kTwoPi * (10.0 / 3.0) * (t - 0.5));
  return a2 + a2 * std::cos(kTwoPi * (10.0 / 7.0) * (t - 0.65));
}
double pelvic_rotation(double rv, double t) { return -4 * rv * std::cos(kTwoPi * t); }
double shoulder(double rv, double t) {
  const double as = 9.88 * rv;
  return 3 - as / 2 - as * std::cos(kTwoPi * t);
}

using Points = std::vector<std::pair<double, double>>;

Points hip_points(double rv) {
  if (rv < 0.5) return {{-0.1, 50 * rv}, {0.5, -30 * rv}, {0.9, 50 * rv}};
  if (rv < 1.3) return {{-0.1, 25}, {0.5, -15}, {0.9, 25}};
  const double s = (rv - 1.3) / 1.7;
  return {{0.2 * s - 0.1, 25 + 5 * s}, {0.5, -15}, {0.9, 25 + 6 * s}};
}
Points knee_points(double rv) {
  if (rv < 0.5) return {{0.17, 3}, {0.4, 3}, {0.75, 140 * rv}, {1, 3}};
  if (rv < 1.3) return {{0.17, 3}, {0.4, 3}, {0.75, 70}, {1, 3}};
  const double s = (rv - 1.3) / 1.7;
  return {{0.17 - 0.05 * s, 3 + 22 * s}, {0.4, 3}, {0.75 - 0.05 * s, 70 - 5 * s}, {1 - 0.03 * s, 3 + 3 * s}};
}
Points ankle_points(double rv) {
  const double rds = rds_of(rv);
  if (rv < 0.5) return {{0, -3}, {0.08, -30 * rv - 3}, {0.5, 22 * rv - 3}, {rds, -34 * rv - 3}, {0.85, -3}};
  if (rv < 1.3) return {{0, -3}, {0.08, -18}, {0.5, 8}, {rds, -20}, {0.85, -3}};
  const double s = (rv - 1.3) / 1.7;
  return {{0, 5 * s - 3}, {0.08, 4 * s - 18}, {0.5 - 0.1 * s, 8 - 3 * s}, {rds, -20 - 8 * s}, {0.85, 5 * s - 3}};
}
Points thorax_points(double rv) {
  return {{0.1, 4.0 / 3.0 * rv}, {0.4, -1.5 * rv}, {0.6, -4.0 / 3.0 * rv}, {0.9, 1.5 * rv}};
}
Points elbow_points(double rv) {
  if (rv < 0.5) return {{0.05, 6 * rv + 3}, {0.5, 34 * rv + 3}, {0.9, 10 * rv + 3}};
  if (rv < 1.3) {
    const double u = (rv - 0.5) / 0.8;
    return {{0.05, 6 + 8 * u}, {0.5 + 0.01 * u, 20 + 24 * u}, {0.9, 8 + 9 * u}};
  }
  const double s = (rv - 1.3) / 1.7;
  return {{0.05, 14 - 6 * s}, {0.51 + 0.04 * s, 44 + 26 * s}, {0.9 - 0.1 * s, 17 - 6 * s}};
}

const std::vector<double> kSpeeds = {0.05, 0.2, 0.35, 0.49, 0.5, 0.7, 1.0, 1.29, 1.3, 1.6, 2.0, 2.5, 3.0};

double eval(Dof d, double rv, double t) { return classic().evaluate(d, rv, rds_of(rv), t); }

double wrap(double t) { return t - std::floor(t); }

}  // namespace

TEST(ClassicPattern, FormulaTrajectoriesEqualModel) {
  struct F { Dof dof; std::function<double(double, double)> f; double tol; };
  const std::vector<F> formulas = {
      {Dof::BodyVertical, vertical, 1e-12},        {Dof::BodyLateral, lateral, 1e-12},
      {Dof::BodyForward, forward, 1e-12},          {Dof::TrunkFlexion, back_rotation, 1e-12},
      {Dof::PelvisObliquity, list, 1e-12},         {Dof::PelvisRotation, pelvic_rotation, 1e-12},
      {Dof::ShoulderFlexion, shoulder, 1e-12}};
  for (const F& f : formulas)
    for (double rv : kSpeeds)
      for (int i = 0; i < 200; ++i) {
        const double t = i / 200.0;
        EXPECT_NEAR(eval(f.dof, rv, t), f.f(rv, t), f.tol) << name(f.dof) << " rv=" << rv << " t=" << t;
      }
  // The pattern has no pelvic tilt.
  EXPECT_EQ(eval(Dof::PelvisTilt, 1.0, 0.3), 0.0);
}

TEST(ClassicPattern, SplineTrajectoriesPassThroughModelControlPoints) {
  struct S { Dof dof; std::function<Points(double)> pts; };
  const std::vector<S> splines = {{Dof::HipFlexion, hip_points},     {Dof::KneeFlexion, knee_points},
                                  {Dof::AnkleFlexion, ankle_points}, {Dof::TrunkRotation, thorax_points},
                                  {Dof::ElbowFlexion, elbow_points}};
  for (const S& s : splines)
    for (double rv : kSpeeds) {
      Points pts = s.pts(rv);
      for (auto& [t, v] : pts) EXPECT_NEAR(eval(s.dof, rv, wrap(t)), v, 1e-9) << name(s.dof) << " rv=" << rv << " t=" << t;
      // Shape preserving: between neighbouring control points the curve stays within their values.
      for (auto& p : pts) p.first = wrap(p.first);
      std::sort(pts.begin(), pts.end());
      for (std::size_t k = 0; k < pts.size(); ++k) {
        const auto a = pts[k];
        auto b = pts[(k + 1) % pts.size()];
        if (k + 1 == pts.size()) b.first += 1.0;
        const double lo = std::min(a.second, b.second) - 1e-9, hi = std::max(a.second, b.second) + 1e-9;
        for (int i = 1; i < 20; ++i) {
          const double t = a.first + (b.first - a.first) * i / 20.0;
          const double v = eval(s.dof, rv, wrap(t));
          EXPECT_GE(v, lo) << name(s.dof) << " rv=" << rv << " t=" << t;
          EXPECT_LE(v, hi) << name(s.dof) << " rv=" << rv << " t=" << t;
        }
      }
    }
}

// Range of a trajectory over the cycle, the scale against which continuity is judged.
double range_of(Dof dof, double rv) {
  double lo = 1e300, hi = -1e300;
  for (int i = 0; i < 400; ++i) {
    const double v = eval(dof, rv, i / 400.0);
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  return std::max(hi - lo, 1e-6);
}

// One-sided difference quotients on both sides of t agree: no jump and no kink. With step h the two
// quotients of a smooth curve differ by about h times its second derivative, which is at most a few
// thousand times its range per cycle squared; a kink makes them differ by the order of the range.
void expect_c1_at(Dof dof, double rv, double t, double range) {
  const double h = 1e-7;
  const double v = eval(dof, rv, t);
  EXPECT_NEAR(eval(dof, rv, wrap(t - h)), v, 1e-5 * range) << name(dof) << " rv=" << rv << " t=" << t;
  EXPECT_NEAR(eval(dof, rv, wrap(t + h)), v, 1e-5 * range) << name(dof) << " rv=" << rv << " t=" << t;
  const double left = (v - eval(dof, rv, wrap(t - h))) / h;
  const double right = (eval(dof, rv, wrap(t + h)) - v) / h;
  EXPECT_NEAR(left, right, 2e-3 * range) << name(dof) << " rv=" << rv << " t=" << t;
}

TEST(ClassicPattern, TrajectoriesArePeriodicAndC1AcrossTheWrap) {
  for (std::size_t d = 0; d < kDofCount; ++d)
    for (double rv : kSpeeds) {
      const Dof dof = static_cast<Dof>(d);
      expect_c1_at(dof, rv, 0.0, range_of(dof, rv));
    }
}

TEST(ClassicPattern, TrajectoriesAreC1EverywhereInTheCycle) {
  for (std::size_t d = 0; d < kDofCount; ++d)
    for (double rv : {0.3, 1.0, 2.0}) {
      const Dof dof = static_cast<Dof>(d);
      const double range = range_of(dof, rv);
      for (int i = 0; i < 1000; ++i) expect_c1_at(dof, rv, i / 1000.0, range);
    }
}

TEST(ClassicPattern, ContinuousAcrossRegimeBoundaries) {
  for (double boundary : {0.5, 1.3}) {
    for (std::size_t d = 0; d < kDofCount; ++d) {
      const Dof dof = static_cast<Dof>(d);
      for (int i = 0; i < 100; ++i) {
        const double t = i / 100.0;
        const double below = eval(dof, boundary - 1e-9, t), above = eval(dof, boundary, t);
        EXPECT_NEAR(below, above, 1e-6) << name(dof) << " at RV=" << boundary << " t=" << t;
      }
    }
  }
}

TEST(ClassicPattern, RegimesSplitAtHalfAndOnePointThree) {
  double x = 0;
  EXPECT_EQ(classic().regime(0.3, &x), 0u);
  EXPECT_EQ(classic().regime(0.5, &x), 1u);
  EXPECT_NEAR(x, 0.0, 1e-12);
  EXPECT_EQ(classic().regime(0.9, &x), 1u);
  EXPECT_NEAR(x, 0.5, 1e-12);  // u = (RV - 0.5) / 0.8
  EXPECT_EQ(classic().regime(2.15, &x), 2u);
  EXPECT_NEAR(x, 0.5, 1e-12);  // s = (RV - 1.3) / 1.7
}

TEST(PatternFile, RefusesBadPatternsNamingTheKey) {
  const std::string good = R"({"format":"agewalk-pattern/1","name":"t",
    "laws":{"stride_coef":1.346,"stride_exp":0.5,"support_slope":0.752,"support_intercept":-0.143,"rv_max":3},
    "regimes":[{"name":"all","upto":3}],
    "trajectories":{"hip_flexion":{"spline":[[[0,10],[0.5,-10]]]}}})";
  EXPECT_NO_THROW(Pattern::from_json_text(good, "t.json"));
  auto refused = [](const std::string& text, const std::string& key) {
    try {
      Pattern::from_json_text(text, "bad.pattern.json");
    } catch (const std::exception& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("bad.pattern.json"), std::string::npos) << what;
      EXPECT_NE(what.find(key), std::string::npos) << what;
      return;
    }
    ADD_FAILURE() << "accepted a bad pattern; expected an error naming " << key;
  };
  std::string s = good;
  refused(std::string(good).replace(good.find("\"hip_flexion\""), 13, "\"hip_flexon\""), "hip_flexon");
  refused(std::string(good).replace(good.find("1.346"), 5, "\"big\""), "laws.stride_coef");
  refused(std::string(good).replace(good.find("\"rv_max\":3"), 10, "\"rv_max\":9"), "laws.rv_max");
  refused(std::string(good).replace(good.find("[[0,10],[0.5,-10]]"), 18, "[[0,10]]"), "trajectories.hip_flexion.spline[0]");
}
