// The walker: steps a clock at a requested speed and produces, per frame and without allocating, the
// full pose of one subject walking with a pattern personified by a profile.
//
// How the parts fit (docs/MODEL.md section 3):
// - Every DOF except hip flexion follows the normalised requested speed RV = V / Ht.
// - Hip flexion follows the theoretical velocity RV_t of the velocity control loop: the personified
//   stride L'(RV_t) = RLc(RV_t) Ht E'(RV_t) / E(RV_t), where E and E' are the generic and personified
//   foot excursions of the stance leg (forward kinematics from heel strike to toe off), and RV_t solves
//   L'(RV_t) f(RV_t) = V. The personified cycle frequency f' = V / L'(RV_t) drives the phase.
// - The root is carried by the stance leg(s): placed, forward and up, where the stance leg with the
//   pattern's angles puts it over the planted foot, so the body vaults over each stance leg and its height
//   comes from the legs, highest near mid-stance and lowest in double support, where the carry passes
//   smoothly from the trailing foot to the leading one. The feet roll on heel and forefoot rockers
//   without sliding; the swing foot clears the floor.
// - Step-length correction (after Boulic 2003): the hip excursion about its mean is scaled by a gain so
//   that the stance foot, rolling from heel to ball, carries the body exactly one stance's worth of the
//   personified stride (RDs' L') in the sagittal kinematics. What the 3D pose still leaves is taken by a
//   two-bone hip/knee correction that keeps the planted heel or ball on its footprint, faded in before
//   heel strike and out after toe off so that angles never jump.
#pragma once

#include "engine/body.h"
#include "engine/dof.h"
#include "engine/foot_lock.h"
#include "engine/path.h"
#include "engine/pattern.h"
#include "engine/profile.h"

#include <glm/gtc/quaternion.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <random>
#include <vector>

namespace agewalk {

enum GaitEvent : unsigned {
  kRightHeelStrike = 1u << 0,
  kRightToeOff = 1u << 1,
  kLeftHeelStrike = 1u << 2,
  kLeftToeOff = 1u << 3,
};

struct Pose {
  double time = 0;             // s since the walker started
  double phase = 0;            // right leg's cycle phase in [0, 1), 0 = right heel strike
  double speed = 0;            // requested speed, m/s
  double rv = 0;               // normalised requested speed V / Ht
  double rv_theory = 0;        // theoretical velocity of the control loop (drives hip flexion)
  double cycle_frequency = 0;  // personified cycle frequency f', cycles/s (before stride variability)
  double stance_fraction = 0;  // personified relative support RDs'
  double stride_length = 0;    // personified stride V / f', m
  bool speed_saturated = false;  // the requested speed needs RV_t above the pattern's range
  double hip_gain = 1;           // step-length correction applied to the hip excursion

  std::array<std::array<double, kDofCount>, 2> dof{};  // [Side][Dof], personified pattern values
  // [Side][hip, knee, ankle], deg: the sagittal leg angles the pattern asks of the legs before the foot lock
  // (hip relative to the pelvis: the step-length gain applied, plus the pelvic tilt, since the pattern's hip
  // is the thigh's angle from the vertical).
  std::array<std::array<double, 3>, 2> asked{};

  glm::dvec3 root_position{0.0};
  glm::dquat root_rotation{1, 0, 0, 0};
  std::array<glm::dquat, kJointCount> local_rotation{};  // relative to the parent, rest pose = identity
  std::array<glm::dquat, kJointCount> world_rotation{};
  std::array<glm::dvec3, kJointCount> joint_position{};  // world, m
  std::array<glm::dvec3, kSiteCount> site_position{};    // world, m
  std::array<bool, 2> stance{};                          // [Side]
  unsigned events = 0;                                   // GaitEvent bits raised in this frame
  glm::dvec3 com{0.0};                                   // whole-body centre of mass, world, m

  const glm::dvec3& joint(Joint j) const { return joint_position[index(j)]; }
  const glm::dvec3& site(Site s) const { return site_position[index(s)]; }
};

struct Footprint {
  Side side = Side::Right;
  glm::dvec3 ankle{0.0};         // locked ankle position (horizontal), m
  glm::dvec3 heel{0.0}, toe{0.0};  // on the ground at heel strike
  double heel_strike_time = 0;
  double toe_off_time = -1;      // < 0 while the foot is planted
};

// The last footprints, oldest first; fixed capacity so that stepping never allocates.
class FootprintTrail {
 public:
  static constexpr std::size_t kCapacity = 64;
  std::size_t size() const { return count_; }
  const Footprint& operator[](std::size_t i) const { return ring_[(head_ + kCapacity - count_ + i) % kCapacity]; }
  std::size_t total() const { return total_; }  // prints made since start
  void push(const Footprint& f);
  Footprint* last(Side s);

 private:
  std::array<Footprint, kCapacity> ring_{};
  std::size_t head_ = 0, count_ = 0, total_ = 0;
};

// The control loop's answer for one requested speed.
struct GaitSolution {
  double rv = 0, rv_theory = 0;
  double frequency = 0;        // f' (cycles/s)
  double stride_length = 0;    // L' = V / f' (m)
  double stance_fraction = 0;  // RDs'
  double excursion_ratio = 1;  // E' / E at RV_t
  double hip_gain = 1;         // step-length correction of the hip excursion (see Walker)
  bool saturated = false;
};

struct WalkerOptions {
  WalkerOptions() = default;
  explicit WalkerOptions(std::uint32_t walk_seed) : seed(walk_seed) {}
  std::uint32_t seed = 1;      // for the stride-time variability (arrhythmia)
  double start_x = 0, start_z = 0;  // where a walk without a path starts (it goes along +x)
  // A path to follow, and single steps made longer or shorter (numbered from the walker's first step).
  WalkPath path;
  std::vector<StepOverride> steps;
  // Where on the path the walk starts (m along it; below 0 it starts that far before the first point, on
  // the first segment's line).
  double start_progress = 0;
};

class Walker {
 public:
  Walker(const Body& body, const Pattern& pattern, const Profile& profile, WalkerOptions options = {});

  // Advances the clock by dt (s) at the requested speed (m/s; 0 stands still).
  void step(double dt, double speed);
  const Pose& pose() const { return pose_; }
  const FootprintTrail& footprints() const { return prints_; }
  const Body& body() const { return body_; }
  const Pattern& pattern() const { return pattern_; }
  const Profile& profile() const { return profile_; }
  // Replaces the profile; takes effect at the next step (the gait is re-solved).
  void set_profile(const Profile& p);

  // How many times the gait (control loop, compiled pattern, step-length correction) has been solved:
  // once per speed change, and while the stride trim settles.
  std::size_t gait_solves() const { return gait_solves_; }

  // The velocity control loop for a speed, without stepping.
  GaitSolution solve(double speed) const;

  // Distance walked along the path (m), and the path's heading there (rad, 0 = +x, positive to the left).
  double progress() const { return s_; }
  double heading() const { return heading_; }
  const WalkPath& path() const { return options_.path; }
  // The step being taken: 1 from the start to the first heel strike (left), then one more at each heel strike.
  int step_index() const { return step_index_; }

 private:
  void update_gait(double speed);
  void advance(double dt, double boundary);
  void evaluate_dofs();
  void pattern_kinematics();
  // The pattern's pose, then the foot lock (FootLockJob) on it; `plant`: the first frame, the feet planted
  // where the pattern puts them.
  void realise_pose(const std::array<bool, 2>& struck, const std::array<bool, 2>& lifted, bool plant = false);
  void compute_com();
  double step_travel(double gain, double mean) const;
  // The hip gain with which the stance foot carries the root `want` m over one step.
  double hip_gain_for(double want) const;
  // Heel strike with the pattern's pose at a hip gain (see update_gait): the root's height at which the
  // landing foot meets the floor, and how far back (m) the landing leg swings to reach it.
  struct Landing {
    double height = 0, swing_back = 0;
  };
  Landing landing(double gain);
  // The hip gain with which one step travels `want` m, and its landing.
  double step_gain(double want, Landing& landing);
  // The hip gain and landing of step k: the gait's own, or those of its override.
  void step_gait(int k, double& gain, Landing& landing);
  void update_step_gains();
  void blend_step();
  glm::dvec3 forward_dir() const { return {std::cos(heading_), 0.0, -std::sin(heading_)}; }

  Body body_;
  Pattern pattern_;
  Profile profile_;
  WalkerOptions options_;

  // Compiled gait for the current speed.
  bool gait_valid_ = false;
  double gait_speed_ = -1;
  GaitSolution gait_;
  Personification pers_;
  std::array<CompiledTrajectory, kDofCount> traj_{};
  double hip_mean_ = 0;  // mean personified hip flexion over the cycle, deg
  double hip_gain_ = 1;  // this frame's: the gait's, or blended towards a step override's

  // The path: distance walked along it and its heading there.
  double s_ = 0, heading_ = 0;
  double last_right_s_ = 0;
  // Step overrides: the step being taken, cycles completed, and the gains and landing heights of the
  // previous and the current step (blended over the double support between them).
  int step_index_ = 1, cycles_ = 0;
  int gains_for_step_ = -1;
  double gain_prev_ = 1, gain_cur_ = 1;
  Landing landing_prev_, landing_cur_;
  bool override_in_stride_ = false;

  bool started_ = false;
  double last_dt_ = 0;
  std::size_t gait_solves_ = 0;
  double stride_trim_ = 1.0;          // feedback on the step-length correction, see step()
  double stride_trim_target_ = 1.0;
  glm::dvec3 last_right_pivot_{0.0};
  bool have_right_pivot_ = false;
  double last_ratio_ = 1.0;
  bool have_ratio_ = false;
  double stride_factor_ = 1;
  std::mt19937 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  double draw_ = 0;
  bool pending_draw_ = false;

  FootLockState feet_;                         // the foot lock's state between frames
  Landing landing_gait_;                       // heel strike with the pattern's pose at the gait's gain
  Landing landing_now_;                        // that, for this frame's step (see blend_step)
  PatternLegs legs_;                           // the legs as the pattern poses them, this frame

  Pose pose_;
  FootprintTrail prints_;
};

}  // namespace agewalk
