// The normative pattern against the published data it is fitted to.
#include "analysis/normative_fit.h"
#include "analysis/reference_data.h"
#include "engine/builtin_data.h"
#include "engine/pattern.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace agewalk;

namespace {
const std::string kWinter = std::string(AGEWALK_REFERENCE_DIR) + "/winter-table-a1/WinterTableA1.txt";
const std::string kFukuchi = std::string(AGEWALK_REFERENCE_DIR) + "/fukuchi2018/h2a_allspeeds_43subs.csv";
}  // namespace

TEST(WinterStride, OneStrideWithEventsFromTheFootMarkers) {
  const WinterStride w = load_winter_stride(kWinter);
  // Heel strike where the heel marker slows below 0.5 m/s (between file frames 26 and 27, and 96 and 97),
  // toe off where the toe marker passes it (between 69 and 70): stance 61 %, as textbooks have it.
  EXPECT_EQ(w.heel_strike, 25);
  EXPECT_EQ(w.next_heel_strike, 95);
  EXPECT_EQ(w.toe_off, 68);
  EXPECT_NEAR(w.stride_time, 0.989, 0.002);
  EXPECT_NEAR(w.stride_length, 1.420, 0.005);
  EXPECT_NEAR(w.stance_fraction, 0.610, 0.005);
  // Textbook shapes: loading-response knee flexion near 15 % of the cycle, swing peak near 60 deg.
  double lr = 0, swing = 0;
  for (int i = 5; i < 25; ++i) lr = std::max(lr, w.normalised[1][static_cast<std::size_t>(i)]);
  for (int i = 60; i < 85; ++i) swing = std::max(swing, w.normalised[1][static_cast<std::size_t>(i)]);
  EXPECT_NEAR(lr, 16, 3);
  EXPECT_NEAR(swing, 60, 4);
  double hmin = 1e9, hmax = -1e9;
  for (double h : w.normalised[0]) hmin = std::min(hmin, h), hmax = std::max(hmax, h);
  EXPECT_NEAR(hmax - hmin, 42, 4);
}

TEST(NormativePattern, MatchesWintersStride) {
  const WinterStride w = load_winter_stride(kWinter);
  const Pattern p = Pattern::builtin("normative");
  const double rv = w.speed / w.hip_height;
  const double rds = p.laws().relative_support(p.laws().cycle_duration(rv));
  const Dof dofs[3] = {Dof::HipFlexion, Dof::KneeFlexion, Dof::AnkleFlexion};
  for (int k = 0; k < 3; ++k) {
    std::vector<double> model;
    for (int i = 0; i <= 100; ++i) model.push_back(p.evaluate(dofs[k], rv, rds, i / 100.0));
    const double r = correlation(model, w.normalised[static_cast<std::size_t>(k)]);
    const double e = rms_difference(model, w.normalised[static_cast<std::size_t>(k)]);
    EXPECT_GE(r, 0.95) << name(dofs[k]);
    EXPECT_LT(e, 5.0) << name(dofs[k]);
    std::printf("%s vs Winter: r = %.4f, RMS = %.2f deg\n", std::string(name(dofs[k])).c_str(), r, e);
  }
}

TEST(NormativePattern, BuiltInFileIsWhatTheFitComputes) {
  const NormativeFitReport fit = fit_normative_pattern(kWinter, kFukuchi);
  EXPECT_EQ(fit.pattern_json, std::string(builtin::embedded_file("normative.pattern.json")))
      << "data/patterns/normative.pattern.json is stale: rerun `agewalk-cli fit-normative`";
}

TEST(NormativePattern, StrideLawRefittedToYoungAdultsIsShorterThanTheClassic) {
  std::vector<FukuchiTrial> young;
  for (const FukuchiTrial& t : load_fukuchi_table(kFukuchi))
    if (!t.older) young.push_back(t);
  ASSERT_EQ(young.size(), 132u);  // 22 young adults x 6 speeds
  const StrideLawFit fit = fit_stride_law(young);
  EXPECT_NEAR(fit.exponent, 0.50, 0.03);
  EXPECT_NEAR(fit.coef, 1.224, 0.01);
  EXPECT_LT(fit.rms_relative, 0.06);
  // The classic law's stride is about 10 % long for these adults.
  double classic_err = 0;
  for (const FukuchiTrial& t : young) {
    const double rv = t.speed / t.leg_length, rlc = 2 * t.step_length / t.leg_length;
    classic_err += (1.346 * std::sqrt(rv) - rlc) / rlc;
  }
  classic_err /= static_cast<double>(young.size());
  EXPECT_GT(classic_err, 0.07);
  std::printf("stride law, young adults: RLc = %.4f RV^%.4f (RMS %.1f %%); classic law mean error %+.1f %%\n",
              fit.coef, fit.exponent, 100 * fit.rms_relative, 100 * classic_err);
  const Pattern p = Pattern::builtin("normative");
  EXPECT_NEAR(p.laws().stride_coef, fit.coef, 1e-4);
}
