// The CLI's subcommands run in the test's own process (cli/commands.h): what each writes, the exit code,
// and the one line a bad input gets, without starting the program.
#include "cli/commands.h"
#include "engine/atomic_file.h"
#include "engine/error.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <map>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace agewalk;

namespace {

struct CliResult {
  int code;
  std::string out, err;
};

CliResult run(const std::vector<std::string>& args) {
  std::ostringstream out, err;
  const int code = cli::run_cli(args, out, err);
  return {code, out.str(), err.str()};
}

int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

}  // namespace

// metrics --format json measures the subject given on the command line: an 80-year-old at 1.2 m/s walks
// at that speed (within 2 %, measured from the footprints) with the cadence of the age model's profile.
TEST(Commands, MetricsMeasuresTheSubjectOfTheCommandLine) {
  const CliResult r = run({"metrics", "--subject", "label=old,age=80,speed=1.2", "--format", "json", "--strides", "6"});
  ASSERT_EQ(r.code, cli::kOk) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["subjects"].size(), 1u);
  const auto& s = j["subjects"][0];
  EXPECT_EQ(s["label"], "old");
  EXPECT_DOUBLE_EQ(s["age"].get<double>(), 80.0);
  EXPECT_NEAR(s["speed_mps"].get<double>(), 1.2, 0.024);
  // Older adults step faster than the young at the same speed (Fukuchi et al. 2018: ~120 steps/min here).
  EXPECT_GT(s["cadence_spm"].get<double>(), 112.0);
  EXPECT_LT(s["cadence_spm"].get<double>(), 132.0);
}

// A value out of range: exit 2 and one line naming the option, the key and the allowed range; nothing on
// the output stream.
TEST(Commands, BadSubjectGetsOneLineNamingTheKeyAndTheRange) {
  const CliResult r = run({"metrics", "--subject", "age=8"});
  EXPECT_EQ(r.code, cli::kBadInput);
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("--subject age=8"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("'age'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("[18, 100]"), std::string::npos) << r.err;
  // An unknown subcommand or option is a bad input too.
  EXPECT_EQ(run({"walk"}).code, cli::kBadInput);
  EXPECT_EQ(run({"metrics", "--format", "xml"}).code, cli::kBadInput);
}

// Each subcommand function is callable on its own: check reports the file kind, and a file of no known
// kind is refused with the key that says so.
TEST(Commands, CheckNamesTheFileKindOrRefusesIt) {
  const std::string good = std::string(AGEWALK_SOURCE_DIR) + "/data/profiles/stage2.gait.json";
  std::ostringstream out;
  EXPECT_EQ(cli::check_command(good, out), cli::kOk);
  EXPECT_NE(out.str().find("valid gait file 'stage2'"), std::string::npos) << out.str();

  const std::string bad = ::testing::TempDir() + "/commands-unknown.json";
  std::ofstream(bad) << R"({"format": "agewalk-song/1"})";
  std::ostringstream none;
  try {
    cli::check_command(bad, none);
    FAIL() << "a file of no known kind was accepted";
  } catch (const LoadError& e) {
    EXPECT_NE(std::string(e.what()).find("format"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(none.str().empty());
}

// Outputs are checked before any work: a contact sheet must be a PNG and its folder must exist, and the
// command writes nothing when either is wrong.
TEST(Commands, OutputsAreCheckedBeforeAnyWork) {
  cli::ContactSheetArgs a;
  a.output = ::testing::TempDir() + "/sheet.txt";
  std::ostringstream out;
  EXPECT_THROW(cli::contact_sheet_command(a, out), LoadError);
  a.output = ::testing::TempDir() + "/no-such-folder/sheet.png";
  EXPECT_THROW(cli::contact_sheet_command(a, out), WriteError);
  EXPECT_TRUE(out.str().empty());
  const CliResult r = run({"export", "--to", "csv", "--output", ::testing::TempDir() + "/no-such-folder/x.csv"});
  EXPECT_EQ(r.code, cli::kBadInput);
  EXPECT_NE(r.err.find("does not exist"), std::string::npos) << r.err;
}

// strobe writes the chronophotograph of the session's subjects without an X server; --every out of its
// range and a name that is not *.png are refused before any work.
TEST(Commands, StrobeWritesAPngOfEachSubjectsStride) {
  const std::string out = std::string(AGEWALK_BINARY_DIR) + "/test-output/cli/strobe.png";
  std::filesystem::create_directories(std::filesystem::path(out).parent_path());
  std::filesystem::remove(out);
  const std::string session = std::string(AGEWALK_SOURCE_DIR) + "/sample_sessions/young-vs-elderly.agewalk.json";
  const CliResult r = run({"strobe", session, "--output", out, "--strides", "4"});
  ASSERT_EQ(r.code, cli::kOk) << r.err;
  EXPECT_NE(r.out.find("wrote " + out + " (2 subjects"), std::string::npos) << r.out;
  std::ifstream f(out, std::ios::binary);
  std::string head(8, '\0');
  f.read(head.data(), 8);
  EXPECT_EQ(head.substr(1, 3), "PNG");
  EXPECT_EQ(run({"strobe", session, "--output", out, "--every", "60"}).code, cli::kBadInput);
  const CliResult jpg = run({"strobe", session, "--output", "strip.jpg"});
  EXPECT_EQ(jpg.code, cli::kBadInput);
  EXPECT_NE(jpg.err.find("*.png"), std::string::npos) << jpg.err;
}

// A first word that is no subcommand is named, with the ones there are; a snapshot past the end of the
// session's clock is refused before any work (no X server needed to say so).
TEST(Commands, UnknownSubcommandAndATimePastTheClockAreSaidSo) {
  const CliResult bogus = run({"bogus"});
  EXPECT_EQ(bogus.code, cli::kBadInput);
  EXPECT_NE(bogus.err.find("unknown subcommand 'bogus'"), std::string::npos) << bogus.err;
  EXPECT_NE(bogus.err.find("strobe"), std::string::npos) << bogus.err;
  const std::string session = std::string(AGEWALK_SOURCE_DIR) + "/sample_sessions/young-vs-elderly.agewalk.json";
  const CliResult late = run({"snapshot", session, "--time", "3000", "--output", ::testing::TempDir() + "/late.png"});
  EXPECT_EQ(late.code, cli::kBadInput);
  EXPECT_NE(late.err.find("--time: must be within the session's clock, [0, 12] s, got 3000"), std::string::npos)
      << late.err;
}

// trial info: what a lab's C3D file holds, as JSON, and a marker set of the user's own recognised beside the
// built-in ones; a file that is not there is one line and exit code 2.
TEST(Commands, TrialInfoSaysWhatAC3dFileHoldsAndTakesAUsersMarkerSet) {
  const std::string dir = std::string(AGEWALK_SOURCE_DIR) + "/tests/data/c3d-samples/";
  const CliResult q = run({"trial", "info", dir + "Qualisys.c3d", "--format", "json"});
  ASSERT_EQ(q.code, cli::kOk) << q.err;
  const nlohmann::json j = nlohmann::json::parse(q.out);
  EXPECT_EQ(j["points"], 55);
  EXPECT_EQ(j["frames"], 340);
  EXPECT_DOUBLE_EQ(j["point_rate_hz"].get<double>(), 200.0);
  EXPECT_EQ(j["force_platforms"]["count"], 2);
  EXPECT_EQ(j["marker_set"]["name"], "cast-isb");
  EXPECT_EQ(j["events"].size(), 7u);
  // Optotrak's unlabelled markers: no built-in set, but one the user writes.
  const std::string set = ::testing::TempDir() + "/numbered.marker-set.json";
  {
    std::ofstream f(set);
    f << R"({"format": "agewalk-marker-set/1", "name": "numbered", "required": ["Marker_1", "Marker_2|M2"]})";
  }
  const CliResult o = run({"trial", "info", dir + "Optotrak.c3d", "--marker-set", set});
  ASSERT_EQ(o.code, cli::kOk) << o.err;
  EXPECT_NE(o.out.find("numbered (all 2 markers it needs)"), std::string::npos) << o.out;
  const CliResult missing = run({"trial", "info", dir + "no-such.c3d"});
  EXPECT_EQ(missing.code, cli::kBadInput);
  EXPECT_EQ(lines(missing.err), 1) << missing.err;
  EXPECT_NE(missing.err.find("no-such.c3d"), std::string::npos) << missing.err;
}

// trial compare: the Qualisys walk beside the model of a 30-year-old woman of 1.65 m at the walk's own
// speed: the same speed, spatio-temporal values near the lab's, curves of the same shape, three figures; a
// trial without a walk, or no age, is refused in one line with exit code 2 and no figure written.
TEST(Commands, TrialCompareSetsARecordedWalkBesideTheModelOfTheSamePerson) {
  const std::string dir = std::string(AGEWALK_SOURCE_DIR) + "/tests/data/c3d-samples/";
  const std::string figures = ::testing::TempDir() + "/trial-figures";
  std::filesystem::create_directories(figures);
  const CliResult c = run({"trial", "compare", dir + "Qualisys.c3d", "--age", "30", "--height", "1.65", "--format", "json",
                           "--figures", figures});
  ASSERT_EQ(c.code, cli::kOk) << c.err;
  const nlohmann::json j = nlohmann::json::parse(c.out.substr(c.out.find('{')));
  EXPECT_EQ(j["person"]["height_m"], 1.65);
  EXPECT_FALSE(j["person"]["height_from_markers"].get<bool>());
  std::map<std::string, nlohmann::json> rows;
  for (const auto& r : j["metrics"]) rows[r["metric"].get<std::string>()] = r;
  EXPECT_NEAR(rows["speed"]["model"].get<double>(), rows["speed"]["trial"].get<double>(), 0.01);
  EXPECT_NEAR(rows["step length"]["model"].get<double>(), rows["step length"]["trial"].get<double>(), 0.08);
  EXPECT_NEAR(rows["stance"]["model"].get<double>(), rows["stance"]["trial"].get<double>(), 4);
  EXPECT_GT(j["curves"]["hip_flexion"]["r"].get<double>(), 0.95);
  EXPECT_GT(j["curves"]["knee_flexion"]["r"].get<double>(), 0.95);
  EXPECT_GT(j["curves"]["ankle_dorsiflexion"]["r"].get<double>(), 0.85);
  EXPECT_EQ(j["curves"]["knee_flexion"]["trial"].size(), 101u);
  for (const char* f : {"/trial-hip.png", "/trial-knee.png", "/trial-ankle.png"}) EXPECT_TRUE(std::filesystem::exists(figures + f)) << f;
  // Without --height, from the markers.
  const CliResult guessed = run({"trial", "compare", dir + "Qualisys.c3d", "--age", "30"});
  ASSERT_EQ(guessed.code, cli::kOk) << guessed.err;
  EXPECT_NE(guessed.out.find("(from the markers)"), std::string::npos) << guessed.out;
  // A trial with no walk, a missing age: one line each.
  const CliResult still = run({"trial", "compare", dir + "Vicon.c3d", "--age", "30"});
  EXPECT_EQ(still.code, cli::kBadInput);
  EXPECT_EQ(lines(still.err), 1) << still.err;
  EXPECT_NE(still.err.find("Vicon.c3d"), std::string::npos) << still.err;
  const CliResult no_age = run({"trial", "compare", dir + "Qualisys.c3d"});
  EXPECT_EQ(no_age.code, cli::kBadInput);
  EXPECT_NE(no_age.err.find("--age"), std::string::npos) << no_age.err;
}

// A recorded walk as a subject (the sample session, and --subject trial=...,match=...): measured as the
// marker analysis measures it beside the model at its speed, the differences read person against model;
// a file without a walk is one line and exit code 2; formats that need a model's rotations are refused.
TEST(Commands, ARecordedTrialIsASubjectBesideItsAgeMatchedModel) {
  const std::string session = std::string(AGEWALK_SOURCE_DIR) + "/sample_sessions/lab-trial-vs-model.agewalk.json";
  const CliResult m = run({"metrics", session, "--format", "json"});
  ASSERT_EQ(m.code, cli::kOk) << m.err;
  const nlohmann::json j = nlohmann::json::parse(m.out);
  ASSERT_EQ(j["subjects"].size(), 2u);
  const auto& lab = j["subjects"][0];
  const auto& model = j["subjects"][1];
  EXPECT_EQ(lab["pattern"], "recorded");
  EXPECT_NEAR(lab["cadence_spm"].get<double>(), 128.5, 0.1);
  EXPECT_TRUE(lab["stride_time_cv_pct"].is_null());  // not measured: null, not a number
  EXPECT_NEAR(model["speed_mps"].get<double>(), lab["speed_mps"].get<double>(), 0.02);
  const CliResult table = run({"metrics", session});
  ASSERT_EQ(table.code, cli::kOk) << table.err;
  EXPECT_NE(table.out.find("lab vs model:"), std::string::npos) << table.out;
  EXPECT_NE(table.out.find("n/a"), std::string::npos) << table.out;  // its arm swing: not recorded
  const CliResult csv = run({"metrics", session, "--format", "csv"});
  ASSERT_EQ(csv.code, cli::kOk) << csv.err;
  EXPECT_EQ(csv.out.find("nan"), std::string::npos) << csv.out;  // unknown: an empty cell
  const std::string dir = std::string(AGEWALK_SOURCE_DIR) + "/tests/data/c3d-samples/";
  const CliResult cli = run({"metrics", "--subject", "label=p,trial=" + dir + "Qualisys.c3d,age=64", "--subject", "label=m,match=p"});
  ASSERT_EQ(cli.code, cli::kOk) << cli.err;
  EXPECT_NE(cli.out.find("p vs m:"), std::string::npos) << cli.out;
  const CliResult still = run({"metrics", "--subject", "label=p,trial=" + dir + "Vicon.c3d,age=64"});
  EXPECT_EQ(still.code, cli::kBadInput);
  EXPECT_EQ(lines(still.err), 1) << still.err;
  EXPECT_NE(still.err.find("Vicon.c3d"), std::string::npos) << still.err;
  const CliResult unmatched = run({"metrics", "--subject", "label=m,match=nobody", "--subject", "age=30"});
  EXPECT_EQ(unmatched.code, cli::kBadInput);
  EXPECT_NE(unmatched.err.find("match"), std::string::npos) << unmatched.err;
  // BVH holds a skeleton's rotations: the model is written, the recorded trial left out and said so; a
  // recorded trial alone is refused.
  const std::string bvh = ::testing::TempDir() + "/lab.bvh";
  const CliResult some = run({"export", session, "--to", "bvh", "--output", bvh});
  ASSERT_EQ(some.code, cli::kOk) << some.err;
  EXPECT_NE(some.out.find("lab is a recorded trial: not written as bvh"), std::string::npos) << some.out;
  EXPECT_NE(some.out.find("(model, "), std::string::npos) << some.out;  // which subject the file holds
  EXPECT_TRUE(std::filesystem::exists(bvh));  // one subject written: the name given
  {
    std::ifstream in(bvh);
    std::string first;
    std::getline(in, first);
    EXPECT_EQ(first, "HIERARCHY");
  }
  const CliResult refused = run({"export", "--subject", "label=p,trial=" + dir + "Qualisys.c3d,age=64", "--to", "c3d", "--output",
                                 ::testing::TempDir() + "/p.c3d"});
  EXPECT_EQ(refused.code, cli::kBadInput);
  EXPECT_NE(refused.err.find("recorded trial"), std::string::npos) << refused.err;
  EXPECT_FALSE(std::filesystem::exists(::testing::TempDir() + "/p.c3d"));
  const std::string png = ::testing::TempDir() + "/lab-vs-model.png";
  const CliResult shot = run({"snapshot", session, "--time", "0.8", "--output", png});
  ASSERT_EQ(shot.code, cli::kOk) << shot.err;
  EXPECT_TRUE(std::filesystem::exists(png));
  // At the session's video size unless --width and --height say otherwise.
  const std::string sample = std::string(AGEWALK_SOURCE_DIR) + "/sample_sessions/young-vs-elderly.agewalk.json";
  const CliResult big = run({"snapshot", sample, "--time", "0.8", "--output", png});
  ASSERT_EQ(big.code, cli::kOk) << big.err;
  EXPECT_NE(big.out.find("(1920x1080"), std::string::npos) << big.out;
}

// population: a small cohort as JSON (model output, said so), one row per decade and sex; bad ages refused
// in one line with exit code 2.
TEST(Commands, PopulationSummarisesACohortPerDecadeAndSex) {
  const CliResult j = run({"population", "--ages", "20:40", "--per-decade", "8", "--strides", "3", "--format", "json"});
  ASSERT_EQ(j.code, cli::kOk) << j.err;
  const nlohmann::json r = nlohmann::json::parse(j.out);
  EXPECT_NE(r["note"].get<std::string>().find("model output"), std::string::npos);
  ASSERT_EQ(r["cohorts"].size(), 4u);
  EXPECT_EQ(r["cohorts"][0]["decade"], "20-29");
  EXPECT_EQ(r["cohorts"][1]["sex"], "male");
  EXPECT_EQ(r["cohorts"][0]["subjects"], 4);
  const auto& speed = r["cohorts"][0]["metrics"]["speed_mps"];
  EXPECT_LE(speed["p5"].get<double>(), speed["mean"].get<double>());
  EXPECT_GE(speed["p95"].get<double>(), speed["mean"].get<double>());
  const CliResult table = run({"population", "--ages", "80:90", "--per-decade", "4", "--strides", "3", "--sex", "female"});
  ASSERT_EQ(table.code, cli::kOk) << table.err;
  EXPECT_NE(table.out.find("80-89   female"), std::string::npos) << table.out;
  for (const char* bad : {"90:20", "25:90", "20-90", "20:110"}) {
    const CliResult b = run({"population", "--ages", bad});
    EXPECT_EQ(b.code, cli::kBadInput) << bad;
    EXPECT_EQ(lines(b.err), 1) << b.err;
    EXPECT_NE(b.err.find("--ages"), std::string::npos) << b.err;
  }
  // The lifespan figure: a PNG of the cohort's curves; a name that is not *.png is refused before walking.
  const std::string png = ::testing::TempDir() + "/lifespan.png";
  const CliResult plot = run({"population", "--ages", "20:40", "--per-decade", "8", "--strides", "3", "--plot", png});
  ASSERT_EQ(plot.code, cli::kOk) << plot.err;
  EXPECT_GT(std::filesystem::file_size(png), 10000u);
  const CliResult jpg = run({"population", "--plot", ::testing::TempDir() + "/lifespan.jpg"});
  EXPECT_EQ(jpg.code, cli::kBadInput);
  EXPECT_NE(jpg.err.find("*.png"), std::string::npos) << jpg.err;
  const CliResult slow = run({"population", "--speed", "9"});
  EXPECT_EQ(slow.code, cli::kBadInput);
  EXPECT_NE(slow.err.find("--speed"), std::string::npos) << slow.err;
}
