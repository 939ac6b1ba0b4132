// The batch path: many walkers posed at once from baked strides.
//
// A walker at a steady speed along a straight line repeats one stride: after its stride trim has settled,
// its realised pose (after the foot lock) is a function of the cycle phase alone, and its root moves on by
// one stride per cycle. WalkCycle bakes that stride once, with the scalar Walker as the reference, into
// flat tables of model-space points (joints, sites, centre of mass) and the sagittal leg angles. Each of the
// stride's four gait phases (double support, single support, twice) has rows of its own, so that a table never
// interpolates across a heel strike or a toe off; the rows are the scalar walker's poses sampled finely
// (`samples` per cycle) and then thinned to those that linear interpolation needs to stay within 0.02 mm
// and 0.002 deg of every sample left out. CrowdBatch then poses any number of walkers, each
// on one of the baked cycles with its own phase and place, in straight loops over structure-of-arrays
// state: a frame of a crowd is a lerp of two table rows per walker, which the compiler vectorises.
//
// What the batch does not do: turns (a path changes the pose with the heading), speed changes (bake the
// new speed) and stride-to-stride variability (baked out: the stride is the mean one).
#pragma once

#include "engine/body.h"
#include "engine/pattern.h"
#include "engine/profile.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace agewalk {

class WalkCycle {
 public:
  // Floats per table row: the 18 joints, 9 sites and the centre of mass (x, y, z each, m, relative to the
  // root's place at the stride's right heel strike), then hip, knee and ankle flexion, right then left (deg:
  // the hip of the thigh relative to the pelvis, the knee's flexion, the foot's dorsiflexion in the shank).
  static constexpr std::size_t kPoints = kJointCount + kSiteCount + 1;
  static constexpr std::size_t kAngles = 6;
  static constexpr std::size_t kFloats = 3 * kPoints + kAngles;

  // Bakes the stride of a body walking a pattern personified by a profile at a speed (m/s) along +x, from
  // `samples` poses per cycle (256-65536). The profile's stride-time variability is left out. Throws
  // std::invalid_argument for a speed or sample count out of range.
  static WalkCycle bake(const Body& body, const Pattern& pattern, const Profile& profile, double speed,
                        int samples = 16384);

  double frequency() const { return frequency_; }        // cycles per second
  double stride() const { return stride_; }              // the root's travel per cycle along +x, m
  double stance_fraction() const { return bounds_[3]; }  // right toe off
  std::size_t rows() const { return phase_.size(); }  // kept

  // The row at a phase in [0, 1): positions relative to the stride's origin, then the angles.
  void sample(double phase, float* out) const;

 private:
  WalkCycle() = default;
  void locate(double phase, std::size_t& row, float& weight) const;
  friend class CrowdBatch;

  std::array<double, 5> bounds_{};  // 0, left toe off, left heel strike, right toe off, 1
  std::array<std::size_t, 4> first_{}, count_{};  // each phase's rows: the first, and how many (both ends in)
  std::vector<float> data_;
  std::vector<double> phase_;  // each row's phase
  double frequency_ = 0, stride_ = 0;
};

// Walkers posed from baked cycles. The cycles must outlive the batch.
class CrowdBatch {
 public:
  // A walker on `cycle` at a phase, its stride origin at (x, z) on the floor; returns its index.
  std::size_t add(const WalkCycle& cycle, double phase, double x, double z);
  std::size_t size() const { return phase_.size(); }

  // Advances every walker's clock by dt (s).
  void step(double dt);
  // Writes walkers [begin, end) into out, WalkCycle::kFloats each (world positions, m, then the angles).
  void pose(std::size_t begin, std::size_t end, float* out) const;
  // Walker i's world positions in double (for checks against the scalar walker), kPoints each.
  void pose_of(std::size_t i, double* out) const;

  double phase(std::size_t i) const { return phase_[i]; }

 private:
  std::vector<const WalkCycle*> cycle_;
  std::vector<double> phase_, rate_, x_, z_, stride_;
  std::vector<std::int64_t> cycles_;  // whole strides walked since the walker was added
};

}  // namespace agewalk
