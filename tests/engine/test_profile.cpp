#include "engine/error.h"
#include "engine/profile.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

using namespace agewalk;

namespace {

Profile sample() {
  Profile p;
  p.set_name("aged sample");
  p.set_description("two keys, several DOFs");
  ProfileKey a, b;
  a.rv = 0.4;
  a.values.scale[index(Dof::HipFlexion)] = 0.83;
  a.values.offset[index(Dof::ShoulderFlexion)] = -4.25;
  a.values.stance_offset = 0.02;
  b.rv = 1.6;
  b.values.scale[index(Dof::HipFlexion)] = 0.71;
  b.values.scale[index(Dof::ElbowFlexion)] = 0.1 + 0.2;  // not exactly representable in decimal
  b.values.offset[index(Dof::BodyVertical)] = -0.004;
  b.values.stride_time_cv = 0.045;
  p.set_keys({a, b});
  return p;
}

std::string temp_path(const std::string& name) {
  return ::testing::TempDir() + "/" + std::to_string(::getpid()) + "-" + name;
}

// Expects the text to be refused with a message naming the file and the key.
void expect_refused(const std::string& text, const std::string& key) {
  try {
    Profile::from_json_text(text, "bad.gait.json");
  } catch (const LoadError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bad.gait.json"), std::string::npos) << what;
    EXPECT_NE(what.find(key), std::string::npos) << "message does not name '" << key << "': " << what;
    return;
  }
  ADD_FAILURE() << "accepted: " << text;
}

const char* kGood = R"({"format": "agewalk-gait/1", "name": "g", "keys": [
  {"rv": 0.5, "dofs": {"hip_flexion": {"scale": 0.9, "offset": 1.0}}},
  {"rv": 1.5, "dofs": {"hip_flexion": {"scale": 0.7, "offset": 0.0}}, "stance_offset": 0.04}]})";

std::string with(const std::string& from, const std::string& to) {
  std::string s = kGood;
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

}  // namespace

TEST(Profile, IdentityChangesNothing) {
  const Personification p = Profile::identity().at(1.3);
  for (std::size_t d = 0; d < kDofCount; ++d) {
    EXPECT_EQ(p.scale[d], 1.0);
    EXPECT_EQ(p.offset[d], 0.0);
  }
  EXPECT_EQ(p.apply(Dof::KneeFlexion, 42.5), 42.5);
}

TEST(Profile, InterpolatesLinearlyBetweenKeysAndClampsOutside) {
  const Profile p = sample();
  EXPECT_DOUBLE_EQ(p.at(0.1).scale[index(Dof::HipFlexion)], 0.83);
  EXPECT_DOUBLE_EQ(p.at(2.5).scale[index(Dof::HipFlexion)], 0.71);
  const Personification mid = p.at(1.0);
  EXPECT_NEAR(mid.scale[index(Dof::HipFlexion)], 0.77, 1e-12);
  EXPECT_NEAR(mid.offset[index(Dof::ShoulderFlexion)], -2.125, 1e-12);
  EXPECT_NEAR(mid.stance_offset, 0.01, 1e-12);
  EXPECT_NEAR(mid.stride_time_cv, 0.0225, 1e-12);
  // Equation (3): personified = cx * original + co.
  EXPECT_NEAR(mid.apply(Dof::HipFlexion, 20.0), 0.77 * 20.0, 1e-12);
}

TEST(Profile, SaveThenLoadGivesIdenticalValues) {
  const Profile p = sample();
  const std::string path = temp_path("roundtrip.gait.json");
  p.save(path);
  const Profile q = Profile::load(path);
  EXPECT_TRUE(p == q);
  EXPECT_EQ(q.keys()[1].values.scale[index(Dof::ElbowFlexion)], 0.1 + 0.2);  // bit-exact
  EXPECT_EQ(q.to_json_text(), p.to_json_text());
  std::remove(path.c_str());
}

TEST(Profile, SaveLeavesNoTemporaryFileBehind) {
  const std::string path = temp_path("clean.gait.json");
  sample().save(path);
  std::ifstream in(path);
  EXPECT_TRUE(in.good());
  std::ifstream tmp(path + ".tmp." + std::to_string(::getpid()));
  EXPECT_FALSE(tmp.good());
  std::remove(path.c_str());
}

TEST(Profile, SaveToAnUnwritableFolderFailsAndKeepsNothing) {
  EXPECT_THROW(sample().save("/nonexistent-folder/x.gait.json"), std::runtime_error);
}

TEST(Profile, AcceptsTheGoodFile) {
  const Profile p = Profile::from_json_text(kGood, "good.gait.json");
  EXPECT_EQ(p.keys().size(), 2u);
  EXPECT_DOUBLE_EQ(p.keys()[1].values.stance_offset, 0.04);
}

TEST(Profile, RefusesWrongTypes) {
  expect_refused(with("\"scale\": 0.9", "\"scale\": \"0.9\""), "keys[0].dofs.hip_flexion.scale");
  expect_refused(with("\"rv\": 0.5", "\"rv\": [0.5]"), "keys[0].rv");
  expect_refused(with("\"name\": \"g\"", "\"name\": 7"), "name");
  expect_refused(R"([1, 2, 3])", "must be an object");
}

TEST(Profile, RefusesMissingKeys) {
  expect_refused(with("\"rv\": 0.5, ", ""), "keys[0].rv");
  expect_refused(with("\"format\": \"agewalk-gait/1\", ", ""), "format");
  expect_refused(R"({"format": "agewalk-gait/1", "name": "g"})", "keys");
}

TEST(Profile, RefusesNaNAndInfinity) {
  expect_refused(with("\"scale\": 0.9", "\"scale\": NaN"), "scale");
  expect_refused(with("\"offset\": 1.0", "\"offset\": Infinity"), "offset");
  expect_refused(with("\"rv\": 1.5", "\"rv\": 1e999"), "rv");
}

TEST(Profile, RefusesNonPositiveScale) {
  expect_refused(with("\"scale\": 0.9", "\"scale\": 0"), "keys[0].dofs.hip_flexion.scale");
  expect_refused(with("\"scale\": 0.7", "\"scale\": -0.7"), "keys[1].dofs.hip_flexion.scale");
}

TEST(Profile, RefusesUnsortedOrRepeatedKeyVelocities) {
  expect_refused(with("\"rv\": 1.5", "\"rv\": 0.3"), "keys[1].rv");
  expect_refused(with("\"rv\": 1.5", "\"rv\": 0.5"), "keys[1].rv");
}

TEST(Profile, RefusesUnknownKeysAndOutOfRangeValues) {
  expect_refused(with("\"hip_flexion\": {\"scale\": 0.9", "\"hip_flexon\": {\"scale\": 0.9"), "hip_flexon");
  expect_refused(with("\"stance_offset\": 0.04", "\"stance_ofset\": 0.04"), "stance_ofset");
  expect_refused(with("\"stance_offset\": 0.04", "\"stance_offset\": 0.4"), "keys[1].stance_offset");
  expect_refused(with("\"rv\": 1.5", "\"rv\": 7"), "keys[1].rv");
}

TEST(Profile, ErrorMessageStatesTheAllowedRange) {
  try {
    Profile::from_json_text(with("\"scale\": 0.9", "\"scale\": 9"), "bad.gait.json");
    FAIL();
  } catch (const LoadError& e) {
    EXPECT_NE(std::string(e.what()).find("(0, 5]"), std::string::npos) << e.what();
    EXPECT_EQ(e.key(), "keys[0].dofs.hip_flexion.scale");
  }
}

TEST(Profile, RefusesEmptyBinaryMissingAndDirectoryFiles) {
  EXPECT_THROW(Profile::from_json_text("", "empty.gait.json"), LoadError);
  EXPECT_THROW(Profile::load("/nonexistent/x.gait.json"), LoadError);
  EXPECT_THROW(Profile::load(::testing::TempDir()), LoadError);
  const std::string bin = temp_path("binary.gait.json");
  {
    std::ofstream out(bin, std::ios::binary);
    const char bytes[] = {'\x7f', 'E', 'L', 'F', '\0', '\x01'};
    out.write(bytes, sizeof bytes);
  }
  EXPECT_THROW(Profile::load(bin), LoadError);
  std::remove(bin.c_str());
}

// A profile checks its own values: set_keys refuses a key outside the limits the file loader enforces,
// naming the key, the degree of freedom and the range, and keeps its keys; the editors show that message.
TEST(Profile, SetKeysRefusesValuesOutsideTheLimitsAndKeepsItsKeys) {
  Profile p = Profile::identity();
  const std::vector<ProfileKey> good = p.keys();
  std::vector<ProfileKey> bad = good;
  bad[0].values.scale[index(Dof::HipFlexion)] = 7.0;
  try {
    p.set_keys(bad);
    FAIL() << "accepted a hip scale of 7";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("hip_flexion: scale must be in (0, 5], got 7"), std::string::npos) << e.what();
  }
  EXPECT_EQ(p.keys().size(), good.size());
  EXPECT_EQ(p.keys()[0].values.scale[index(Dof::HipFlexion)], good[0].values.scale[index(Dof::HipFlexion)]);
  bad = good;
  bad[0].values.offset[index(Dof::BodyVertical)] = 0.6;  // a translation: metres
  EXPECT_NE(ProfileLimits::problem(bad[0]).find("body_vertical: offset must be in [-0.5, 0.5]"), std::string::npos)
      << ProfileLimits::problem(bad[0]);
  bad = good;
  bad[0].values.stride_time_cv = -0.01;
  EXPECT_NE(ProfileLimits::problem(bad[0]).find("stride_time_cv"), std::string::npos);
  bad[0].values.stride_time_cv = 0.3;  // the limit itself is allowed
  EXPECT_EQ(ProfileLimits::problem(bad[0]), "");
  // Every built-in profile is inside the limits.
  for (const char* n : {"young", "stage1", "stage2", "stage3", "identity"}) {
    const Profile builtin = Profile::builtin(n);
    for (const ProfileKey& k : builtin.keys()) EXPECT_EQ(ProfileLimits::problem(k), "") << n;
  }
}
