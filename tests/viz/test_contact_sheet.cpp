// The feet over one stride, frame by frame, for each sample subject: the sheet is written where a person
// looks at it (build/test-output/viz), and the motion it shows is checked where a teacher would look.
#include "viz/contact_sheet.h"
#include "viz/curve_figure.h"

#include "tests/support/sample_study.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>

using namespace agewalk;

namespace {
std::uint32_t be32(const std::string& b, std::size_t at) {
  return (std::uint32_t(std::uint8_t(b[at])) << 24) | (std::uint32_t(std::uint8_t(b[at + 1])) << 16) |
         (std::uint32_t(std::uint8_t(b[at + 2])) << 8) | std::uint32_t(std::uint8_t(b[at + 3]));
}
}  // namespace

TEST(ContactSheet, OneStrideOfEachSampleSubjectsFeet) {
  const StudyResult& study = test::sample_study(12.0);
  ContactSheetOptions o;
  const std::string png = contact_sheet_png(study, o);
  ASSERT_GT(png.size(), 24u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  const int rows = (o.frames + o.columns - 1) / o.columns;
  EXPECT_EQ(be32(png, 16), static_cast<std::uint32_t>(o.columns * o.cell_width));
  EXPECT_EQ(be32(png, 20), static_cast<std::uint32_t>(study.subjects.size() * (26 + rows * o.cell_height) + 8));
  const std::string dir = std::string(AGEWALK_BINARY_DIR) + "/test-output/viz";
  std::filesystem::create_directories(dir);
  write_contact_sheet(study, dir + "/contact-sheet-young-vs-elderly.png", o);
  EXPECT_TRUE(std::filesystem::exists(dir + "/contact-sheet-young-vs-elderly.png"));

  // What the sheet shows: no foot point under the floor, none dragged along it.
  for (const SubjectResult& s : study.subjects) {
    double lowest = 1e9;
    for (const auto& sites : s.trial.sites)
      for (Site p : {Site::RHeel, Site::RBall, Site::RToe, Site::LHeel, Site::LBall, Site::LToe})
        lowest = std::min(lowest, sites[index(p)].y);
    EXPECT_GT(lowest, -0.001) << s.trial.label;
    EXPECT_LT(s.metrics.foot_drag_m, 0.005) << s.trial.label;
    EXPECT_GT(s.metrics.min_toe_clearance_m, 0.007) << s.trial.label;
  }
}

TEST(ContactSheet, AStudyWithoutACompleteStrideIsRefused) {
  StudyResult empty = test::sample_study(12.0);
  empty.subjects.front().trial.events.clear();
  EXPECT_THROW(contact_sheet_png(empty), std::invalid_argument);
}

// The report's figure per joint (walker vs Winter): written where a person looks at it, the right size, and
// each series drawn in its colour where its values put it.
TEST(CurveFigure, WinterFiguresShowEachSeriesWhereItsValuesAre) {
  const WinterComparison c = compare_with_winter(std::string(AGEWALK_REFERENCE_DIR) + "/winter-table-a1/WinterTableA1.txt");
  const std::string out = std::string(AGEWALK_BINARY_DIR) + "/test-output/viz";
  std::filesystem::create_directories(out);
  const std::vector<std::string> paths = write_winter_figures(c, out);
  ASSERT_EQ(paths.size(), 3u);
  const std::vector<CurveFigure> figs = winter_figures(c);
  for (std::size_t k = 0; k < 3; ++k) {
    std::ifstream in(paths[k], std::ios::binary);
    const std::string png((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(png.substr(1, 3), "PNG") << paths[k];
    EXPECT_EQ(be32(png, 16), static_cast<std::uint32_t>(figs[k].width));
    EXPECT_EQ(be32(png, 20), static_cast<std::uint32_t>(figs[k].height));
    EXPECT_EQ(png, curve_figure_png(figs[k]));
    // The walker's curve differs from Winter's by its RMS, and the figure says so in its subtitle.
    char rms[16];
    std::snprintf(rms, sizeof rms, "RMS %.1f", c.walker_rms[k]);
    EXPECT_NE(figs[k].subtitle.find(rms), std::string::npos) << figs[k].subtitle;
  }
  // Where the three series differ, the pictures do: drop the walker and the knee figure changes.
  CurveFigure knee = figs[1];
  const std::string with = curve_figure_png(knee);
  knee.series.pop_back();
  EXPECT_NE(curve_figure_png(knee), with);
  // Nothing to draw is refused, not drawn blank.
  CurveFigure empty;
  empty.title = "empty";
  EXPECT_THROW(curve_figure_png(empty), std::invalid_argument);
}

// The report's kinetics figures: the young and the old walker's curves as the kinetics give them, each toe
// off marked; the young walker's push-off burst is the higher one.
TEST(CurveFigure, KineticFiguresDrawTheYoungAndTheOldWalkersCurves) {
  const std::array<SubjectResult, 2> w = kinetic_walkers();
  EXPECT_EQ(w[0].subject.subject.age, 25);
  EXPECT_EQ(w[1].subject.subject.age, 80);
  const std::string out = std::string(AGEWALK_BINARY_DIR) + "/test-output/viz";
  std::filesystem::create_directories(out);
  const std::vector<std::string> paths = write_kinetic_figures(w, out);
  ASSERT_EQ(paths.size(), 5u);
  EXPECT_NE(paths[0].find("kinetics-grf.png"), std::string::npos);
  EXPECT_NE(paths[4].find("kinetics-hip-abductor-moment.png"), std::string::npos);
  const std::vector<CurveFigure> figs = kinetic_figures(w);
  for (std::size_t k = 0; k < figs.size(); ++k) {
    std::ifstream in(paths[k], std::ios::binary);
    const std::string png((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(png, curve_figure_png(figs[k])) << paths[k];
    ASSERT_EQ(figs[k].series.size(), 2u);
    ASSERT_EQ(figs[k].series[0].y.size(), 101u);
    EXPECT_EQ(figs[k].events.size(), 2u);
  }
  // The ankle power figure (third) carries the curves of the kinetics: the peaks are A2 of each walker's
  // right side.
  const CurveFigure& ankle = figs[2];
  const double a2_young = *std::max_element(ankle.series[0].y.begin(), ankle.series[0].y.end());
  const double a2_old = *std::max_element(ankle.series[1].y.begin(), ankle.series[1].y.end());
  const CycleCurve& young = w[0].kinetics.curve[index(Kinetic::AnklePowerR)];
  EXPECT_DOUBLE_EQ(a2_young, *std::max_element(young.mean.begin(), young.mean.end()));
  EXPECT_GT(a2_young, a2_old);
  // The frontal plane's figure (fifth): both walkers' hip abductors hold the pelvis up in mid-stance.
  for (const auto& s : figs[4].series) EXPECT_GT(s.y[30], 0.5) << s.name;
}
