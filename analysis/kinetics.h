// Kinetics from the kinematics alone: ground reaction forces, joint moments and powers, as a gait lab
// would have them from force plates, estimated from the realised motion (after Ren, Jones & Howard 2008,
// J Biomech 41:2750-2759). The total external force is what the whole body's centre of mass needs
// (m (a + g)); a foot alone on the ground carries all of it, and across double support the trailing foot's
// share falls smoothly from what it carried at the other foot's heel strike to nothing at its toe off (the
// smooth transition assumption), the leading foot taking the rest. The centre of pressure runs along each
// stance foot from the heel to the ball by heel off, then on under the toes. Then a bottom-up Newton-Euler
// solution of each leg in the sagittal plane (foot, shank, thigh) gives the joint moments, and moment times
// joint angular velocity the powers; the same solution in the frontal plane (the plane across the walking
// direction, where the pelvis lists and sways and the leg leans) gives the hip's and the knee's abductor
// moments. Everything is per kilogram of body mass: the body's segment fractions
// (Dempster via Winter) scale with it.
#pragma once

#include "analysis/metrics.h"
#include "engine/body.h"
#include "engine/path.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <vector>

namespace agewalk {

inline constexpr double kGravity = 9.80665;  // m/s^2

// One leg segment for inverse dynamics: mass (kg), moment of inertia about its centre of mass (kg m^2) and
// where that centre lies between the proximal (0) and distal (1) end.
struct LegSegment {
  double mass = 0, inertia = 0, com = 0;
};

// The sagittal motion of one leg and the ground force on its foot, sampled at `rate` (Hz); x forward, y up.
// `toe` is the distal end of the foot segment. `force` (N) acts at `cop`; zero while the foot is off the
// ground.
struct LegMotion {
  double rate = 100;
  std::vector<glm::dvec2> hip, knee, ankle, toe, force, cop;
};

// Per frame: the moment acting on the distal segment at its proximal joint (N m, counter-clockwise positive,
// seen with x forward and y up: the ISB test data's convention), and each segment's angular velocity (rad/s).
struct LegDynamics {
  std::vector<double> hip, knee, ankle;
  std::vector<double> thigh_omega, shank_omega, foot_omega;
};

// Bottom-up Newton-Euler: foot, then shank, then thigh. Velocities and accelerations by central differences
// (one-sided at the ends). segments: thigh, shank, foot.
LegDynamics leg_inverse_dynamics(const LegMotion& motion, const std::array<LegSegment, 3>& segments,
                                 double g = kGravity);

// What the kinetics give per frame and over the gait cycle. Forces in body weights, the centre of pressure
// in metres along the foot from the heel, moments in N m/kg (internal: plantarflexor, extensor positive;
// in the frontal plane abductor positive, the knee's being what the literature reports as the external knee
// adduction moment), powers in W/kg (generation positive).
enum class Kinetic : int {
  GrfVerticalR = 0, GrfVerticalL, GrfApR, GrfApL, GrfMlR, GrfMlL, CopXR, CopXL,
  AnkleMomentR, AnkleMomentL, KneeMomentR, KneeMomentL, HipMomentR, HipMomentL,
  AnklePowerR, AnklePowerL, KneePowerR, KneePowerL, HipPowerR, HipPowerL,
  HipAbductorMomentR, HipAbductorMomentL, KneeAbductorMomentR, KneeAbductorMomentL,  // frontal plane
};
inline constexpr std::size_t kKineticCount = 24;
inline constexpr std::array<const char*, kKineticCount> kKineticNames = {
    "grf_vertical_r", "grf_vertical_l", "grf_ap_r", "grf_ap_l", "grf_ml_r", "grf_ml_l", "cop_x_r", "cop_x_l",
    "ankle_moment_r", "ankle_moment_l", "knee_moment_r", "knee_moment_l", "hip_moment_r", "hip_moment_l",
    "ankle_power_r", "ankle_power_l", "knee_power_r", "knee_power_l", "hip_power_r", "hip_power_l",
    "hip_abductor_moment_r", "hip_abductor_moment_l", "knee_abductor_moment_r", "knee_abductor_moment_l"};
constexpr std::size_t index(Kinetic k) { return static_cast<std::size_t>(k); }
// The right-side entry of a quantity and its left-side twin.
constexpr Kinetic left_of(Kinetic right) { return static_cast<Kinetic>(static_cast<int>(right) + 1); }

struct Kinetics {
  std::array<std::vector<double>, kKineticCount> frame;  // per frame of the trial
  // Per frame, both feet together (body weights): vertical, fore-aft (+ forward), mediolateral (+ right).
  std::vector<double> total_vertical, total_ap, total_ml;
  std::array<CycleCurve, kKineticCount> curve;           // over each side's own gait cycle
  // Per side (0 right, 1 left) and frame: where the foot's force acts, on the floor (world m; the origin
  // while the foot is off the ground).
  std::array<std::vector<glm::dvec3>, 2> cop;
  // Per frame, the walking direction the fore-aft and mediolateral forces are taken along (rad about the
  // vertical, 0 = +x, positive to the left, as WalkPath::heading); empty: +x throughout.
  std::vector<double> heading;
};

// A foot's force in the world (body weights; x, up, z), from its fore-aft and mediolateral components.
glm::dvec3 world_force(const Kinetics& k, std::size_t side, std::size_t frame);

// Positions are low-pass filtered before they are differentiated, as a gait lab filters its marker data
// (Winter 2009, section 3.4.4: a fourth-order zero-lag Butterworth at about 6 Hz for walking); 0 = not at all.
struct KineticsOptions {
  double cutoff_hz = 6.0;
};

// The kinetics of a recorded trial, with the segment fractions of `mass` (the walker's own by default).
Kinetics compute_kinetics(const Trial& trial, const SegmentMass& mass = {}, const KineticsOptions& options = {});
// The kinetics of a walk along a path: solved on the walk straightened by the path's coordinates (so that
// the sagittal and frontal planes are the walk's own; a planted foot keeps still in them), the forces taken
// along and across the path, and the centres of pressure put back on the floor. Left out: the sideways force
// that turns the body, m v^2 / r (about 0.1 body weights at 1.3 m/s on a 1.5 m turn).
Kinetics compute_kinetics(const Trial& trial, const WalkPath& path, const SegmentMass& mass = {},
                          const KineticsOptions& options = {});

// A fourth-order zero-lag low-pass (second-order Butterworth run forward and back, its cutoff corrected for
// the double pass); the series is returned unchanged for cutoff_hz <= 0 or at or above half the rate.
template <class T>
std::vector<T> low_pass(const std::vector<T>& x, double rate, double cutoff_hz);

// The kinetic metrics (see metric_table.cpp for their definitions) from the kinetics of a trial whose
// spatio-temporal metrics are already in `m`.
void kinetic_metrics(const Trial& trial, const Kinetics& k, GaitMetrics& m);

}  // namespace agewalk
