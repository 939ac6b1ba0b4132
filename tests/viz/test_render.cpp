// Offscreen rendering under Xvfb: the frame has content, and the video holds what the renderer drew.
#include "viz/crowd.h"
#include "viz/renderer.h"
#include "tests/support/sample_study.h"
#include "viz/video.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <unistd.h>

using namespace agewalk;

namespace {

const StudyResult& study() { return test::sample_study(2.0); }

// Pixels near a colour (BGR), as a fraction of the image.
double share(const std::vector<unsigned char>& bgr, int b, int g, int r) {
  std::size_t n = 0;
  for (std::size_t i = 0; i + 2 < bgr.size(); i += 3)
    if (std::abs(bgr[i] - b) < 40 && std::abs(bgr[i + 1] - g) < 40 && std::abs(bgr[i + 2] - r) < 40) ++n;
  return static_cast<double>(n) / static_cast<double>(bgr.size() / 3);
}

Renderer small_renderer(int width, int height) {
  RenderOptions o;
  o.width = width;
  o.height = height;
  return Renderer(study(), o);
}

}  // namespace

TEST(Render, FrameShowsBothWalkersWithTheirSideColours) {
  if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no X server (run under xvfb-run)";
  Renderer r = small_renderer(640, 360);
  r.draw(1.0);
  const std::vector<unsigned char>& img = r.grab_bgr();
  ASSERT_EQ(img.size(), 640u * 360u * 3u);
  EXPECT_GT(share(img, 67, 160, 46), 0.001);   // right side, green
  EXPECT_GT(share(img, 50, 60, 214), 0.001);   // left side, red
  EXPECT_GT(share(img, 56, 46, 41), 0.05);     // the title bar
  // Not blank: many distinct grey levels.
  std::vector<int> seen(256, 0);
  for (std::size_t i = 1; i < img.size(); i += 3) seen[img[i]] = 1;
  int levels = 0;
  for (int v : seen) levels += v;
  EXPECT_GT(levels, 60);
  // The two walkers are in their own halves: green in both.
  std::vector<unsigned char> left, right;
  for (int y = 60; y < 360; ++y)
    for (int x = 0; x < 640; ++x) {
      auto& dst = x < 320 ? left : right;
      const unsigned char* p = &img[(static_cast<std::size_t>(y) * 640 + static_cast<std::size_t>(x)) * 3];
      dst.insert(dst.end(), p, p + 3);
    }
  EXPECT_GT(share(left, 67, 160, 46), 0.001);
  EXPECT_GT(share(right, 67, 160, 46), 0.001);
  // The charts along the bottom carry both subjects' curves in their colours (blue, orange).
  const std::size_t from = static_cast<std::size_t>(360 - 110) * 640 * 3;
  const std::vector<unsigned char> bottom(img.begin() + static_cast<std::ptrdiff_t>(from), img.end());
  EXPECT_GT(share(bottom, 180, 90, 31), 0.003);
  EXPECT_GT(share(bottom, 20, 120, 230), 0.003);
}

TEST(Video, DecodesWithTheRequestedSizeFramesAndRateAndHoldsTheRenderedFrames) {
  if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no X server (run under xvfb-run)";
  Renderer r = small_renderer(320, 240);
  VideoOptions v;
  v.fps = 10;
  v.duration = 1.5;
  const std::string path = ::testing::TempDir() + "/agewalk-test-" + std::to_string(::getpid()) + ".mp4";
  const VideoReport rep = write_video(r, study(), path, v);
  EXPECT_EQ(rep.frames, 15);
  const VideoProbe p = probe_video(rep.path);
  EXPECT_EQ(p.frames, 15);
  EXPECT_EQ(p.width, 320);
  EXPECT_EQ(p.height, 240);
  EXPECT_NEAR(p.fps, 10.0, 0.01);
  // Frame 7 of the video is the renderer's picture at t = 0.7 s (within the codec's loss).
  cv::VideoCapture cap(rep.path);
  cv::Mat frame;
  for (int k = 0; k <= 7; ++k) ASSERT_TRUE(cap.read(frame));
  r.draw(0.7);
  const std::vector<unsigned char>& want = r.grab_bgr();
  double diff = 0;
  for (std::size_t i = 0; i < want.size(); ++i) diff += std::abs(static_cast<int>(frame.data[i]) - static_cast<int>(want[i]));
  diff /= static_cast<double>(want.size());
  EXPECT_LT(diff, 6.0);
  // A later frame differs: the walkers move.
  r.draw(1.2);
  const std::vector<unsigned char>& later = r.grab_bgr();
  double moved = 0;
  for (std::size_t i = 0; i < later.size(); ++i) moved += std::abs(static_cast<int>(frame.data[i]) - static_cast<int>(later[i]));
  EXPECT_GT(moved / static_cast<double>(later.size()), diff);
  std::remove(rep.path.c_str());
}

// *.avi is Motion-JPEG, as the options say, and a video named by a symbolic link is written through it.
TEST(Video, AnAviIsMotionJpegAndALinkIsWrittenThrough) {
  if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no X server (run under xvfb-run)";
  namespace fs = std::filesystem;
  const std::string dir = ::testing::TempDir() + "/agewalk-video-link-" + std::to_string(::getpid());
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::create_symlink("take.avi", dir + "/latest.avi");
  Renderer r = small_renderer(320, 240);
  VideoOptions v;
  v.fps = 10;
  v.duration = 0.5;
  const VideoReport rep = write_video(r, study(), dir + "/latest.avi", v);
  EXPECT_EQ(rep.codec, "mjpeg");
  EXPECT_TRUE(fs::is_symlink(dir + "/latest.avi"));
  ASSERT_TRUE(fs::is_regular_file(dir + "/take.avi"));
  cv::VideoCapture cap(dir + "/take.avi");
  ASSERT_TRUE(cap.isOpened());
  const int fourcc = static_cast<int>(cap.get(cv::CAP_PROP_FOURCC));
  EXPECT_EQ(fourcc, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'));
  EXPECT_EQ(probe_video(dir + "/take.avi").frames, 5);
  fs::remove_all(dir);
}

// At 1920x1080, the size of the default video, the encoded frame keeps the rendered one's detail: a gross
// loss (text, dashes and grid lines dropped, a shifted or recoloured frame) fails. Here about 1 % of the
// chart row's pixels differ by more than 60; a bitrate-capped encoder reached 1.2 % within this one
// second and much more over a longer video.
TEST(Video, EncodedFramesKeepTheChartsLegible) {
  if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no X server (run under xvfb-run)";
  Renderer r = small_renderer(1920, 1080);
  VideoOptions v;
  v.fps = 30;
  v.duration = 1.0;
  const std::string path = ::testing::TempDir() + "/agewalk-quality-" + std::to_string(::getpid()) + ".mp4";
  const VideoReport rep = write_video(r, study(), path, v);
  cv::VideoCapture cap(rep.path);
  cv::Mat frame;
  for (int k = 0; k <= 20; ++k) ASSERT_TRUE(cap.read(frame));
  r.draw(20 / 30.0);
  const std::vector<unsigned char>& want = r.grab_bgr();
  // The chart row (the bottom third): the share of pixels off by more than 60 in some channel. Lost
  // text strokes, dashes and grid lines show up there; the codec's usual softening does not.
  const std::size_t from = static_cast<std::size_t>(1080 - 360) * 1920 * 3;
  std::size_t off = 0, n = 0;
  for (std::size_t i = from; i + 2 < want.size(); i += 3, ++n) {
    int worst = 0;
    for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(static_cast<int>(frame.data[i + c]) - static_cast<int>(want[i + c])));
    if (worst > 60) ++off;
  }
  const double share = static_cast<double>(off) / static_cast<double>(n);
  std::printf("%s: %.3f %% of the chart row's pixels off by more than 60\n", rep.codec.c_str(), 100 * share);
  EXPECT_LT(share, 0.02);
  std::remove(rep.path.c_str());
}

// A crowd's frames: the floor and the walkers in their age colours in every one, whatever the crowd's size
// (its points were once taken for bounds before they held anything, which left some videos blank).
TEST(Crowd, EveryCrowdShowsItsFloorAndItsWalkers) {
  for (int walkers : {1, 5, 60}) {
    CrowdOptions o;
    o.walkers = walkers;
    o.duration = 2;
    o.width = 640, o.height = 360;
    CrowdRenderer crowd(o);
    crowd.draw(1.0);
    const std::vector<unsigned char>& rgb = crowd.grab_rgb();
    ASSERT_EQ(rgb.size(), 640u * 360u * 3u);
    long floor = 0, coloured = 0;
    for (std::size_t i = 0; i < rgb.size(); i += 3) {
      const int r = rgb[i], g = rgb[i + 1], b = rgb[i + 2];
      floor += std::abs(r - g) < 12 && std::abs(g - b) < 16 && r > 120 && r < 235;  // the grey floor, lit
      coloured += std::max({r, g, b}) - std::min({r, g, b}) > 70;                   // blue to orange walkers
    }
    EXPECT_GT(floor, 640 * 360 / 10) << walkers << " walkers";
    EXPECT_GT(coloured, 20 * walkers < 400 ? 20 * walkers : 400) << walkers << " walkers";
  }
}

// The plaza: its floor, its fountain's water in the middle of the picture, and the walkers round it.
TEST(Crowd, ThePlazaShowsItsFountainInTheMiddleWithItsWalkersRoundIt) {
  CrowdOptions o;
  o.walkers = 120;
  o.duration = 2;
  o.width = 640, o.height = 360;
  o.scene = CrowdScene::Plaza;
  CrowdRenderer crowd(o);
  crowd.draw(1.0);
  const std::vector<unsigned char>& rgb = crowd.grab_rgb();
  long water = 0, water_x = 0, water_y = 0, coloured = 0;
  for (std::size_t i = 0; i < rgb.size(); i += 3) {
    const int r = rgb[i], g = rgb[i + 1], b = rgb[i + 2];
    const long px = static_cast<long>(i / 3 % 640), py = static_cast<long>(i / 3 / 640);
    if (b > r + 40 && b > g + 10 && g > r + 20 && b > 150) {  // the water's blue-green, not a young walker's blue
      ++water;
      water_x += px;
      water_y += py;
    }
    coloured += std::max({r, g, b}) - std::min({r, g, b}) > 70;
  }
  ASSERT_GT(water, 400);
  EXPECT_NEAR(static_cast<double>(water_x) / static_cast<double>(water), 320, 64);
  EXPECT_NEAR(static_cast<double>(water_y) / static_cast<double>(water), 180, 72);
  EXPECT_GT(coloured, 2000);
}
