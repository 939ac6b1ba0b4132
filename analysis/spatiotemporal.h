// Spatio-temporal gait measures of a walker, taken the way a gait lab takes them: from footprints and
// gait events over whole strides, not from the model's own laws.
#pragma once

#include "engine/walker.h"

namespace agewalk {

struct SpatioTemporal {
  int strides = 0;
  double speed_mps = 0;           // distance between successive footprints of one foot / time
  double cadence_spm = 0;         // steps per minute
  double stride_length_m = 0;
  // Steps from heel strike to heel strike of the other foot, along the progression: ending on the right foot
  // (left heel to right heel) and on the left; their mean over whole strides is half the stride.
  double step_length_m = 0, step_length_right_m = 0, step_length_left_m = 0;
  double stride_time_s = 0;
  double stance_pct = 0;          // of the cycle, mean of both sides
  double double_support_pct = 0;  // both double-support periods together
  double foot_slip_m = 0;         // largest horizontal travel of a planted heel or toe tip
};

// Walks the walker for warmup + strides right-foot strides at a constant speed, sampling at rate_hz,
// and measures. The walker is advanced in place.
SpatioTemporal measure_spatiotemporal(Walker& walker, double speed_mps, int strides, double rate_hz = 100.0,
                                      int warmup_strides = 1);

// How faithfully the walker realises its personified pattern after the foot lock: RMS over both sides of
// the realised hip, knee and ankle flexion (from the pose) minus the personified pattern's (deg).
struct PatternFidelity {
  double hip_rms_deg = 0, knee_rms_deg = 0, ankle_rms_deg = 0;
};
// Walks `seconds` (after `warmup` s) at a constant speed at 100 Hz.
PatternFidelity measure_pattern_fidelity(Walker& walker, double speed_mps, double seconds = 6.0, double warmup = 3.0);

}  // namespace agewalk
