// Baseline images: known poses rendered offscreen and compared with the PNGs in tests/viz/baselines
// through vtkImageDifference (the comparison VTK's own regression tests use). A failing case keeps its
// image and the difference under the build's test-output folder. AGEWALK_UPDATE_BASELINES=1 rewrites
// the baselines instead (then look at them before committing).
#include "viz/renderer.h"
#include "tests/support/image_difference.h"
#include "tests/support/sample_study.h"

#include <gtest/gtest.h>
#include <vtkImageData.h>
#include <vtkImageDifference.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkSmartPointer.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

using namespace agewalk;

namespace {

const StudyResult& study() { return test::sample_study(3.0); }

std::string baseline(const std::string& name) { return std::string(AGEWALK_SOURCE_DIR) + "/tests/viz/baselines/" + name + ".png"; }
std::string output(const std::string& name) {
  const std::string dir = std::string(AGEWALK_BINARY_DIR) + "/test-output/viz";
  std::filesystem::create_directories(dir);
  return dir + "/" + name;
}

using test::read_png;

// Renders the case, compares it with its baseline; returns the error.
double check(const std::string& name, const RenderOptions& o, double t) {
  Renderer r(study(), o);
  r.draw(t);
  const std::string png = output(name + ".png");
  r.save_png(png);
  if (std::getenv("AGEWALK_UPDATE_BASELINES")) {
    std::filesystem::copy_file(png, baseline(name), std::filesystem::copy_options::overwrite_existing);
    return 0;
  }
  const auto got = read_png(png), want = read_png(baseline(name));
  int gd[3], wd[3];
  got->GetDimensions(gd);
  want->GetDimensions(wd);
  if (gd[0] != wd[0] || gd[1] != wd[1]) {
    ADD_FAILURE() << name << ": " << gd[0] << "x" << gd[1] << " against a baseline of " << wd[0] << "x" << wd[1];
    return 1e9;
  }
  const double e = test::image_difference(got, want, output(name + ".diff.png"));
  std::printf("%s: thresholded error %.4f\n", name.c_str(), e);
  return e;
}

// Small differences (another CPU's rasteriser, font hinting) stay well under this; a moved limb, a
// missing curve or a shifted label do not (see DifferentPicturesFailTheComparison).
constexpr double kThreshold = 10.0;

void keep_or_clean(const std::string& name, bool passed) {
  if (!passed) {
    std::printf("kept %s and %s\n", output(name + ".png").c_str(), output(name + ".diff.png").c_str());
    return;
  }
  std::remove(output(name + ".png").c_str());
  std::remove(output(name + ".diff.png").c_str());
}

#define SKIP_WITHOUT_X \
  if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no X server (run under xvfb-run)"

RenderOptions side_view() {
  RenderOptions o;
  o.width = 640;
  o.height = 360;
  o.title = false;
  o.charts.clear();
  return o;
}
RenderOptions chart_panel() {
  RenderOptions o;
  o.width = 960;
  o.height = 300;
  o.title = false;
  o.scene = false;
  o.charts = {ChartKind::Hip, ChartKind::Knee, ChartKind::Ankle};
  return o;
}
RenderOptions gait_diagram() {
  RenderOptions o;
  o.width = 640;
  o.height = 240;
  o.title = false;
  o.scene = false;
  o.charts = {ChartKind::GaitDiagram};
  return o;
}

// The kinetics estimated from the motion, as the app's kinetics tab and `--charts` draw them.
RenderOptions kinetic_panel() {
  RenderOptions o;
  o.width = 1280;
  o.height = 300;
  o.title = false;
  o.scene = false;
  o.charts = {ChartKind::Grf, ChartKind::AnkleMoment, ChartKind::AnklePower, ChartKind::KneePower, ChartKind::HipPower};
  return o;
}

// Renders the case at t = 1.8 s and expects it to match its baseline; keeps the images when it does not.
void expect_matches_baseline(const std::string& name, const RenderOptions& o) {
  const double e = check(name, o, 1.8);
  EXPECT_LT(e, kThreshold) << name;
  keep_or_clean(name, e < kThreshold);
}

}  // namespace

TEST(Baseline, SideViewOfBothWalkers) {
  SKIP_WITHOUT_X;
  expect_matches_baseline("side-view", side_view());
}

TEST(Baseline, ChartPanel) {
  SKIP_WITHOUT_X;
  expect_matches_baseline("chart-panel", chart_panel());
}

TEST(Baseline, KineticCharts) {
  SKIP_WITHOUT_X;
  expect_matches_baseline("kinetic-charts", kinetic_panel());
}

// The solid body in every layout (side camera) and from every camera (side by side): the bodies, their
// colours, shoes and shadows where they were when the baselines were looked at.
TEST(Baseline, SolidBodyInEveryLayoutAndFromEveryCamera) {
  SKIP_WITHOUT_X;
  auto solid = [](Layout l, Camera c) {
    RenderOptions o;
    o.width = 480;
    o.height = 270;
    o.title = false;
    o.charts.clear();
    o.layout = l;
    o.camera = c;
    o.style.body = BodyLook::Solid;
    return o;
  };
  for (Layout l : {Layout::SideBySide, Layout::Stacked, Layout::Lanes, Layout::Ghost})
    expect_matches_baseline(std::string("solid-") + name(l), solid(l, Camera::Side));
  for (Camera c : {Camera::Front, Camera::Top, Camera::ThreeQuarter, Camera::Follow})
    expect_matches_baseline(std::string("solid-camera-") + name(c), solid(Layout::SideBySide, c));
}

TEST(Baseline, GaitDiagram) {
  SKIP_WITHOUT_X;
  expect_matches_baseline("gait-diagram", gait_diagram());
}

TEST(Baseline, FullVideoFrame) {
  SKIP_WITHOUT_X;
  RenderOptions o;
  o.width = 1280;
  o.height = 720;
  expect_matches_baseline("full-frame", o);
}

// The comparison can fail: the same view a fifth of a second later, or without one subject's curves.
TEST(Baseline, DifferentPicturesFailTheComparison) {
  SKIP_WITHOUT_X;
  if (std::getenv("AGEWALK_UPDATE_BASELINES")) GTEST_SKIP();
  {
    Renderer r(study(), side_view());
    r.draw(2.0);
    const std::string png = output("side-view-later.png");
    r.save_png(png);
    const double e = test::image_difference(read_png(png), read_png(baseline("side-view")));
    std::printf("side view 0.2 s later: %.4f\n", e);
    EXPECT_GT(e, 4 * kThreshold);
    std::remove(png.c_str());
  }
  {
    StudyResult one = study();
    one.subjects.pop_back();
    Renderer r(one, chart_panel());
    r.draw(1.8);
    const std::string png = output("chart-panel-one.png");
    r.save_png(png);
    const double e = test::image_difference(read_png(png), read_png(baseline("chart-panel")));
    std::printf("chart panel without the second subject: %.4f\n", e);
    EXPECT_GT(e, 4 * kThreshold);
    std::remove(png.c_str());
  }
}
