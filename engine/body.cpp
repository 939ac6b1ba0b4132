#include "engine/body.h"

#include <cmath>

#include <stdexcept>

namespace agewalk {

Body Body::from_height(double H, double leg_length) {
  if (!(H > 0.3 && H < 3.0)) throw std::invalid_argument("body height must be in (0.3, 3.0) m");
  Body b;
  BodyDimensions& d = b.dims_;
  d.height = H;
  const double default_leg = 0.530 * H;
  d.leg_length = leg_length > 0 ? leg_length : default_leg;
  // A given leg length scales the leg (thigh, shank, ankle height) and keeps the upper body.
  const double k = d.leg_length / default_leg;
  d.thigh = 0.245 * H * k;
  d.shank = 0.246 * H * k;
  d.ankle_height = 0.039 * H * k;
  d.foot_length = 0.152 * H;
  d.foot_width = 0.055 * H;
  // The hip joint centres stand about 0.72 of the pelvis's breadth across its anterior spines apart (Bell,
  // Pedersen & Brand 1990), about 0.10 H; the trochanters, 0.191 H apart (Drillis & Contini), are the hips'
  // breadth as seen. The legs hang from the joint centres, so these set where the feet land (steps about
  // 7-10 cm wide) and how far the pelvis's list lowers and raises the body.
  d.hip_width = 0.10 * H;
  d.pelvis_width = 0.191 * H;
  d.shoulder_height = d.leg_length + (0.818 - 0.530) * H;
  d.shoulder_width = 0.259 * H;
  d.upper_arm = 0.186 * H;
  d.forearm = 0.146 * H;
  d.hand = 0.108 * H;
  d.neck = 0.052 * H;
  d.head = 0.130 * H;

  // HumanoidRoot sits at the mid-point between the hip joints; vl5 a little above it.
  const double vl5_up = 0.05 * H;
  auto& o = b.offset_;
  o[index(Joint::HumanoidRoot)] = {0, 0, 0};
  o[index(Joint::Sacroiliac)] = {0, 0, 0};
  for (int s = 0; s < 2; ++s) {
    const double z = (s == 0 ? -0.5 : 0.5) * d.hip_width;  // left is -Z, right +Z
    const Joint hip = s == 0 ? Joint::LHip : Joint::RHip;
    const Joint knee = s == 0 ? Joint::LKnee : Joint::RKnee;
    const Joint ankle = s == 0 ? Joint::LAnkle : Joint::RAnkle;
    const Joint mid = s == 0 ? Joint::LMidtarsal : Joint::RMidtarsal;
    o[index(hip)] = {0, 0, z};
    o[index(knee)] = {0, -d.thigh, 0};
    o[index(ankle)] = {0, -d.shank, 0};
    o[index(mid)] = {0.5 * d.foot_length, -0.7 * d.ankle_height, 0};
    const Site heel = s == 0 ? Site::LHeel : Site::RHeel;
    const Site toe = s == 0 ? Site::LToe : Site::RToe;
    const Site ball = s == 0 ? Site::LBall : Site::RBall;
    // The heel point: the back end of the heel's rounded sole, an arc about the ankle with the ankle's
    // height as radius, 25 deg behind straight down (the walker rolls the foot on it, see Walker).
    constexpr double kHeelArcRad = 25.0 * 3.141592653589793 / 180.0;
    b.site_parent_[index(heel)] = ankle;
    b.site_offset_[index(heel)] = {-d.ankle_height * std::sin(kHeelArcRad), -d.ankle_height * std::cos(kHeelArcRad), 0};
    // The ball of the foot (metatarsal heads), on the sole under the midtarsal joint, about which the
    // foot turns when the heel rises (so the ball stays where it is on the floor).
    b.site_parent_[index(ball)] = mid;
    b.site_offset_[index(ball)] = {0, -0.3 * d.ankle_height, 0};
    b.site_parent_[index(toe)] = mid;
    b.site_offset_[index(toe)] = {0.25 * d.foot_length, -0.3 * d.ankle_height, 0};
  }
  o[index(Joint::Vl5)] = {0, vl5_up, 0};
  const double shoulder_above_vl5 = d.shoulder_height - d.leg_length - vl5_up;
  o[index(Joint::Skullbase)] = {0, shoulder_above_vl5 + d.neck, 0};
  for (int s = 0; s < 2; ++s) {
    const double z = (s == 0 ? -0.5 : 0.5) * d.shoulder_width;
    const Joint sh = s == 0 ? Joint::LShoulder : Joint::RShoulder;
    const Joint el = s == 0 ? Joint::LElbow : Joint::RElbow;
    const Joint wr = s == 0 ? Joint::LWrist : Joint::RWrist;
    o[index(sh)] = {0, shoulder_above_vl5, z};
    o[index(el)] = {0, -d.upper_arm, 0};
    o[index(wr)] = {0, -d.forearm, 0};
    const Site hand = s == 0 ? Site::LHand : Site::RHand;
    b.site_parent_[index(hand)] = wr;
    b.site_offset_[index(hand)] = {0, -d.hand, 0};
  }
  b.site_parent_[index(Site::HeadTop)] = Joint::Skullbase;
  b.site_offset_[index(Site::HeadTop)] = {0, d.head, 0};
  return b;
}

}  // namespace agewalk
