// Readers for the published gait data the model is calibrated against: Winter's Table A.1 (one adult
// stride, sagittal markers) and the Fukuchi et al. 2018 spatio-temporal table (young and older adults at
// six treadmill speeds).
#pragma once

#include <array>
#include <string>
#include <vector>

namespace agewalk {

// Winter's stride, with sagittal angles computed from the markers (degrees, clinical signs).
struct WinterStride {
  std::vector<double> time;                    // s
  std::vector<double> hip, knee, ankle;        // per frame
  int heel_strike = 0, toe_off = 0, next_heel_strike = 0;  // frames just before each event
  double heel_strike_time = 0, toe_off_time = 0, next_heel_strike_time = 0;  // s, between frames
  double stride_time = 0, stride_length = 0;   // s, m
  double speed = 0;                            // m/s
  double hip_height = 0;                       // mean greater trochanter height, m (the leg length)
  double stance_fraction = 0;
  // The stride from heel strike to heel strike normalised to 0..100 % in 101 samples.
  std::array<std::vector<double>, 3> normalised;  // hip, knee, ankle
};

// Reads the marker table and computes the angles: hip = the thigh's angle from the vertical (the table has
// no pelvis markers, and the greater-trochanter marker moves with the femur, so the rib-cage line is no
// pelvis reference; the pelvis is taken upright), knee = thigh relative to shank, ankle = foot (heel to
// toe marker) relative to the perpendicular of the shank. Events from the heel and toe markers' forward
// velocities: heel strike when the heel marker slows below 0.5 m/s, toe off when the toe marker passes it.
WinterStride load_winter_stride(const std::string& path);

struct FukuchiTrial {
  int subject = 0;
  bool older = false;
  char sex = 'F';
  double age = 0, height = 0, leg_length = 0;
  std::string speed_category;
  double comfortable_speed = 0, speed = 0, step_length = 0, cadence = 0;
};

std::vector<FukuchiTrial> load_fukuchi_table(const std::string& path);

// Least-squares fit of relative stride = a * RV^b on trials (RV = speed / leg length).
struct StrideLawFit {
  double coef = 0, exponent = 0;
  double rms_relative = 0;  // RMS of (model - measured) / measured
  int n = 0;
};
StrideLawFit fit_stride_law(const std::vector<FukuchiTrial>& trials);

}  // namespace agewalk
