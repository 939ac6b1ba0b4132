#include "engine/pattern.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace agewalk;

namespace {
const Pattern& classic() {
  static const Pattern p = Pattern::builtin("classic");
  return p;
}
}  // namespace

TEST(GlobalLaws, MatchTheModelAcrossTheWalkingRange) {
  const GlobalLaws& L = classic().laws();
  for (double rv = 0.01; rv <= 3.0 + 1e-12; rv += 0.01) {
    const double rlc = 1.346 * std::sqrt(rv);
    const double dc = rlc / rv;
    const double ds = 0.752 * dc - 0.143;
    EXPECT_NEAR(L.relative_stride(rv), rlc, 1e-9);
    EXPECT_NEAR(L.cycle_duration(rv), dc, 1e-9);
    EXPECT_NEAR(L.support_duration(dc), ds, 1e-9);
    EXPECT_NEAR(L.relative_support(dc), ds / dc, 1e-9);
    EXPECT_NEAR(L.cycle_frequency(rv) * dc, 1.0, 1e-12);
    // f = 1 / Dc = sqrt(RV) / 1.346 = 0.742942 sqrt(RV): the seed's 0.743 is that constant rounded to
    // three digits, so the two agree to its precision (6e-5 relative), not to 1e-9.
    EXPECT_NEAR(L.cycle_frequency(rv), std::sqrt(rv) / 1.346, 1e-9);
    EXPECT_NEAR(L.cycle_frequency(rv) / (0.743 * std::sqrt(rv)), 1.0, 1e-4);
  }
}

TEST(GlobalLaws, WorkedExampleAtRv1) {
  const GlobalLaws& L = classic().laws();
  EXPECT_NEAR(L.cycle_duration(1.0), 1.346, 1e-12);
  EXPECT_NEAR(L.support_duration(1.346), 0.869192, 1e-6);
  EXPECT_NEAR(L.relative_support(1.346), 0.6458, 1e-4);
  EXPECT_NEAR(L.relative_support(L.cycle_duration(0.2)), 0.704, 1e-3);
}

TEST(GlobalLaws, StanceFractionRisesAsSpeedFallsAndDoubleSupportStaysPositive) {
  const GlobalLaws& L = classic().laws();
  double prev = 1.0;
  for (double rv = 0.02; rv <= 3.0 + 1e-12; rv += 0.02) {
    const double rds = L.relative_support(L.cycle_duration(rv));
    EXPECT_LT(rds, prev) << rv;
    const double dc = L.cycle_duration(rv);
    const double dds = L.support_duration(dc) - dc / 2;  // each double support
    EXPECT_GT(dds, 0.0) << rv;
    EXPECT_GT(rds, 0.5) << rv;
    prev = rds;
  }
  EXPECT_NEAR(L.relative_support(L.cycle_duration(3.0)), 0.5680, 1e-4);
}
