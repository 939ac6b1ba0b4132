// The foot lock as a job (see jobs.h for the pattern): from the pattern's pose of a frame, the realised
// pose after the feet are locked to the floor. The stance foot rolls on its rockers without sliding, the
// root is carried (forward and up) by the stance legs, a leg IK keeps each planted foot on its footprint,
// and the swing leg clears the floor and lands. Unlike the stateless jobs it keeps state between frames
// (where each foot is planted and how it rolls): the caller owns it, one FootLockState per walker, and hands
// it in each frame. The Walker orchestrates it after the pattern's forward kinematics and before the centre
// of mass (docs/ENGINE.md).
#pragma once

#include "engine/body.h"
#include "engine/path.h"

#include <glm/gtc/quaternion.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <string>

namespace agewalk {

struct Pose;

// The stance foot: it lands on its heel (or forefoot), rolls on the heel to flat, then on the forefoot
// with the toes flat on the floor (see ankle_over_floor), and late in stance, with the heel high, on to the
// tip of the toes (the toe rocker: the ball lifts). Rolling, not sliding: the ankle's place is a function of
// the pitch and the toe roll alone; the foot keeps the yaw it landed with.
struct FootLock {
  bool ball = false;               // rolling on the forefoot, else on the heel
  glm::dvec3 pivot{0.0};           // the point of the floor under the ankle when the foot is flat
  glm::dvec3 heading{1, 0, 0};     // horizontal forward direction of the foot
  glm::dquat landing{1, 0, 0, 0};  // foot orientation at heel strike
  double landing_pitch = 0;        // its pitch, deg (toe up +)
  double pitch = 0;                // this frame's pitch, deg
  double toe_bend = 0;             // this frame's midtarsal bend, deg
  double toe_roll = 0;             // this frame's toe roll: the toes pitched down from flat about their tip, deg
  glm::dquat foot{1, 0, 0, 0};     // this frame's stance foot orientation
  glm::dvec3 ankle{0.0};           // this frame's stance ankle position
  // Joint corrections at toe off, faded out early in swing (local hip and ankle rotations, knee deg).
  glm::dquat lift_hip{1, 0, 0, 0}, lift_knee{1, 0, 0, 0}, lift_ankle{1, 0, 0, 0};
  double lift_toe_bend = 0, lift_toe_roll = 0;
  bool solved = false;             // stance_foot ran this frame
  double carry_offset = 0;         // root disagreement with the trailing foot when this one took over
  bool carry_offset_set = false;
  double path_heading = 0;         // the path's heading when the foot landed, rad
};

// What the foot lock keeps between frames, for one walker.
struct FootLockState {
  std::array<FootLock, 2> feet{};  // [Side]
  double legs_height = 0;          // root height the stance legs give, last frame
  double exit_offset = 0;          // root height below the leading leg's at the end of double support
  int exit_lead = -1;              // which leg led that double support
};

// The legs as the pattern poses them this frame (the by-products of the pattern's forward kinematics).
struct PatternLegs {
  std::array<glm::dquat, 2> foot{};   // world foot orientation
  std::array<glm::dquat, 2> hip{};    // local hip rotation
  std::array<glm::dquat, 2> knee{};   // local knee rotation
  std::array<glm::dquat, 2> ankle{};  // local ankle rotation
  std::array<double, 2> leg{};        // hip-to-ankle distance, m
  double vertical = 0;                // the pattern's own vertical translation, m
};

// The foot's geometry on the floor (sagittal, in the frame of its heading): where the ankle is relative to
// the point of the floor under it at foot flat, for a pitch (deg, toe up +), after the heel and forefoot
// rockers (see foot_lock.cpp).
glm::dvec2 ankle_over_floor(const Body& body, double pitch);
// The lowest point of a foot (m, world height) with the ankle at `ankle`, oriented `foot`, its toes bent by
// `toe_bend` deg at the midtarsal joint.
double foot_lowest(const Body& body, const glm::dvec3& ankle, const glm::dquat& foot, double toe_bend);
// The hip-to-ankle distance of a leg with the knee bent the least it lands with (m).
double landing_leg_length(const Body& body);
// How far back along `ahead` (horizontal, unit) an ankle at `hip_to_ankle` from the hip must move, keeping
// its height and its sideways place, to be within `reach` of the hip (m; 0 when it is, or when no such place
// exists or it is not ahead of the hip): how far the landing leg swings back on its hip.
double swing_back_to_reach(const glm::dvec3& hip_to_ankle, const glm::dvec3& ahead, double reach);

// One frame of the foot lock for one walker.
struct FootLockJob {
  const Body* body = nullptr;
  const WalkPath* path = nullptr;
  const PatternLegs* pattern = nullptr;  // the legs as the pattern poses them this frame
  double landing_height = 0;  // root height at which the landing leg, at the pattern's angles, meets the floor
  double dt = 0;              // the frame's time step, s (>= 0)
  std::array<bool, 2> struck{}, lifted{};  // [Side]: a heel strike, a toe off in this frame
  bool plant = false;         // the first frame: both feet planted where the pattern puts them
  double* progress = nullptr;  // in and out: the distance walked along the path, m
  double* heading = nullptr;   // in and out: the path's heading at the progress, rad (the carry's direction)
  FootLockState* state = nullptr;  // in and out
  // In: the pattern's pose (phase, stance, speed, stance fraction, DOFs, local and world rotations, joint
  // positions, root). Out: the realised pose (root, legs, joints, sites).
  Pose* pose = nullptr;
  std::string validate() const;
  bool run() const;
};

}  // namespace agewalk
