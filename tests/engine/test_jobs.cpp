// The walker's jobs, each on its own: what it computes, that it computes it for a batch as for one, and that
// it refuses inputs that do not fit, writing nothing.
#include "engine/age_model.h"
#include "engine/jobs.h"
#include "engine/spline.h"
#include "engine/walker.h"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include <cmath>
#include <vector>

using namespace agewalk;

namespace {

const Pattern& normative() {
  static const Pattern p = Pattern::builtin("normative");
  return p;
}

}  // namespace

TEST(Jobs, GaitSolveIsTheWalkersControlLoop) {
  const Body body = Body::from_height(1.70);
  const Profile profile = AgeModel::builtin().profile_for(80);
  Walker w(body, normative(), profile);
  for (double v : {0.5, 1.0, 1.3, 2.0}) {
    GaitSolution g;
    ASSERT_TRUE((GaitSolveJob{&body, &normative(), &profile, v, &g}.run()));
    const GaitSolution ref = w.solve(v);
    EXPECT_EQ(g.rv_theory, ref.rv_theory);
    EXPECT_EQ(g.frequency, ref.frequency);
    EXPECT_NEAR(g.stride_length * g.frequency, v, 1e-12);
    // The older profile's reduced hip flexion asks a higher cadence than the generic pattern at the speed.
    GaitSolution generic;
    const Profile identity = Profile::identity();
    GaitSolveJob{&body, &normative(), &identity, v, &generic}.run();
    EXPECT_GT(g.frequency, generic.frequency) << v;
  }
  GaitSolution untouched;
  untouched.frequency = 42;
  EXPECT_FALSE((GaitSolveJob{&body, &normative(), &profile, -1.0, &untouched}.run()));
  EXPECT_EQ(untouched.frequency, 42);
  EXPECT_NE((GaitSolveJob{nullptr, &normative(), &profile, 1.0, &untouched}.validate()).find("required"), std::string::npos);
}

TEST(Jobs, SamplePatternGivesEveryDofOfBothSidesForABatchOfPhases) {
  std::array<CompiledTrajectory, kDofCount> tracks{};
  for (std::size_t d = 0; d < kDofCount; ++d) normative().compile(static_cast<Dof>(d), 1.4, 0.62, tracks[d]);
  Personification pers;
  pers.scale[index(Dof::HipFlexion)] = 0.8;
  pers.offset[index(Dof::KneeFlexion)] = 3.0;
  const std::vector<double> phases = {0.0, 0.1, 0.37, 0.5, 0.99};
  std::vector<DofValues> out(phases.size());
  ASSERT_TRUE((SamplePatternJob{&tracks, &pers, {phases.data(), phases.size()}, {out.data(), out.size()}}.run()));
  for (std::size_t i = 0; i < phases.size(); ++i) {
    EXPECT_DOUBLE_EQ(out[i][0][index(Dof::HipFlexion)], 0.8 * tracks[index(Dof::HipFlexion)](phases[i]));
    EXPECT_DOUBLE_EQ(out[i][0][index(Dof::KneeFlexion)], tracks[index(Dof::KneeFlexion)](phases[i]) + 3.0);
    // The left side runs half a cycle behind; the trunk and pelvis are one for both.
    EXPECT_DOUBLE_EQ(out[i][1][index(Dof::KneeFlexion)], tracks[index(Dof::KneeFlexion)](wrap01(phases[i] + 0.5)) + 3.0);
    EXPECT_EQ(out[i][1][index(Dof::PelvisTilt)], out[i][0][index(Dof::PelvisTilt)]);
  }
  // One at a time, the same.
  DofValues one{};
  ASSERT_TRUE((SamplePatternJob{&tracks, &pers, {&phases[2], 1}, {&one, 1}}.run()));
  EXPECT_EQ(one, out[2]);
  const double bad = 1.0;
  EXPECT_NE((SamplePatternJob{&tracks, &pers, {&bad, 1}, {&one, 1}}.validate()).find("[0, 1)"), std::string::npos);
  EXPECT_NE((SamplePatternJob{&tracks, &pers, {phases.data(), 3}, {out.data(), 2}}.validate()).find("as many"), std::string::npos);
}

TEST(Jobs, ForwardKinematicsKeepsTheBonesAndReproducesTheWalkersPose) {
  const Body body = Body::from_height(1.70);
  // At rest every joint is its parent plus its offset.
  JointRotations rest;
  rest.fill(glm::dquat(1, 0, 0, 0));
  JointRotations world{};
  JointPositions at{};
  const glm::dvec3 root(1, 0.9, -2);
  ASSERT_TRUE((ForwardKinematicsJob{&body, {&root, 1}, {&rest, 1}, {&world, 1}, {&at, 1}}.run()));
  for (std::size_t j = 1; j < kJointCount; ++j)
    EXPECT_LT(glm::length(at[j] - (at[static_cast<std::size_t>(kJointParent[j])] + body.offset(static_cast<Joint>(j)))), 1e-15);
  // Turned any way, the bones keep their lengths.
  JointRotations turned;
  for (std::size_t j = 0; j < kJointCount; ++j)
    turned[j] = glm::angleAxis(0.3 + 0.1 * static_cast<double>(j), glm::normalize(glm::dvec3(1, 0.5 * static_cast<double>(j % 3), -0.7)));
  ASSERT_TRUE((ForwardKinematicsJob{&body, {&root, 1}, {&turned, 1}, {&world, 1}, {&at, 1}}.run()));
  for (std::size_t j = 1; j < kJointCount; ++j)
    EXPECT_NEAR(glm::length(at[j] - at[static_cast<std::size_t>(kJointParent[j])]), glm::length(body.offset(static_cast<Joint>(j))), 1e-12);
  // A walker's pose: its local rotations and root give back its joints, sites and centre of mass, in a batch
  // of three frames as one by one.
  Walker w(body, normative(), AgeModel::builtin().profile_for(25));
  std::vector<glm::dvec3> roots, coms;
  std::vector<JointRotations> locals;
  std::vector<Pose> poses;
  for (int i = 0; i < 150; ++i) {
    w.step(i ? 0.01 : 0.0, 1.3);
    if (i % 50 == 49) poses.push_back(w.pose());
  }
  for (const Pose& p : poses) roots.push_back(p.root_position), locals.push_back(p.local_rotation);
  const std::size_t n = poses.size();
  std::vector<JointRotations> worlds(n);
  std::vector<JointPositions> joints(n);
  std::vector<SitePositions> sites(n);
  coms.resize(n);
  ASSERT_TRUE((ForwardKinematicsJob{&body, {roots.data(), n}, {locals.data(), n}, {worlds.data(), n}, {joints.data(), n}}.run()));
  ASSERT_TRUE((SitesJob{&body, {worlds.data(), n}, {joints.data(), n}, {sites.data(), n}}.run()));
  ASSERT_TRUE((ComJob{&body, {joints.data(), n}, {sites.data(), n}, {coms.data(), n}}.run()));
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < kJointCount; ++j) EXPECT_LT(glm::length(joints[i][j] - poses[i].joint_position[j]), 1e-12);
    for (std::size_t k = 0; k < kSiteCount; ++k) EXPECT_LT(glm::length(sites[i][k] - poses[i].site_position[k]), 1e-12);
    EXPECT_LT(glm::length(coms[i] - poses[i].com), 1e-12);
    // The centre of mass of a walking body: a little above the hips, between the feet sideways.
    EXPECT_GT(coms[i].y, poses[i].joint(Joint::RHip).y);
    EXPECT_LT(coms[i].y, poses[i].joint(Joint::RHip).y + 0.15);
  }
  EXPECT_NE((ComJob{&body, {joints.data(), n}, {sites.data(), n - 1}, {coms.data(), n}}.validate()).find("as many"), std::string::npos);
  EXPECT_FALSE((SitesJob{nullptr, {worlds.data(), n}, {joints.data(), n}, {sites.data(), n}}.run()));
}

namespace {

// A body standing at rest (every joint at its rest rotation), its root `height` m over the floor, as the
// pattern would pose it: the pose and the legs the foot lock takes in.
void stand(const Body& body, double height, Pose& pose, PatternLegs& legs) {
  pose = Pose{};
  pose.local_rotation.fill(glm::dquat(1, 0, 0, 0));
  pose.root_position = glm::dvec3(0, height, 0);
  pose.stance = {true, true};
  pose.phase = 0.1;  // in double support
  pose.stance_fraction = 0.6;
  ASSERT_TRUE((ForwardKinematicsJob{&body, {&pose.root_position, 1}, {&pose.local_rotation, 1}, {&pose.world_rotation, 1},
                                    {&pose.joint_position, 1}}
                   .run()));
  const Joint hips[2] = {Joint::RHip, Joint::LHip}, ankles[2] = {Joint::RAnkle, Joint::LAnkle};
  const Joint knees[2] = {Joint::RKnee, Joint::LKnee};
  for (int s = 0; s < 2; ++s) {
    legs.foot[s] = pose.world_rotation[index(ankles[s])];
    legs.hip[s] = pose.local_rotation[index(hips[s])];
    legs.knee[s] = pose.local_rotation[index(knees[s])];
    legs.ankle[s] = pose.local_rotation[index(ankles[s])];
    legs.leg[s] = glm::length(pose.joint(ankles[s]) - pose.joint(hips[s]));
  }
}

}  // namespace

// The foot lock on its own: a body standing at rest, posed anywhere above the floor, is set down on its feet
// (the lowest point of each foot on the floor, the legs at the pattern's length, just short of straight), and
// frame after frame nothing moves: the feet stay where they were planted. It refuses missing inputs and a
// negative time step, writing nothing.
TEST(Jobs, FootLockSetsAStandingBodyOnItsFeetAndKeepsThemStill) {
  const Body body = Body::from_height(1.70);
  const WalkPath path = WalkPath::straight(0, 0);
  Pose pose;
  PatternLegs legs;
  stand(body, 0.3, pose, legs);
  FootLockState state;
  double progress = 0, heading = 0;
  FootLockJob job;
  job.body = &body, job.path = &path, job.pattern = &legs, job.progress = &progress, job.heading = &heading;
  job.state = &state, job.pose = &pose, job.plant = true;
  ASSERT_EQ(job.validate(), "");
  ASSERT_TRUE(job.run());
  const double straight = body.dims().thigh + body.dims().shank;
  const glm::dvec3 ankle_r = pose.joint(Joint::RAnkle), ankle_l = pose.joint(Joint::LAnkle);
  for (Joint a : {Joint::RAnkle, Joint::LAnkle})
    EXPECT_NEAR(foot_lowest(body, pose.joint(a), pose.world_rotation[index(a)], 0.0), 0.0, 1e-6);
  EXPECT_NEAR(glm::length(ankle_r - pose.joint(Joint::RHip)), straight, 0.005);
  EXPECT_LT(glm::length(ankle_r - pose.joint(Joint::RHip)), straight);
  EXPECT_NEAR(ankle_r.y, body.dims().ankle_height, 0.002);
  const double root = pose.root_position.y;
  job.plant = false;
  job.dt = 0.01;
  for (int i = 0; i < 10; ++i) {
    stand(body, 0.3, pose, legs);  // the pattern poses it the same way each frame
    ASSERT_TRUE(job.run());
    EXPECT_LT(glm::length(pose.joint(Joint::RAnkle) - ankle_r), 1e-9);
    EXPECT_LT(glm::length(pose.joint(Joint::LAnkle) - ankle_l), 1e-9);
    EXPECT_NEAR(pose.root_position.y, root, 1e-9);
  }
  EXPECT_DOUBLE_EQ(progress, 0.0);
  // Refused, and nothing written.
  FootLockJob bad = job;
  bad.dt = -0.01;
  EXPECT_NE(bad.validate().find("dt"), std::string::npos);
  const Pose before = pose;
  EXPECT_FALSE(bad.run());
  bad = job;
  bad.state = nullptr;
  EXPECT_FALSE(bad.validate().empty());
  EXPECT_FALSE(bad.run());
  EXPECT_EQ(pose.root_position, before.root_position);
}
