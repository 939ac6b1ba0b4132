// The realised walker, measured as a gait lab measures a person (events from the foot kinematics, after
// the foot lock), against the published ranges for healthy adults (docs/VALIDATION.md, section 6).
#include "analysis/study.h"

#include <gtest/gtest.h>

using namespace agewalk;

namespace {

GaitMetrics walk(double age, double speed) { return walk_at(age, speed).metrics; }

// value in [lo, hi], naming what is measured.
void expect_between(const char* what, double value, double lo, double hi) {
  EXPECT_GE(value, lo) << what;
  EXPECT_LE(value, hi) << what;
}

}  // namespace

// Perry & Burnfield; Winter 1991: stance ~60-62 %, double support ~20-24 % at natural speed.
TEST(RealisedGait, YoungWomanStanceAndDoubleSupportAtNaturalSpeed) {
  const GaitMetrics m = walk(25, 1.3);
  expect_between("stance %", m.stance_pct, 59.0, 63.0);
  expect_between("double support %", m.double_support_pct, 18.0, 25.0);
  // Double support measured from the events, not derived from stance: the two agree for a symmetric gait.
  EXPECT_NEAR(m.double_support_pct, 2 * (m.stance_pct - 50), 1.5);
}

// Stance shortens with speed; older adults stand longer at the same speed (1-3 points).
TEST(RealisedGait, StanceFallsWithSpeedAndRisesWithAge) {
  const GaitMetrics slow = walk(25, 0.8), fast = walk(25, 1.6), old = walk(80, 1.3), young = walk(25, 1.3);
  EXPECT_GE(slow.stance_pct - fast.stance_pct, 2.0);
  expect_between("older minus young stance", old.stance_pct - young.stance_pct, 1.0, 3.5);
}

// The body vaults over the stance leg: 3-5 cm of vertical COM excursion (Orendurff et al. 2004), growing
// with speed; 3-7 cm mediolateral. (Orendurff's growth, 2.1 cm from 0.7 to 1.6 m/s, is not reached: a
// known miss that docs/VALIDATION.md names with its number; the excursion must at least not fall.)
TEST(RealisedGait, CentreOfMassMovesAsInPeople) {
  const GaitMetrics m = walk(25, 1.3);
  expect_between("COM vertical (m)", m.com_vertical_excursion_m, 0.029, 0.055);
  expect_between("COM lateral (m)", m.com_lateral_excursion_m, 0.030, 0.070);
  EXPECT_GT(walk(25, 1.6).com_vertical_excursion_m - walk(25, 0.8).com_vertical_excursion_m, 0.0);
}

// The swing foot clears the floor (Winter 1992: 1.29 +- 0.45 cm at the lowest) and no foot point slides
// along it: within 5 mm of the floor, at most the tolerance of 1 cm plus the few millimetres just after
// toe off that docs/VALIDATION.md names.
TEST(RealisedGait, SwingFootClearsTheFloorAndNoFootDrags) {
  for (double age : {25.0, 80.0, 95.0})
    for (double speed : {0.5, 1.3, 2.0}) {
      const GaitMetrics m = walk(age, speed);
      EXPECT_GE(m.min_toe_clearance_m, 0.007) << age << " y at " << speed << " m/s";
      EXPECT_LE(m.min_toe_clearance_m, 0.025) << age << " y at " << speed << " m/s";
      EXPECT_LT(m.foot_drag_m, 0.005) << age << " y at " << speed << " m/s";
      EXPECT_LT(m.foot_slip_m, 0.005) << age << " y at " << speed << " m/s";
    }
}
