// What the charts plot besides the angles: the centre of mass about its progression and the gait phases.
#include "analysis/study.h"
#include "tests/support/sample_study.h"
#include "engine/error.h"
#include "engine/json_reader.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

using namespace agewalk;

namespace {

const StudyResult& study() { return test::sample_study(8.0); }

double range(const std::vector<double>& v, std::size_t from, std::size_t to) {
  const auto [lo, hi] = std::minmax_element(v.begin() + static_cast<std::ptrdiff_t>(from), v.begin() + static_cast<std::ptrdiff_t>(to));
  return *hi - *lo;
}

}  // namespace

TEST(ComPath, ExcursionsMatchTheMetricsAndTheForwardSwayIsSmall) {
  for (const SubjectResult& s : study().subjects) {
    const ComPath p = com_path(s.trial, s.metrics.stride_time_s);
    ASSERT_EQ(p.forward.size(), s.trial.frames());
    const auto skip = static_cast<std::size_t>(s.metrics.stride_time_s * s.trial.rate);
    const std::size_t end = s.trial.frames() - skip;
    // Vertical: the per-stride excursion of the metrics, within the whole trial's range (strides differ by
    // a percent or so: their durations vary, and the first stride, which the metrics include, starts the
    // walk).
    EXPECT_GE(range(p.vertical, skip, end), 0.98 * s.metrics.com_vertical_excursion_m);
    EXPECT_LT(range(p.vertical, skip, end), 3 * s.metrics.com_vertical_excursion_m + 0.005);
    // Lateral sway a few centimetres; forward sway about the progression of a centimetre or two, not the
    // walk itself (metres).
    EXPECT_NEAR(range(p.lateral, skip, end), s.metrics.com_lateral_excursion_m, 0.01);
    EXPECT_GT(range(p.forward, skip, end), 0.002);
    EXPECT_LT(range(p.forward, skip, end), 0.08);
    // Means removed.
    double m = 0;
    for (double v : p.lateral) m += v;
    EXPECT_NEAR(m / static_cast<double>(p.lateral.size()), 0.0, 1e-9);
  }
}

TEST(GaitPhases, PerrysBoundariesAt62PercentStanceAndScaledOtherwise) {
  const auto p = gait_phases(62);
  const double perry[8] = {0, 12, 31, 50, 62, 75, 87, 100};
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_NEAR(p[i].begin_pct, perry[i], 0.4) << p[i].name;
    EXPECT_NEAR(p[i].end_pct, perry[i + 1], 0.4) << p[i].name;
  }
  EXPECT_STREQ(p[0].abbreviation, "LR");
  EXPECT_STREQ(p[6].name, "terminal swing");
  // An older walker with 69.5 % stance: a longer loading response and pre-swing, a shorter swing.
  const auto q = gait_phases(69.5);
  EXPECT_NEAR(q[0].end_pct, 19.5, 1e-9);
  EXPECT_NEAR(q[3].end_pct, 69.5, 1e-9);
  EXPECT_NEAR(q[4].end_pct - q[4].begin_pct, 30.5 / 3, 1e-9);
}

TEST(SessionViews, UnknownChartCameraLayoutOrBodyNamesAreRefusedNamingTheKey) {
  auto fails = [](const std::string& json, const std::string& key, const std::string& allowed) {
    try {
      Session::from_json_text(json, "s.agewalk.json");
      ADD_FAILURE() << json;
    } catch (const LoadError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("s.agewalk.json"), std::string::npos) << m;
      EXPECT_NE(m.find(key), std::string::npos) << m;
      EXPECT_NE(m.find(allowed), std::string::npos) << m;
    }
  };
  const std::string sample = read_text_file(std::string(AGEWALK_SOURCE_DIR) + "/sample_sessions/young-vs-elderly.agewalk.json");
  auto with = [&](const char* key, nlohmann::json value) {
    nlohmann::json j = nlohmann::json::parse(sample);
    j[key] = value;
    return j.dump();
  };
  fails(with("charts", {"knee", "spine"}), "charts[1]", "gait-diagram");
  fails(with("video", {{"camera", "drone"}}), "video.camera", "three-quarter");
  fails(with("video", {{"layout", "diagonal"}}), "video.layout", "lanes");
  fails(with("video", {{"body", "fur"}}), "video.body", "\"solid\" or \"both\"");
  fails(with("video", {{"forces", "yes"}}), "video.forces", "true or false");
  fails(with("charts", {"grf", "knee-moment"}), "charts[1]", "ankle-power");
  // A video's sides must be even (H.264), said by the loader rather than when the video is written.
  fails(with("video", {{"width", 1921}}), "video.width", "must be even");
  fails(with("video", {{"height", 721}}), "video.height", "must be even");
  // A leg length out of proportion with the height, named as a key of the file (it was said, without the
  // file and the key, when the subject was walked).
  {
    nlohmann::json legs = nlohmann::json::parse(sample);
    legs["subjects"][0]["height"] = 1.65;
    legs["subjects"][0]["leg_length"] = 1.2;
    fails(legs.dump(), "subjects[0].leg_length", "45-58 %");
  }
  nlohmann::json j = nlohmann::json::parse(sample);
  j["charts"] = {"metrics", "com-top", "grf", "hip-power"};
  j["video"] = {{"layout", "lanes"}, {"body", "both"}, {"forces", true}};
  const Session ok = Session::from_json_text(j.dump(), "s");
  EXPECT_EQ(ok.charts.size(), 4u);
  EXPECT_EQ(ok.video.layout, "lanes");
  EXPECT_EQ(ok.video.body, "both");
  EXPECT_TRUE(ok.video.forces);
  // Saved and read again, the views stay as they were.
  const Session again = Session::from_json_text(ok.to_json_text(), "s");
  EXPECT_EQ(again.video.body, "both");
  EXPECT_TRUE(again.video.forces);
  EXPECT_EQ(again.charts, ok.charts);
}

// A clip shorter than a stride is still shown with each subject's whole trial (charts, measured labels).
TEST(StudyForClock, AShortClockStillRecordsWholeTrials) {
  Session s;
  Subject a;
  a.age = 25;
  s.subjects.push_back(a);
  StudyOptions o;
  o.strides = 10;
  const StudyResult shortclip = run_study_for_clock(s, o, 0.5);
  EXPECT_GE(shortclip.subjects[0].metrics.strides, 9);
  EXPECT_GT(shortclip.subjects[0].metrics.speed_mps, 1.0);
  EXPECT_GT(shortclip.subjects[0].metrics.cadence_spm, 100.0);
  // A clock longer than the strides records as long as the clock.
  const StudyResult longclip = run_study_for_clock(s, o, 30.0);
  EXPECT_NEAR(longclip.subjects[0].trial.time.back(), 30.0, 0.2);
}

// The pelvis as a gait lab reports the right side (clinical convention): rotated forward at its own heel
// strike (Perry & Burnfield: about 4-5 deg) and back at the other's; up in its own loading response, where
// the swinging side drops.
TEST(PelvisAngles, RightSideForwardAtItsHeelStrikeAndUpInItsLoadingResponse) {
  const SubjectResult s = walk_at(25, 1.3);
  const auto& rot = s.curves.mean[index(Angle::PelvisRotation)];
  const auto& obl = s.curves.mean[index(Angle::PelvisObliquity)];
  EXPECT_GT(rot[0], 3.0);
  EXPECT_LT(rot[50], -3.0);
  EXPECT_GT(obl[15], 2.0);
  EXPECT_LT(obl[65], -2.0);
}
