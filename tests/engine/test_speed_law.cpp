#include "engine/error.h"
#include "engine/speed_law.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace agewalk;

TEST(SpeedLaw, BohannonAndrewsDecadeMeansAtDecadeMiddles) {
  const SpeedLaw law = SpeedLaw::builtin("bohannon-andrews-2011");
  EXPECT_NEAR(law.speed(25, Sex::Male), 1.358, 1e-12);
  EXPECT_NEAR(law.speed(25, Sex::Female), 1.341, 1e-12);
  EXPECT_NEAR(law.speed(65, Sex::Male), 1.339, 1e-12);
  EXPECT_NEAR(law.speed(75, Sex::Female), 1.132, 1e-12);
  EXPECT_NEAR(law.speed(85, Sex::Male), 0.968, 1e-12);
  EXPECT_NEAR(law.speed(85, Sex::Female), 0.943, 1e-12);
  // Clamped outside the tabulated ages.
  EXPECT_NEAR(law.speed(20, Sex::Female), 1.341, 1e-12);
  EXPECT_NEAR(law.speed(100, Sex::Female), 0.943, 1e-12);
}

TEST(SpeedLaw, BohannonAndrewsIsSmoothAndStaysWithinNeighbouringDecades) {
  const SpeedLaw law = SpeedLaw::builtin("bohannon-andrews-2011");
  double prev = law.speed(20, Sex::Female);
  for (double a = 20.1; a <= 100; a += 0.1) {
    const double v = law.speed(a, Sex::Female);
    EXPECT_LT(std::fabs(v - prev), 0.005) << a;  // no jumps between decades
    prev = v;
  }
  // Monotone cubic: between 65 and 75 it stays between the two decade means.
  for (double a = 65; a <= 75; a += 0.5) {
    EXPECT_LE(law.speed(a, Sex::Male), 1.339 + 1e-12);
    EXPECT_GE(law.speed(a, Sex::Male), 1.262 - 1e-12);
  }
}

TEST(SpeedLaw, ImmsEdholmIsTheSeedsEquationFrom60To99) {
  const SpeedLaw law = SpeedLaw::builtin("imms-edholm-1981");
  EXPECT_NEAR(law.speed(60, Sex::Female), 0.955, 1e-12);
  EXPECT_NEAR(law.speed(99, Sex::Male), 0.4909, 1e-12);
  for (double a = 61; a <= 99; a += 0.5) EXPECT_NEAR(law.speed(a, Sex::Female), 1.669 - 0.0119 * a, 1e-9) << a;
  for (double a = 60; a <= 61; a += 0.1) EXPECT_NEAR(law.speed(a, Sex::Male), 1.669 - 0.0119 * a, 0.002) << a;
  // Joined continuously to young adults.
  EXPECT_NEAR(law.speed(25, Sex::Female), 1.34, 1e-12);
  double prev = law.speed(20, Sex::Male);
  for (double a = 20.1; a < 100; a += 0.1) {
    const double v = law.speed(a, Sex::Male);
    EXPECT_LT(std::fabs(v - prev), 0.004) << a;
    EXPECT_LE(v, prev + 1e-12) << a;
    prev = v;
  }
}

TEST(SpeedLaw, BothLawsAreBuiltInAndBadFilesAreRefused) {
  const auto names = SpeedLaw::builtin_names();
  EXPECT_NE(std::find(names.begin(), names.end(), "imms-edholm-1981"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "bohannon-andrews-2011"), names.end());
  EXPECT_THROW(SpeedLaw::builtin("nope"), LoadError);
  try {
    SpeedLaw::from_json_text(R"({"format":"agewalk-speed-law/1","name":"x","ages":[20,10],"female":[1,1],"male":[1,1]})",
                             "bad.speed-law.json");
    FAIL();
  } catch (const LoadError& e) {
    EXPECT_NE(std::string(e.what()).find("ages[1]"), std::string::npos) << e.what();
  }
}
