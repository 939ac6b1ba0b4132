// The chronophotograph of one stride (Marey): which frames it shows, and the picture's size and ink, written
// where a person looks at it (build/test-output/viz).
#include "viz/strobe.h"
#include "viz/fonts.h"

#include "tests/support/image_difference.h"
#include "tests/support/sample_study.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

using namespace agewalk;

// A figure every 5 % of the cycle: 21 of them from one right heel strike to the next, the pelvis moving on
// all the way, one stride (as measured from the footprints, within 3 %) from the first to the last.
TEST(Strobe, OneStrideAFigureEveryFivePercent) {
  const StudyResult& study = test::sample_study(12.0);
  for (const SubjectResult& s : study.subjects) {
    const std::vector<std::size_t> f = strobe_frames(s.trial);
    ASSERT_EQ(f.size(), 21u) << s.trial.label;
    const auto x = [&](std::size_t k) { return s.trial.joints[f[k]][index(Joint::HumanoidRoot)].x; };
    for (std::size_t k = 1; k < f.size(); ++k) EXPECT_GT(x(k), x(k - 1)) << s.trial.label << " figure " << k;
    EXPECT_NEAR(x(20) - x(0), s.metrics.stride_length_m, 0.03 * s.metrics.stride_length_m) << s.trial.label;
  }
  StrobeOptions every10;
  every10.every_pct = 10;
  EXPECT_EQ(strobe_frames(study.subjects[0].trial, every10).size(), 11u);
}

// One strip per subject; spread apart, the picture grows by the spread for each figure; each strip has its
// figures in it (ink in the strip's middle rows).
TEST(Strobe, OneStripPerSubjectWithItsFigures) {
  const StudyResult& study = test::sample_study(12.0);
  StrobeOptions o;
  const std::string png = strobe_png(study, o);
  const cv::Mat img = cv::imdecode(cv::Mat(1, static_cast<int>(png.size()), CV_8UC1, const_cast<char*>(png.data())), cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.rows, static_cast<int>(study.subjects.size()) * o.strip_height);
  for (std::size_t i = 0; i < study.subjects.size(); ++i) {
    const cv::Mat middle = img(cv::Rect(0, static_cast<int>(i) * o.strip_height + o.strip_height / 3, img.cols, o.strip_height / 3));
    cv::Mat grey;
    cv::extractChannel(middle, grey, 1);
    EXPECT_GT(cv::countNonZero(grey < 200), 500) << "strip " << i;
  }
  StrobeOptions spread = o;
  spread.spread_m = 0.3;
  const std::string wide = strobe_png(study, spread);
  const cv::Mat w = cv::imdecode(cv::Mat(1, static_cast<int>(wide.size()), CV_8UC1, const_cast<char*>(wide.data())), cv::IMREAD_COLOR);
  const double scale = (o.strip_height - 24 - 38) / 1.95;  // px per metre (the sample subjects are under 1.74 m)
  double widest = 0;  // the longest stride's pelvis travel
  for (const SubjectResult& s : study.subjects) {
    const std::vector<std::size_t> f = strobe_frames(s.trial);
    widest = std::max(widest, s.trial.joints[f.back()][0].x - s.trial.joints[f.front()][0].x);
  }
  EXPECT_NEAR(w.cols, (widest + 20 * 0.3 + 0.45 + 0.65) * scale, 2.0);
  const std::string dir = std::string(AGEWALK_BINARY_DIR) + "/test-output/viz";
  std::filesystem::create_directories(dir);
  write_strobe(study, dir + "/strobe-young-vs-elderly.png", o);
  write_strobe(study, dir + "/strobe-young-vs-elderly-spread.png", spread);
  EXPECT_TRUE(std::filesystem::exists(dir + "/strobe-young-vs-elderly.png"));
}

// A subject called 张伟 or Ελένη keeps the name in the strip's title: drawn with the script font, not as
// the question marks OpenCV's own fonts print for characters they lack.
TEST(Strobe, TitlesInChineseAndGreekKeepTheirGlyphs) {
  if (script_font_file().empty()) GTEST_SKIP() << "no font with CJK glyphs installed";
  StudyResult study = test::sample_study(12.0);
  auto title_of = [&](const std::string& label) {
    study.subjects[0].trial.label = label;
    const std::string png = strobe_png(study, StrobeOptions{});
    const cv::Mat img = cv::imdecode(cv::Mat(1, static_cast<int>(png.size()), CV_8UC1, const_cast<char*>(png.data())), cv::IMREAD_COLOR);
    return img(cv::Rect(0, 0, 120, 24)).clone();  // the label at the title's start
  };
  const cv::Mat question_marks = title_of("??????"), chinese = title_of("张伟"), greek = title_of("Ελένη");
  cv::Mat diff;
  cv::absdiff(chinese, question_marks, diff);
  EXPECT_GT(cv::countNonZero(diff.reshape(1) > 60), 40);  // other shapes than six question marks
  cv::absdiff(greek, question_marks, diff);
  EXPECT_GT(cv::countNonZero(diff.reshape(1) > 60), 40);
  cv::Mat ink;
  cv::extractChannel(chinese, ink, 1);
  EXPECT_GT(cv::countNonZero(ink < 160), 30);  // and they are drawn
}

// The strip as a picture, against its image baseline (tests/viz/baselines/strobe.png, vtkImageDifference as
// the renderer's baselines); AGEWALK_UPDATE_BASELINES=1 rewrites it.
TEST(Strobe, TheSampleStripMatchesItsBaseline) {
  const StudyResult& study = test::sample_study(12.0);
  const std::string dir = std::string(AGEWALK_BINARY_DIR) + "/test-output/viz";
  std::filesystem::create_directories(dir);
  const std::string png = dir + "/strobe-baseline.png", want = std::string(AGEWALK_SOURCE_DIR) + "/tests/viz/baselines/strobe.png";
  write_strobe(study, png, StrobeOptions{});
  if (std::getenv("AGEWALK_UPDATE_BASELINES")) {
    std::filesystem::copy_file(png, want, std::filesystem::copy_options::overwrite_existing);
    return;
  }
  const double e = test::image_difference(test::read_png(png), test::read_png(want), dir + "/strobe-baseline.diff.png");
  std::printf("strobe: thresholded error %.4f\n", e);
  EXPECT_LT(e, 10.0);
}
