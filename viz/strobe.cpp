#include "viz/strobe.h"

#include "viz/chart_kind.h"

#include "viz/png.h"

#include "engine/atomic_file.h"
#include "viz/fonts.h"
#include "viz/views.h"

#include <glm/geometric.hpp>

#include <opencv2/core.hpp>
#include <opencv2/freetype.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <stdexcept>

namespace agewalk {

namespace {

const cv::Scalar kRight(60, 170, 40), kLeft(50, 50, 210), kInk(40, 40, 40), kFloor(150, 150, 150);
constexpr double kFigureHeight = 1.95;  // m of body the strip's scale makes room for, at least
constexpr double kMarginBefore = 0.45;  // m before the first figure's pelvis (its trailing foot)
constexpr double kMarginAfter = 0.65;   // m after the last one's (its leading foot, toes up)
const int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr double kTitleScale = 0.45, kNoteScale = 0.36;

// The pelvis's forward position at a frame: where a figure stands along the floor.
double pelvis_x(const Trial& t, std::size_t f) { return t.joints[f][index(Joint::HumanoidRoot)].x; }

// Lighter early in the stride, full colour at its end: the order of the figures reads at a glance.
cv::Scalar faded(const cv::Scalar& c, double age) {
  const double k = 0.25 + 0.75 * age;
  return cv::Scalar(255 - k * (255 - c[0]), 255 - k * (255 - c[1]), 255 - k * (255 - c[2]));
}

// The stick figure of frame f, side on: the far (left) limbs first, then the trunk and head, then the near
// (right) limbs.
void draw_figure(cv::Mat& img, const Trial& t, std::size_t f, double age, const cv::Scalar& own,
                 const std::function<cv::Point(const glm::dvec3&)>& px, double scale, int width) {
  const auto& J = t.joints[f];
  const auto& S = t.sites[f];
  auto known = [](const glm::dvec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); };
  // A recorded trial draws what its markers saw (its upper body is not recorded).
  auto line = [&](const glm::dvec3& a, const glm::dvec3& b, const cv::Scalar& c, int w) {
    if (known(a) && known(b)) cv::line(img, px(a), px(b), faded(c, age), w, cv::LINE_AA);
  };
  auto limbs = [&](bool right) {
    const cv::Scalar c = right ? kRight : kLeft;
    const Joint hip = right ? Joint::RHip : Joint::LHip, knee = right ? Joint::RKnee : Joint::LKnee;
    const Joint ankle = right ? Joint::RAnkle : Joint::LAnkle, shoulder = right ? Joint::RShoulder : Joint::LShoulder;
    const Joint elbow = right ? Joint::RElbow : Joint::LElbow, wrist = right ? Joint::RWrist : Joint::LWrist;
    const Site heel = right ? Site::RHeel : Site::LHeel, toe = right ? Site::RToe : Site::LToe;
    line(J[index(hip)], J[index(knee)], c, width);
    line(J[index(knee)], J[index(ankle)], c, width);
    line(J[index(ankle)], S[index(heel)], c, width);
    line(S[index(heel)], S[index(toe)], c, width);
    line(J[index(ankle)], S[index(toe)], c, width);
    line(J[index(shoulder)], J[index(elbow)], c, 1);
    line(J[index(elbow)], J[index(wrist)], c, 1);
  };
  limbs(false);
  const glm::dvec3 mid_shoulder = 0.5 * (J[index(Joint::RShoulder)] + J[index(Joint::LShoulder)]);
  line(J[index(Joint::HumanoidRoot)], mid_shoulder, own, width + 1);
  line(mid_shoulder, J[index(Joint::Skullbase)], own, width + 1);
  const glm::dvec3 head = J[index(Joint::Skullbase)] + 0.55 * (S[index(Site::HeadTop)] - J[index(Joint::Skullbase)]);
  const double r = 0.5 * glm::length(S[index(Site::HeadTop)] - J[index(Joint::Skullbase)]) * 0.8;
  if (known(head) && !t.recorded) cv::circle(img, px(head), std::max(2, static_cast<int>(std::lround(r * scale))), faded(own, age), 1, cv::LINE_AA);
  limbs(true);
}

}  // namespace

std::vector<std::size_t> strobe_frames(const Trial& t, const StrobeOptions& o) {
  const FrameSpan stride = right_stride(t, o.stride, "strobe");
  const double f0 = static_cast<double>(stride.begin), f1 = static_cast<double>(stride.end);
  const double every = std::clamp(o.every_pct, 1.0, 50.0);
  const int n = static_cast<int>(std::floor(100.0 / every + 1e-9));
  std::vector<std::size_t> frames;
  for (int i = 0; i <= n; ++i) frames.push_back(static_cast<std::size_t>(std::lround(f0 + (f1 - f0) * i * every / 100.0)));
  if (frames.back() != static_cast<std::size_t>(f1)) frames.push_back(static_cast<std::size_t>(f1));
  return frames;
}

// The strips' titles name the subjects in any script the fonts have: a title beyond ASCII is drawn through
// FreeType with the font the 3D view uses for it (OpenCV's own Hershey fonts have Latin glyphs only).
class TitleFont {
 public:
  int width(const std::string& text) const {
    int base = 0;
    if (cv::freetype::FreeType2* ft = face_for(text)) return ft->getTextSize(text, kHeight, -1, &base).width;
    return cv::getTextSize(text, kFont, kTitleScale, 1, &base).width;
  }
  void draw(cv::Mat& img, const std::string& text, cv::Point at, const cv::Scalar& colour) const {
    if (cv::freetype::FreeType2* ft = face_for(text)) ft->putText(img, text, at, kHeight, colour, -1, cv::LINE_AA, true);
    else cv::putText(img, text, at, kFont, kTitleScale, colour, 1, cv::LINE_AA);
  }

 private:
  static constexpr int kHeight = 15;  // px, about the Hershey title's size
  // The FreeType face for a text beyond ASCII (loaded once per font file), or null for OpenCV's own font.
  cv::freetype::FreeType2* face_for(const std::string& text) const {
    const std::string& file = font_file_for(text);
    if (file.empty()) return nullptr;
    auto it = faces_.find(file);
    if (it == faces_.end()) {
      cv::Ptr<cv::freetype::FreeType2> ft;
      try {
        ft = cv::freetype::createFreeType2();
        ft->loadFontData(file, 0);
      } catch (const cv::Exception&) {
        ft.release();
      }
      it = faces_.emplace(file, ft).first;
    }
    return it->second.get();
  }
  mutable std::map<std::string, cv::Ptr<cv::freetype::FreeType2>> faces_;
};

std::string strobe_png(const StudyResult& study, const StrobeOptions& o) {
  const TitleFont title_font;
  const int strip_h = std::max(160, o.strip_height), title_h = 24, phases_h = 38;
  const double spread = std::max(0.0, o.spread_m);
  // One scale for every subject (px per metre), from the tallest, so that a taller figure is seen taller
  // and none runs into the text above it.
  double tallest = kFigureHeight;
  for (const SubjectResult& s : study.subjects) tallest = std::max(tallest, 1.12 * s.subject.body.dims().height);
  const double scale = (strip_h - title_h - phases_h) / tallest;
  std::vector<std::vector<std::size_t>> frames;
  double widest = 0;
  for (const SubjectResult& s : study.subjects) {
    frames.push_back(strobe_frames(s.trial, o));
    widest = std::max(widest, pelvis_x(s.trial, frames.back().back()) - pelvis_x(s.trial, frames.back().front()) +
                                  spread * static_cast<double>(frames.back().size() - 1));
  }
  // Each strip's title: who, what it walked, which stride.
  std::vector<std::string> titles;
  int width = static_cast<int>(std::lround((widest + kMarginBefore + kMarginAfter) * scale));
  for (const SubjectResult& s : study.subjects) {
    char text[240];
    std::snprintf(text, sizeof text, "%s: stride %d, a figure every %.0f %% of the cycle%s; %s, stride %.2f m",
                  short_label(s.trial.label, kViewLabel).c_str(), std::max(o.stride, 0) + 1, std::clamp(o.every_pct, 1.0, 50.0),
                  spread > 0 ? ", spread apart" : " on the floor where it stood", speed_description(s, study).c_str(),
                  s.metrics.stride_length_m);
    titles.push_back(text);
    width = std::max(width, title_font.width(text) + 16);
  }
  const char* note = "right leg's phases: LR MSt TSt PSw ISw MSw TSw; limbs right green, left red";
  int base = 0;
  width = std::max({width, 720, cv::getTextSize(note, kFont, kNoteScale, 1, &base).width + 16});
  cv::Mat img(static_cast<int>(study.subjects.size()) * strip_h, width, CV_8UC3, cv::Scalar(252, 252, 252));
  const Style style;  // the subjects' colours, as the charts draw them
  for (std::size_t i = 0; i < study.subjects.size(); ++i) {
    const SubjectResult& s = study.subjects[i];
    const Trial& t = s.trial;
    const std::vector<std::size_t>& fr = frames[i];
    const int top = static_cast<int>(i) * strip_h, floor_y = top + strip_h - phases_h;
    const double x0 = pelvis_x(t, fr.front()) - kMarginBefore;
    // Where a point of frame f is drawn: along the floor, moved on by the spread for each figure before it.
    const double f_first = static_cast<double>(fr.front()), f_span = std::max(1.0, static_cast<double>(fr.back() - fr.front()));
    auto at = [&](std::size_t f) {
      const double shift = spread * (static_cast<double>(fr.size()) - 1) * (static_cast<double>(f) - f_first) / f_span;
      return [&, shift](const glm::dvec3& p) {
        return cv::Point(static_cast<int>(std::lround((p.x + shift - x0) * scale)),
                         floor_y - static_cast<int>(std::lround(p.y * scale)));
      };
    };
    const Colour c = style.subjects[i % style.subjects.size()];
    const cv::Scalar own(c.b, c.g, c.r);
    cv::line(img, cv::Point(0, floor_y), cv::Point(img.cols - 1, floor_y), kFloor, 1, cv::LINE_AA);
    const int line_px = spread > 0.15 ? 2 : 1;  // thin where the figures overlap, as Marey's white lines
    for (std::size_t k = 0; k < fr.size(); ++k)
      draw_figure(img, t, fr[k], fr.size() > 1 ? static_cast<double>(k) / static_cast<double>(fr.size() - 1) : 1.0, own,
                  at(fr[k]), scale, line_px);
    // The right leg's phases under the floor, where the pelvis was during each.
    const double stride_frames = static_cast<double>(fr.back() - fr.front());
    int k = 0;
    for (const GaitPhase& p : gait_phases(s.metrics.stance_pct)) {
      const auto fa = static_cast<std::size_t>(std::lround(static_cast<double>(fr.front()) + stride_frames * p.begin_pct / 100.0));
      const auto fb = static_cast<std::size_t>(std::lround(static_cast<double>(fr.front()) + stride_frames * p.end_pct / 100.0));
      const int a = at(fa)({pelvis_x(t, fa), 0, 0}).x, b = at(fb)({pelvis_x(t, fb), 0, 0}).x;
      const cv::Scalar band = k++ % 2 ? cv::Scalar(236, 232, 228) : cv::Scalar(222, 214, 206);
      cv::rectangle(img, cv::Point(a, floor_y + 4), cv::Point(b, floor_y + 18), band, cv::FILLED);
      // The phase's name in its band, smaller where the band is narrow (pre-swing, mid-swing), left out only
      // where even that does not fit (the note below names them all).
      for (const double size : {0.38, 0.30}) {
        int pb = 0;
        const cv::Size sz = cv::getTextSize(p.abbreviation, kFont, size, 1, &pb);
        if (sz.width + 2 > b - a) continue;
        cv::putText(img, p.abbreviation, cv::Point((a + b - sz.width) / 2, floor_y + 15), cv::FONT_HERSHEY_SIMPLEX, size,
                    kInk, 1, cv::LINE_AA);
        break;
      }
    }
    title_font.draw(img, titles[i], cv::Point(8, top + 17), own);
    cv::putText(img, note, cv::Point(8, floor_y + 31), kFont, kNoteScale, kInk, 1, cv::LINE_AA);
  }
  return png_bytes(img);
}

void write_strobe(const StudyResult& study, const std::string& path, const StrobeOptions& o) {
  write_file_atomic(path, strobe_png(study, o));
}

}  // namespace agewalk
