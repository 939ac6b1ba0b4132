// The body: an H-Anim LOA1 skeleton (18 joints) sized from body height with Winter's segment
// fractions, and Dempster's segment masses and centres of mass (via Winter) for the whole-body COM.
#pragma once

#include <glm/vec3.hpp>

#include <array>
#include <cstddef>
#include <string_view>

namespace agewalk {

enum class Joint : int {
  HumanoidRoot = 0, Sacroiliac,
  LHip, LKnee, LAnkle, LMidtarsal,
  RHip, RKnee, RAnkle, RMidtarsal,
  Vl5, Skullbase,
  LShoulder, LElbow, LWrist,
  RShoulder, RElbow, RWrist,
};
inline constexpr std::size_t kJointCount = 18;
inline constexpr std::array<std::string_view, kJointCount> kJointNames = {
    "HumanoidRoot", "sacroiliac", "l_hip", "l_knee", "l_ankle", "l_midtarsal", "r_hip", "r_knee", "r_ankle",
    "r_midtarsal", "vl5", "skullbase", "l_shoulder", "l_elbow", "l_wrist", "r_shoulder", "r_elbow", "r_wrist"};
// Parent of each joint (-1 for the root); parents always come before their children.
inline constexpr std::array<int, kJointCount> kJointParent = {-1, 0, 1, 2, 3, 4, 1, 6, 7, 8, 0, 10, 10, 12, 13, 10, 15, 16};

// Points that are not joints: heels, balls of the feet (the forefoot pivot), toe tips, head top, hand tips.
enum class Site : int { LHeel = 0, LBall, LToe, RHeel, RBall, RToe, HeadTop, LHand, RHand };
inline constexpr std::size_t kSiteCount = 9;
inline constexpr std::array<std::string_view, kSiteCount> kSiteNames = {
    "l_heel", "l_ball", "l_toe", "r_heel", "r_ball", "r_toe", "head_top", "l_hand", "r_hand"};

constexpr std::size_t index(Joint j) { return static_cast<std::size_t>(j); }
constexpr std::size_t index(Site s) { return static_cast<std::size_t>(s); }

// Segment lengths in metres. Fractions of height H after Winter (Drillis & Contini).
struct BodyDimensions {
  double height = 1.75;
  double leg_length = 0;  // hip joint height, the model's normaliser Ht
  double thigh = 0, shank = 0, ankle_height = 0;
  double foot_length = 0, foot_width = 0;
  double hip_width = 0;     // between the hip joint centres
  double pelvis_width = 0;  // across the greater trochanters: the body's breadth at the hips, as drawn
  double shoulder_height = 0, shoulder_width = 0;
  double upper_arm = 0, forearm = 0, hand = 0, neck = 0, head = 0;
};

// Dempster (via Winter) mass fractions and COM positions from the proximal end; they sum to 1.
struct SegmentMass {
  double thigh = 0.100, shank = 0.0465, foot = 0.0145;
  double upper_arm = 0.028, forearm = 0.016, hand = 0.006;
  double head_neck = 0.081, trunk = 0.497;
  double thigh_com = 0.433, shank_com = 0.433, foot_com = 0.500;
  double upper_arm_com = 0.436, forearm_com = 0.430, hand_com = 0.506, trunk_com = 0.50;
  // Radii of gyration about the segment's centre of mass, fractions of its length (Winter, Table 4.1).
  double thigh_gyration = 0.323, shank_gyration = 0.302, foot_gyration = 0.475;
};

class Body {
 public:
  // height in m; leg_length in m, or 0 for the default 0.530 H (hip joint height, Winter).
  static Body from_height(double height, double leg_length = 0.0);

  const BodyDimensions& dims() const { return dims_; }
  const SegmentMass& mass() const { return mass_; }
  double leg_length() const { return dims_.leg_length; }
  // Rest-pose offset of a joint from its parent (parent frame, metres; X forward, Y up, Z right).
  const glm::dvec3& offset(Joint j) const { return offset_[index(j)]; }
  const glm::dvec3& site_offset(Site s) const { return site_offset_[index(s)]; }
  Joint site_parent(Site s) const { return site_parent_[index(s)]; }

 private:
  BodyDimensions dims_;
  SegmentMass mass_;
  std::array<glm::dvec3, kJointCount> offset_{};
  std::array<glm::dvec3, kSiteCount> site_offset_{};
  std::array<Joint, kSiteCount> site_parent_{};
};

}  // namespace agewalk
