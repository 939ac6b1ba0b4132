// A recorded trial: what a gait lab would have after walking a subject over a walkway. Time series of
// the realised kinematics (angles from the pose, not the pattern), gait events detected from the foot
// kinematics, and the engine's own contact state for checking.
#pragma once

#include "engine/joint_angles.h"
#include "engine/subject.h"
#include "engine/walker.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace agewalk {

// The angles a trial records, per frame, in degrees with clinical signs.
enum class Angle : int {
  HipFlexionR = 0, HipFlexionL, KneeFlexionR, KneeFlexionL, AnkleFlexionR, AnkleFlexionL,
  PelvisTilt, PelvisObliquity, PelvisRotation, TrunkRotation,
  ShoulderFlexionR, ShoulderFlexionL, ElbowFlexionR, ElbowFlexionL, TrunkFlexion,
};
inline constexpr std::size_t kAngleCount = 15;
// Column names, as in the curves CSV.
inline constexpr std::array<const char*, kAngleCount> kAngleNames = {
    "hip_flexion_r", "hip_flexion_l", "knee_flexion_r", "knee_flexion_l", "ankle_flexion_r", "ankle_flexion_l",
    "pelvis_tilt", "pelvis_obliquity", "pelvis_rotation", "trunk_rotation",
    "shoulder_flexion_r", "shoulder_flexion_l", "elbow_flexion_r", "elbow_flexion_l", "trunk_flexion"};
constexpr std::size_t index(Angle a) { return static_cast<std::size_t>(a); }
// Side of an angle: 0 right, 1 left, -1 none.
int angle_side(Angle a);


struct GaitEventRecord {
  Side side;
  bool heel_strike;  // else toe off
  int frame;
  double time;
};

struct Trial {
  std::string label;
  double rate = 100;  // Hz
  std::vector<double> time, phase, speed;
  std::array<std::vector<double>, kAngleCount> angle;
  std::vector<glm::dvec3> com;
  // The walking direction per frame (rad about the vertical, 0 = +x, positive to the left): a walker's path
  // heading; empty for a recorded trial, which walks along +x.
  std::vector<double> heading;
  // Joint and site positions per frame (frame-major), and the root transform, for exports.
  std::vector<std::array<glm::dvec3, kJointCount>> joints;
  std::vector<std::array<glm::dvec3, kSiteCount>> sites;
  std::vector<std::array<glm::dquat, kJointCount>> local_rotation;
  std::vector<std::array<bool, 2>> engine_stance;
  std::vector<GaitEventRecord> engine_events;     // from the walker
  std::vector<GaitEventRecord> events;            // detected from the foot kinematics
  // A recorded trial (analysis/lab_subject.h), not a walker's: its joints are the markers' estimates (NaN where
  // unseen; the upper body is not recorded), and every marker is kept per frame for drawing.
  bool recorded = false;
  std::vector<std::vector<glm::dvec3>> markers;
  std::size_t frames() const { return time.size(); }
};

struct RecordOptions {
  int strides = 10;           // right strides recorded after the warm-up
  int warmup_strides = 2;
  double rate = 100;          // Hz
  double duration = 0;        // s; if > 0, record this long (after the same warm-up) instead of counting strides
  std::uint32_t seed = 1;
  double path_start = 0;      // m along the subject's path where the recorded walk starts (with a path)
};

// Walks a resolved subject with a pattern and records the trial.
Trial record_trial(const ResolvedSubject& subject, const Pattern& pattern, const RecordOptions& options);

// Heel strike and toe off from the kinematics alone: the foot is planted while any of its marked points
// (heel, ball or toe tip) is within 10 mm of the ground and moves slower than 0.2 m/s (in any direction).
std::vector<GaitEventRecord> detect_events(const Trial& trial);

// Stride k of a trial, from one detected right heel strike to the next (frames; the last stride when there
// are fewer). Throws std::invalid_argument naming `what` and the subject when it has no complete stride.
struct FrameSpan {
  std::size_t begin = 0, end = 0;
};
FrameSpan right_stride(const Trial& trial, int k, const std::string& what);

}  // namespace agewalk
