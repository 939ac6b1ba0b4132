// Inside the model's valid range (SubjectLimits) every metric is physically consistent, at every age.
#include "analysis/study.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

using namespace agewalk;

// (Where a gait would step faster than people walk, SubjectLimits::kCadenceMax, the subject is refused with
// a message instead: only old subjects at the fast end, 66 years and more at 2.5 m/s.)
TEST(ValidRange, EveryMetricIsPhysicallyConsistentAtEveryAgeAndSpeed) {
  using L = SubjectLimits;
  for (double age : {L::kAgeMin, 40.0, 66.0, 79.0, 92.0, L::kAgeMax})
    for (double speed : {L::kSpeedMin, 0.5, 0.8, 1.3, 1.8, L::kSpeedMax}) {
      const std::string at = std::to_string(age) + " y at " + std::to_string(speed) + " m/s";
      GaitMetrics m;
      try {
        m = walk_at(age, speed, "normative", 1.70, 0, 6).metrics;
      } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("times a minute"), std::string::npos) << at << ": " << e.what();
        EXPECT_GE(age, 66.0) << at;
        EXPECT_GE(speed, L::kSpeedMax) << at;
        continue;
      }
      EXPECT_NEAR(m.speed_mps, speed, 0.02 * speed) << at;
      EXPECT_GT(m.step_length_m, 0.1) << at;
      EXPECT_GT(m.stance_pct, 50.0) << at;
      EXPECT_LT(m.stance_pct, 80.0) << at;
      // Two double-support periods, each from one foot's strike to the other's toe off.
      EXPECT_GT(m.double_support_pct, 0.0) << at;
      EXPECT_LE(m.double_support_pct, 2 * (m.stance_pct - 50) + 2.0) << at;
      EXPECT_LT(m.stride_time_cv_pct, 15.0) << at;
    }
}
