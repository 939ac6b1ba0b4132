// The degrees of freedom of the walking pattern: names, units and which ones exist per side.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

namespace agewalk {

enum class Dof : int {
  BodyVertical = 0,  // m, vertical translation of the body about its mean height
  BodyLateral,       // m, lateral translation (pattern sign: + towards the left)
  BodyForward,       // m, forward oscillation about the mean advance V t
  PelvisTilt,        // deg, anterior tilt +
  PelvisObliquity,   // deg, the 1990 model's "list"
  PelvisRotation,    // deg, the 1990 model's pelvic torsion
  TrunkFlexion,      // deg, the 1990 model's forward/backward rotation of the back
  TrunkRotation,     // deg, thorax torsion
  HipFlexion,        // deg, per side
  KneeFlexion,       // deg, per side
  AnkleFlexion,      // deg, per side, dorsiflexion +
  ShoulderFlexion,   // deg, per side
  ElbowFlexion,      // deg, per side
};

inline constexpr std::size_t kDofCount = 13;

inline constexpr std::array<std::string_view, kDofCount> kDofNames = {
    "body_vertical",   "body_lateral",   "body_forward",  "pelvis_tilt",    "pelvis_obliquity",
    "pelvis_rotation", "trunk_flexion",  "trunk_rotation", "hip_flexion",   "knee_flexion",
    "ankle_flexion",   "shoulder_flexion", "elbow_flexion"};

constexpr std::size_t index(Dof d) { return static_cast<std::size_t>(d); }
constexpr std::string_view name(Dof d) { return kDofNames[index(d)]; }

// Sided DOFs exist for the right and the left limb; the left one runs half a cycle behind.
constexpr bool is_sided(Dof d) { return index(d) >= index(Dof::HipFlexion); }
// Translations are in metres, everything else in degrees.
constexpr bool is_translation(Dof d) { return index(d) <= index(Dof::BodyForward); }

inline std::optional<Dof> dof_from_name(std::string_view n) {
  for (std::size_t i = 0; i < kDofCount; ++i)
    if (kDofNames[i] == n) return static_cast<Dof>(i);
  return std::nullopt;
}

enum class Side : int { Right = 0, Left = 1 };

}  // namespace agewalk
