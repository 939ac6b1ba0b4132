#include "engine/body.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

using namespace agewalk;

TEST(Body, HAnimLoa1SkeletonHas18JointsWithParentsFirst) {
  EXPECT_EQ(kJointCount, 18u);
  std::set<std::string> names(kJointNames.begin(), kJointNames.end());
  for (const char* n : {"HumanoidRoot", "sacroiliac", "l_hip", "l_knee", "l_ankle", "l_midtarsal", "r_hip", "r_knee",
                        "r_ankle", "r_midtarsal", "vl5", "skullbase", "l_shoulder", "l_elbow", "l_wrist",
                        "r_shoulder", "r_elbow", "r_wrist"})
    EXPECT_TRUE(names.count(n)) << n;
  EXPECT_EQ(kJointParent[0], -1);
  for (std::size_t j = 1; j < kJointCount; ++j) EXPECT_LT(kJointParent[j], static_cast<int>(j));
  EXPECT_EQ(kJointNames[kJointParent[index(Joint::RKnee)]], "r_hip");
  EXPECT_EQ(kJointNames[kJointParent[index(Joint::LWrist)]], "l_elbow");
  EXPECT_EQ(kJointNames[kJointParent[index(Joint::Skullbase)]], "vl5");
}

TEST(Body, SegmentLengthsAreWintersFractionsOfHeight) {
  const Body b = Body::from_height(1.80);
  const BodyDimensions& d = b.dims();
  EXPECT_NEAR(d.leg_length, 0.530 * 1.80, 1e-12);
  EXPECT_NEAR(d.thigh, 0.245 * 1.80, 1e-12);
  EXPECT_NEAR(d.shank, 0.246 * 1.80, 1e-12);
  EXPECT_NEAR(d.ankle_height, 0.039 * 1.80, 1e-12);
  EXPECT_NEAR(d.thigh + d.shank + d.ankle_height, d.leg_length, 1e-12);
  EXPECT_NEAR(d.foot_length, 0.152 * 1.80, 1e-12);
  EXPECT_NEAR(d.hip_width, 0.10 * 1.80, 1e-12);
  EXPECT_NEAR(d.pelvis_width, 0.191 * 1.80, 1e-12);
  EXPECT_NEAR(d.shoulder_height, 0.818 * 1.80, 1e-12);
  EXPECT_NEAR(d.shoulder_width, 0.259 * 1.80, 1e-12);
  EXPECT_NEAR(d.upper_arm, 0.186 * 1.80, 1e-12);
  EXPECT_NEAR(d.forearm, 0.146 * 1.80, 1e-12);
  EXPECT_NEAR(d.hand, 0.108 * 1.80, 1e-12);
  // Rest pose: the hip joint centres are 0.10 H apart (Bell et al. 1990), the shoulders 0.259 H.
  EXPECT_NEAR(b.offset(Joint::RHip).z - b.offset(Joint::LHip).z, 0.10 * 1.80, 1e-12);
  EXPECT_NEAR(b.offset(Joint::RShoulder).z - b.offset(Joint::LShoulder).z, 0.259 * 1.80, 1e-12);
}

TEST(Body, GivenLegLengthScalesTheLeg) {
  const Body b = Body::from_height(1.70, 0.95);
  EXPECT_NEAR(b.dims().leg_length, 0.95, 1e-12);
  EXPECT_NEAR(b.dims().thigh + b.dims().shank + b.dims().ankle_height, 0.95, 1e-12);
  EXPECT_NEAR(b.dims().shoulder_height, 0.95 + (0.818 - 0.530) * 1.70, 1e-12);
}

TEST(Body, DempsterMassFractionsSumToOne) {
  const SegmentMass m;
  const double sum = 2 * (m.thigh + m.shank + m.foot + m.upper_arm + m.forearm + m.hand) + m.head_neck + m.trunk;
  EXPECT_NEAR(sum, 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(m.thigh, 0.100);
  EXPECT_DOUBLE_EQ(m.shank_com, 0.433);
  EXPECT_DOUBLE_EQ(m.hand_com, 0.506);
}
