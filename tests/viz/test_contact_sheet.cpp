// The feet over one stride, frame by frame, for each sample subject: the sheet is written where a person
// looks at it (build/test-output/viz), and the motion it shows is checked where a teacher would look.
#include "viz/contact_sheet.h"

#include "tests/support/sample_study.h"

#include <gtest/gtest.h>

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
