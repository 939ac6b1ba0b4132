// End to end: agewalk-cli render and snapshot, read back by ffprobe and OpenCV-independent checks.
#include "tests/support/shell.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace {

using Result = agewalk::test::ShellRun;
using agewalk::test::cli;
Result sh(const std::string& cmd) { return agewalk::test::shell(cmd); }

const std::string kSession = std::string(AGEWALK_SOURCE_DIR) + "/sample_sessions/young-vs-elderly.agewalk.json";

std::string temp(const std::string& name) {
  return ::testing::TempDir() + "/agewalk-render-" + std::to_string(::getpid()) + "-" + name;
}

// ffprobe's view of the first video stream: codec_name, width, height, nb_read_frames, r_frame_rate.
std::map<std::string, std::string> ffprobe(const std::string& path) {
  const Result r = sh("ffprobe -v error -select_streams v:0 -count_frames -show_entries "
                   "stream=codec_name,width,height,nb_read_frames,r_frame_rate -of default=noprint_wrappers=1 '" +
                   path + "'");
  std::map<std::string, std::string> m;
  std::size_t at = 0;
  while (at < r.out.size()) {
    const std::size_t end = r.out.find('\n', at);
    const std::string line = r.out.substr(at, end == std::string::npos ? std::string::npos : end - at);
    const std::size_t eq = line.find('=');
    if (eq != std::string::npos) m[line.substr(0, eq)] = line.substr(eq + 1);
    if (end == std::string::npos) break;
    at = end + 1;
  }
  return m;
}

#define SKIP_WITHOUT_X \
  if (!std::getenv("DISPLAY")) GTEST_SKIP() << "rendering needs an X server (run under xvfb-run)"

}  // namespace

TEST(RenderCli, ShortExportDecodesWithTheRequestedSizeFramesRateAndCodec) {
  SKIP_WITHOUT_X;
  const std::string out = temp("short.mp4");
  const Result r = cli("render " + kSession + " --output " + out + " --width 640 --height 360 --fps 25 --duration 1.2");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("30 frames"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("frames/s"), std::string::npos) << r.out;  // progress and speed on stderr
  auto p = ffprobe(out);
  EXPECT_EQ(p["codec_name"], "h264");
  EXPECT_EQ(p["width"], "640");
  EXPECT_EQ(p["height"], "360");
  EXPECT_EQ(p["nb_read_frames"], "30");
  EXPECT_EQ(p["r_frame_rate"], "25/1");
  std::filesystem::remove(out);
}

TEST(RenderCli, SlowMotionWritesTwiceTheFramesForTheSameClock) {
  SKIP_WITHOUT_X;
  const std::string out = temp("slow.mp4");
  const Result r = cli("render " + kSession + " --output " + out + " --width 640 --height 360 --fps 20 --duration 1 --speed 0.5 --charts none");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(ffprobe(out)["nb_read_frames"], "40");
  std::filesystem::remove(out);
}

TEST(RenderCli, FfmpegPathAlsoWritesH264) {
  SKIP_WITHOUT_X;
  const std::string out = temp("ffmpeg.mp4");
  const Result r = sh("AGEWALK_NO_GSTREAMER=1 " + std::string(AGEWALK_CLI) + " render " + kSession + " --output " + out +
                   " --width 640 --height 360 --fps 10 --duration 1 --layout lanes --camera three-quarter --charts metrics,com-top");
  ASSERT_EQ(r.code, 0) << r.out;
  auto p = ffprobe(out);
  EXPECT_EQ(p["codec_name"], "h264");
  EXPECT_EQ(p["nb_read_frames"], "10");
  std::filesystem::remove(out);
}

TEST(RenderCli, StridesSetTheLengthOfTheVideo) {
  SKIP_WITHOUT_X;
  const std::string out = temp("strides.mp4");
  const Result r = cli("render " + kSession + " --output " + out + " --width 640 --height 360 --fps 10 --strides 3 --charts none");
  ASSERT_EQ(r.code, 0) << r.out;
  // Three strides after two warm-up strides, about a second each: 3 to 6 s of clock.
  const int frames = std::atoi(ffprobe(out)["nb_read_frames"].c_str());
  EXPECT_GT(frames, 30);
  EXPECT_LT(frames, 65);
  std::filesystem::remove(out);
}

TEST(RenderCli, UnknownViewNamesAreRefusedBeforeRendering) {
  const std::string out = temp("never.mp4");
  for (const std::string bad : {"--layout diagonal", "--camera drone", "--charts knee,spine", "--body fur"}) {
    const Result r = cli("render " + kSession + " --output " + out + " " + bad);
    EXPECT_EQ(r.code, 2) << bad << ": " << r.out;
    EXPECT_FALSE(std::filesystem::exists(out));
  }
  const Result r = cli("render " + kSession + " --output " + out + " --charts knee,spine");
  EXPECT_NE(r.out.find("spine"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("gait-diagram"), std::string::npos) << r.out;  // the allowed names
}

TEST(RenderCli, SnapshotWritesAPngOfTheRequestedSize) {
  SKIP_WITHOUT_X;
  const std::string out = temp("snap.png");
  const Result r = cli("snapshot " + kSession + " --time 1.5 --output " + out + " --width 800 --height 450 --layout stacked");
  ASSERT_EQ(r.code, 0) << r.out;
  auto p = ffprobe(out);
  EXPECT_EQ(p["width"], "800");
  EXPECT_EQ(p["height"], "450");
  std::filesystem::remove(out);
}

// A crowd: its people walked and drawn in the corridor or on the plaza, the video as long as asked; a crowd
// with a session, an unknown scene and a scene without a crowd are refused.
TEST(RenderCli, ACrowdWalksTheCorridorOrThePlazaAsAVideo) {
  SKIP_WITHOUT_X;
  const std::string out = temp("crowd.mp4");
  const Result r = cli("render --crowd 24 --duration 1 --width 640 --height 360 --output " + out);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("24 people walked"), std::string::npos) << r.out;
  auto p = ffprobe(out);
  EXPECT_EQ(p["nb_read_frames"], "30");
  EXPECT_EQ(p["width"], "640");
  const Result ghost = cli("render --crowd 4 --layout ghost --output " + out);
  EXPECT_EQ(ghost.code, 2) << ghost.out;
  EXPECT_NE(ghost.out.find("--layout does not apply"), std::string::npos) << ghost.out;
  const Result plaza = cli("render --crowd 24 --scene plaza --duration 1 --width 640 --height 360 --output " + out);
  ASSERT_EQ(plaza.code, 0) << plaza.out;
  EXPECT_EQ(ffprobe(out)["nb_read_frames"], "30");
  const Result park = cli("render --crowd 4 --scene park --output " + out);
  EXPECT_EQ(park.code, 2) << park.out;
  EXPECT_NE(park.out.find("--scene"), std::string::npos) << park.out;
  const Result alone = cli("render " + kSession + " --scene plaza --output " + out);
  EXPECT_EQ(alone.code, 2) << alone.out;
  EXPECT_NE(alone.out.find("--scene: places a crowd"), std::string::npos) << alone.out;
  const Result both = cli("render --crowd 4 " + kSession + " --output " + out);
  EXPECT_EQ(both.code, 2) << both.out;
  EXPECT_NE(both.out.find("--crowd"), std::string::npos) << both.out;
  std::filesystem::remove(out);
}
