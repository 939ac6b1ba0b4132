// The batch path against the scalar walker it is baked from: the same joints, sites, centre of mass and
// sagittal leg angles, to 0.1 mm and 0.01 deg, frame after frame for ten seconds of walking.
#include "engine/age_model.h"
#include "engine/joint_angles.h"
#include "engine/walk_cycle.h"
#include "engine/walker.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

using namespace agewalk;

namespace {

Profile without_variability(const Profile& p) {
  std::vector<ProfileKey> keys = p.keys();
  for (ProfileKey& k : keys) k.values.stride_time_cv = 0;
  Profile out = p;
  out.set_keys(keys);
  return out;
}

struct Worst {
  double position = 0, angle = 0;
};

// The scalar walker, warmed up for 8 s, and a batch walker started at its phase and place, stepped together
// at 100 Hz for 10 s.
Worst compare(double age, double height, double speed, const char* pattern_name) {
  const Body body = Body::from_height(height);
  const Pattern pattern = Pattern::builtin(pattern_name);
  const Profile profile = without_variability(AgeModel::builtin().profile_for(age));
  const WalkCycle cycle = WalkCycle::bake(body, pattern, profile, speed);
  Walker w(body, pattern, profile);
  for (int i = 0; i < 800; ++i) w.step(i ? 0.01 : 0.0, speed);
  CrowdBatch batch;
  std::vector<float> row(WalkCycle::kFloats);
  cycle.sample(w.pose().phase, row.data());
  batch.add(cycle, w.pose().phase, w.pose().root_position.x - row[0], 0.0);
  Worst worst;
  std::vector<double> got(3 * WalkCycle::kPoints);
  std::vector<float> all(WalkCycle::kFloats);
  for (int i = 0; i < 1000; ++i) {
    w.step(0.01, speed);
    batch.step(0.01);
    const Pose& P = w.pose();
    EXPECT_NEAR(batch.phase(0), P.phase, 1e-9);
    batch.pose_of(0, got.data());
    std::size_t k = 0;
    auto check = [&](const glm::dvec3& p) {
      worst.position = std::max({worst.position, std::fabs(got[k] - p.x), std::fabs(got[k + 1] - p.y), std::fabs(got[k + 2] - p.z)});
      k += 3;
    };
    for (const glm::dvec3& p : P.joint_position) check(p);
    for (const glm::dvec3& p : P.site_position) check(p);
    check(P.com);
    batch.pose(0, 1, all.data());
    const float* a = &all[3 * WalkCycle::kPoints];
    const auto& lr = P.local_rotation;
    const double want[6] = {flexion_down(lr[index(Joint::RHip)]), -flexion_down(lr[index(Joint::RKnee)]),
                            foot_angle(lr[index(Joint::RAnkle)]), flexion_down(lr[index(Joint::LHip)]),
                            -flexion_down(lr[index(Joint::LKnee)]), foot_angle(lr[index(Joint::LAnkle)])};
    for (int j = 0; j < 6; ++j) worst.angle = std::max(worst.angle, std::fabs(a[j] - want[j]));
    // The float output is the double one rounded.
    EXPECT_NEAR(all[3 * index(Joint::RAnkle)], got[3 * index(Joint::RAnkle)], 1e-5);
  }
  return worst;
}

}  // namespace

TEST(WalkCycle, TheBatchPosesAsTheScalarWalkerDoes) {
  for (const auto& [age, height, speed, pattern] :
       {std::tuple{25.0, 1.70, 1.3, "normative"}, std::tuple{80.0, 1.60, 1.0, "normative"}, std::tuple{95.0, 1.55, 0.5, "normative"},
        std::tuple{30.0, 1.85, 1.8, "normative"}, std::tuple{70.0, 1.75, 0.6, "classic"}}) {
    const Worst w = compare(age, height, speed, pattern);
    EXPECT_LT(w.position, 1e-4) << age << " y " << speed << " m/s " << pattern;
    EXPECT_LT(w.angle, 0.01) << age << " y " << speed << " m/s " << pattern;
  }
}

TEST(WalkCycle, ItsRowsSplitAtTheGaitEventsAndItRefusesWhatItCannotBake) {
  const Body body = Body::from_height(1.70);
  const Pattern pattern = Pattern::builtin("normative");
  const Profile profile = AgeModel::builtin().profile_for(25);
  const WalkCycle c = WalkCycle::bake(body, pattern, profile, 1.3);
  // Thinned from 16384 poses to the rows interpolation needs: a few hundred.
  EXPECT_GT(c.rows(), 200u);
  EXPECT_LT(c.rows(), 3000u);
  EXPECT_NEAR(c.stance_fraction(), 0.62, 0.02);
  // A stride of the walker's own length: 1.3 m/s over one cycle.
  EXPECT_NEAR(c.stride() * c.frequency(), 1.3, 0.01);
  EXPECT_THROW(WalkCycle::bake(body, pattern, profile, 0.0), std::invalid_argument);
  EXPECT_THROW(WalkCycle::bake(body, pattern, profile, 1.3, 8), std::invalid_argument);
  // Rows at phases that only go up within each gait phase, and the boundaries' rows shared.
  std::vector<float> before(WalkCycle::kFloats), after(WalkCycle::kFloats);
  for (double b : {c.stance_fraction() - 0.5, 0.5, c.stance_fraction()}) {
    c.sample(b - 1e-9, before.data());
    c.sample(b, after.data());
    for (std::size_t k = 0; k < 3 * WalkCycle::kPoints; ++k) EXPECT_NEAR(before[k], after[k], 1e-5) << b << " " << k;
  }
}
