#include "analysis/spatiotemporal.h"
#include "analysis/metrics.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace agewalk;

TEST(SpatioTemporal, MeasuresTheClassicLawsFromFootprintsAndEvents) {
  const double h = 1.75, v = 1.2, ht = 0.530 * h, rv = v / ht;
  Walker w(Body::from_height(h), Pattern::builtin("classic"), Profile::identity());
  const SpatioTemporal m = measure_spatiotemporal(w, v, 10);
  EXPECT_EQ(m.strides, 10);
  EXPECT_NEAR(m.speed_mps, v, 0.01 * v);
  EXPECT_NEAR(m.cadence_spm, 120 * 0.743 * std::sqrt(rv), 0.5);
  EXPECT_NEAR(m.stride_length_m, 1.346 * std::sqrt(rv) * ht, 0.01);
  // Steps measured heel strike to heel strike of the other foot: over whole strides their mean is half the
  // stride; each side's, measured on its own, is too for this symmetric gait (a limp would part them).
  EXPECT_NEAR(m.step_length_m, m.stride_length_m / 2, 1e-9);
  EXPECT_NEAR(m.step_length_right_m, m.stride_length_m / 2, 0.005);
  EXPECT_NEAR(m.step_length_left_m, m.stride_length_m / 2, 0.005);
  EXPECT_GT(m.step_length_right_m, 0.3);
  EXPECT_GT(m.step_length_left_m, 0.3);
  const double dc = 1.346 / std::sqrt(rv);
  EXPECT_NEAR(m.stance_pct, 100 * (0.752 * dc - 0.143) / dc, 1.0);
  // Measured from the events of both feet; for a symmetric gait it comes out as 2 (stance - 50 %).
  EXPECT_NEAR(m.double_support_pct, 2 * (100 * (0.752 * dc - 0.143) / dc - 50), 2.0);
  EXPECT_LT(m.foot_slip_m, 0.01);
}

// Cycle curves run from heel strike to heel strike at the events' own times. A recorded trial's events can
// fall exactly on a frame: the 100 % sample then reads the closing strike's frame alone, so that a gap (NaN)
// in the frame after it does not spoil the curve.
TEST(CycleCurves, ASampleOnAFrameDoesNotReadTheNextOne) {
  agewalk::Trial t;
  t.rate = 100;
  for (int f = 0; f < 200; ++f) t.time.push_back(f / 100.0);
  t.events = {{agewalk::Side::Right, true, 50, 0.50}, {agewalk::Side::Right, true, 150, 1.50}};
  std::vector<double> y(200);
  for (int f = 0; f < 200; ++f) y[static_cast<std::size_t>(f)] = f;
  y[151] = std::nan("");
  const agewalk::CycleCurve c = agewalk::normalise_series(t, y, agewalk::Side::Right);
  ASSERT_EQ(c.strides, 1);
  EXPECT_DOUBLE_EQ(c.mean[0], 50.0);
  EXPECT_DOUBLE_EQ(c.mean[50], 100.0);
  EXPECT_DOUBLE_EQ(c.mean[100], 150.0);
  // Strikes on frames whose times are not exact in binary (0.01 and 0.82 s): the last sample is the closing
  // strike's own time, not one rounding step past it into the gap.
  t.events = {{agewalk::Side::Right, true, 1, t.time[1]}, {agewalk::Side::Right, true, 82, t.time[82]}};
  y[83] = std::nan("");
  const agewalk::CycleCurve r = agewalk::normalise_series(t, y, agewalk::Side::Right);
  EXPECT_DOUBLE_EQ(r.mean[100], 82.0);
  t.events = {{agewalk::Side::Right, true, 50, 0.50}, {agewalk::Side::Right, true, 150, 1.50}};
  // Between frames, an event's own time: a strike dated 2.5 ms before its frame starts the curve there.
  t.events[0].time = 0.4975;
  const agewalk::CycleCurve d = agewalk::normalise_series(t, y, agewalk::Side::Right);
  EXPECT_NEAR(d.mean[0], 49.75, 1e-9);
}
