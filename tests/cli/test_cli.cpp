// End-to-end: the agewalk-cli binary as a user runs it.
#include "tests/support/shell.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>

namespace {

using CliRun = agewalk::test::ShellRun;
CliRun run(const std::string& args) { return agewalk::test::cli(args); }

const std::string kSrc = AGEWALK_SOURCE_DIR;

}  // namespace

TEST(Cli, MetricsJsonReportsBothSubjects) {
  const CliRun r = run("metrics --format json --subject label=a,height=1.75,speed=1.2 --subject label=b,height=1.75,speed=1.2,gait=" +
                    kSrc + "/sample_sessions/reduced-hip.gait.json");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["subjects"].size(), 2u);
  const auto& a = j["subjects"][0];
  const auto& b = j["subjects"][1];
  EXPECT_NEAR(a["speed_mps"].get<double>(), 1.2, 0.012);
  EXPECT_NEAR(b["speed_mps"].get<double>(), 1.2, 0.012);
  EXPECT_GT(b["cadence_spm"].get<double>(), a["cadence_spm"].get<double>());
  EXPECT_LT(b["stride_length_m"].get<double>(), a["stride_length_m"].get<double>());
}

TEST(Cli, TableNamesEveryColumn) {
  const CliRun r = run("metrics --subject label=solo,speed=1.0");
  ASSERT_EQ(r.code, 0) << r.out;
  for (const char* w : {"cadence", "stride", "stance", "solo", "steps/min"}) EXPECT_NE(r.out.find(w), std::string::npos) << w;
}

TEST(Cli, BadSubjectKeyIsRefusedWithExitCode2) {
  const CliRun r = run("metrics --subject label=a,heigth=1.7");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("heigth"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("allowed"), std::string::npos) << r.out;
}

TEST(Cli, OutOfRangeSpeedNamesTheRange) {
  const CliRun r = run("metrics --subject speed=9");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("speed"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("[0.3, 2.5]"), std::string::npos) << r.out;
}

// A leg length out of proportion names the option and the key; an odd video side is refused by its
// option, before any walking, not by the video writer at the end.
TEST(Cli, LegLengthAndVideoSizeErrorsNameTheOption) {
  const CliRun legs = run("metrics --subject label=a,age=30,height=1.65,leg_length=1.2");
  EXPECT_EQ(legs.code, 2);
  EXPECT_NE(legs.out.find("--subject label=a"), std::string::npos) << legs.out;
  EXPECT_NE(legs.out.find("key 'leg_length'"), std::string::npos) << legs.out;
  EXPECT_NE(legs.out.find("45-58 %"), std::string::npos) << legs.out;
  const CliRun odd = run("render --subject age=30 --width 1281 --output " + ::testing::TempDir() + "/odd.mp4");
  EXPECT_EQ(odd.code, 2);
  EXPECT_NE(odd.out.find("--width: must be even"), std::string::npos) << odd.out;
}

TEST(Cli, CheckValidatesGaitFiles) {
  const CliRun good = run("check " + kSrc + "/sample_sessions/reduced-hip.gait.json");
  EXPECT_EQ(good.code, 0) << good.out;
  EXPECT_NE(good.out.find("valid gait file"), std::string::npos);
  const CliRun missing = run("check /nonexistent/file.gait.json");
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.out.find("/nonexistent/file.gait.json"), std::string::npos);
}

TEST(Cli, BadGaitFileStopsTheRunWithTheLoaderMessage) {
  const std::string path = ::testing::TempDir() + "/bad-cli.gait.json";
  FILE* f = fopen(path.c_str(), "w");
  fputs(R"({"format":"agewalk-gait/1","name":"x","keys":[{"rv":1,"dofs":{"hip_flexion":{"scale":-1}}}]})", f);
  fclose(f);
  const CliRun r = run("metrics --subject gait=" + path);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("keys[0].dofs.hip_flexion.scale"), std::string::npos) << r.out;
  std::remove(path.c_str());
}

TEST(Cli, DefaultSessionMetricsShowTheSpeedLawAndTheComparison) {
  const CliRun r = run("metrics " + kSrc + "/sample_sessions/young-vs-elderly.agewalk.json");
  ASSERT_EQ(r.code, 0) << r.out;
  for (const char* w : {"bohannon-andrews-2011", "normative", "elderly vs young", "cadence", "stage 2"})
    EXPECT_NE(r.out.find(w), std::string::npos) << w << "\n" << r.out;
}

TEST(Cli, SpeedLawAndMatchedSpeedCanBeChosen) {
  const CliRun r = run("metrics --format json --speed-law imms-edholm-1981 --subject label=a,age=70");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["subjects"][0]["speed_law"], "imms-edholm-1981");
  EXPECT_NEAR(j["subjects"][0]["speed_mps"].get<double>(), 1.669 - 0.0119 * 70, 0.02);
  const CliRun m = run("metrics --format json --match-speed 1.1 --subject age=25 --subject age=85");
  ASSERT_EQ(m.code, 0) << m.out;
  const auto k = nlohmann::json::parse(m.out);
  EXPECT_NEAR(k["subjects"][0]["speed_mps"].get<double>(), 1.1, 0.015);
  EXPECT_NEAR(k["subjects"][1]["speed_mps"].get<double>(), 1.1, 0.02);
}

TEST(Cli, CurvesHave101RowsAndTheDocumentedColumns) {
  const CliRun r = run("curves --subject label=a,age=30");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(r.out.rfind("cycle_pct,hip_flexion_r,hip_flexion_l,knee_flexion_r,knee_flexion_l,ankle_flexion_r,", 0), 0u);
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 102);
}

TEST(Cli, ExportWritesEachFormat) {
  const std::string dir = ::testing::TempDir();
  for (const char* to : {"csv", "json", "bvh", "mot", "c3d"}) {
    const std::string out = dir + "/agewalk-cli-export." + to;
    const CliRun r = run(std::string("export --subject age=40 --strides 3 --to ") + to + " --output " + out);
    ASSERT_EQ(r.code, 0) << to << ": " << r.out;
    FILE* f = fopen(out.c_str(), "rb");
    ASSERT_NE(f, nullptr) << to;
    fseek(f, 0, SEEK_END);
    EXPECT_GT(ftell(f), 1000) << to;
    fclose(f);
    std::remove(out.c_str());
  }
  // Several subjects: one file each, named after them.
  const std::string out = dir + "/pair.bvh";
  const CliRun r = run("export " + kSrc + "/sample_sessions/young-vs-elderly.agewalk.json --strides 3 --to bvh --output " + out);
  ASSERT_EQ(r.code, 0) << r.out;
  for (const char* f : {"/pair-young.bvh", "/pair-elderly.bvh"}) {
    FILE* h = fopen((dir + f).c_str(), "rb");
    EXPECT_NE(h, nullptr) << f;
    if (h) fclose(h);
    std::remove((dir + f).c_str());
  }
}

// Every kind of file the project reads is checked, the population file included.
TEST(Cli, CheckValidatesPopulationFiles) {
  const CliRun r = run("check " + kSrc + "/data/populations/fukuchi-2018.population.json");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("valid population 'fukuchi-2018' of 4 groups"), std::string::npos) << r.out;
}

TEST(Cli, CheckValidatesSessionsAndRefusesBadOnes) {
  for (const char* s : {"young-vs-elderly", "young-vs-elderly-speed-matched", "four-ages", "speed-ramp",
                        "classic-vs-normative", "identity-vs-reduced-hip", "lab-trial-vs-model"}) {
    const CliRun r = run("check " + kSrc + "/sample_sessions/" + s + ".agewalk.json");
    EXPECT_EQ(r.code, 0) << s << ": " << r.out;
  }
  const std::string path = ::testing::TempDir() + "/bad.agewalk.json";
  FILE* f = fopen(path.c_str(), "w");
  fputs(R"({"format":"agewalk-session/1","subjects":[{"age":200}]})", f);
  fclose(f);
  const CliRun r = run("check " + path);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("subjects[0].age"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("[18, 100]"), std::string::npos) << r.out;
  std::remove(path.c_str());
}

// The feet of one stride as a PNG, without an X server; a name that is not *.png is refused.
TEST(Cli, ContactSheetWritesAPngWithoutAnXServer) {
  const std::string out = std::string(AGEWALK_BINARY_DIR) + "/test-output/cli/contact-sheet.png";
  std::filesystem::create_directories(std::filesystem::path(out).parent_path());
  std::filesystem::remove(out);
  const CliRun r = run("contact-sheet " + kSrc + "/sample_sessions/young-vs-elderly.agewalk.json --frames 16 --output " + out);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("wrote " + out), std::string::npos) << r.out;
  std::ifstream f(out, std::ios::binary);
  std::string head(8, '\0');
  f.read(head.data(), 8);
  EXPECT_EQ(head.substr(1, 3), "PNG");
  const CliRun bad = run("contact-sheet " + kSrc + "/sample_sessions/young-vs-elderly.agewalk.json --output sheet.jpg");
  EXPECT_EQ(bad.code, 2) << bad.out;
  EXPECT_NE(bad.out.find("*.png"), std::string::npos) << bad.out;
}

// Exports keep every letter of a label in its file name and never write two subjects to one file.
TEST(Cli, ExportFileNamesKeepUnicodeAndNeverCollide) {
  const std::string dir = std::string(AGEWALK_BINARY_DIR) + "/test-output/cli/export-names";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const CliRun cjk = run("export --strides 2 --subject label=步态,age=30 --subject label=行走,age=80 --to csv --output " +
                         dir + "/cjk.csv");
  ASSERT_EQ(cjk.code, 0) << cjk.out;
  EXPECT_TRUE(std::filesystem::exists(dir + "/cjk-步态.csv")) << cjk.out;
  EXPECT_TRUE(std::filesystem::exists(dir + "/cjk-行走.csv")) << cjk.out;
  // Labels that differ but make the same file name ("a/b" and "a_b") still get a file each.
  const CliRun dup = run("export --strides 2 --subject label=a_b,age=30 --subject label=a/b,age=80 --subject label=a,age=50 "
                         "--to bvh --output " + dir + "/dup.bvh");
  ASSERT_EQ(dup.code, 0) << dup.out;
  for (const char* f : {"/dup-a_b.bvh", "/dup-a_b-2.bvh", "/dup-a.bvh"})
    EXPECT_TRUE(std::filesystem::exists(dir + f)) << f << ": " << dup.out;
  EXPECT_EQ(std::count(dup.out.begin(), dup.out.end(), '\n'), 3) << dup.out;
  // The same label twice is refused: the outputs could not say which subject is which.
  const CliRun twice = run("export --strides 2 --subject label=a,age=30 --subject label=a,age=80 --to bvh --output " + dir + "/t.bvh");
  EXPECT_EQ(twice.code, 2) << twice.out;
  EXPECT_NE(twice.out.find("labels two subjects"), std::string::npos) << twice.out;
  // A CSV is never written under a .json name.
  const CliRun wrong = run("export --strides 2 --subject age=30 --to csv --output " + dir + "/x.json");
  EXPECT_EQ(wrong.code, 2) << wrong.out;
  EXPECT_NE(wrong.out.find("*.csv"), std::string::npos) << wrong.out;
  EXPECT_FALSE(std::filesystem::exists(dir + "/x.json"));
}

// Every output says what each subject walked: its own pattern and its own speed.
TEST(Cli, OutputsSayWhatEachSubjectWalked) {
  const CliRun t = run("metrics " + kSrc + "/sample_sessions/classic-vs-normative.agewalk.json");
  ASSERT_EQ(t.code, 0) << t.out;
  EXPECT_NE(t.out.find("patterns: classic = classic, normative = normative"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("speeds: classic = 1.30 m/s"), std::string::npos) << t.out;
  EXPECT_EQ(t.out.find("preferred speeds"), std::string::npos) << t.out;
  const CliRun j = run("metrics --format json " + kSrc + "/sample_sessions/classic-vs-normative.agewalk.json");
  ASSERT_EQ(j.code, 0) << j.out;
  const auto doc = nlohmann::json::parse(j.out);
  EXPECT_EQ(doc["subjects"][0]["pattern"], "classic");
  EXPECT_EQ(doc["subjects"][1]["pattern"], "normative");
  const CliRun c = run("metrics --format csv " + kSrc + "/sample_sessions/classic-vs-normative.agewalk.json");
  EXPECT_NE(c.out.find(",classic,"), std::string::npos) << c.out;
  const CliRun ramp = run("metrics " + kSrc + "/sample_sessions/speed-ramp.agewalk.json");
  EXPECT_NE(ramp.out.find("ramp 0.60 -> 1.60 m/s over 10 s"), std::string::npos) << ramp.out;
}
