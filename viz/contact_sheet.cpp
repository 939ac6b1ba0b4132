#include "viz/contact_sheet.h"

#include "viz/png.h"

#include "engine/atomic_file.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <limits>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace agewalk {

namespace {

constexpr double kNearFloor = 0.005;  // m: a foot point this close to the floor touches it

const cv::Scalar kRight(60, 170, 40), kLeft(50, 50, 210), kFloor(120, 120, 120), kInk(40, 40, 40);


// Draws into the cell's own part of the sheet, so that nothing spills into the next cell.
// The foot points' forward extent in frame f (heels, balls and toe tips of both feet), m; false when none
// is known (a recorded trial's unseen markers).
bool feet_extent(const Trial& t, std::size_t f, double& lo, double& hi) {
  lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (Site k : {Site::RHeel, Site::RBall, Site::RToe, Site::LHeel, Site::LBall, Site::LToe}) {
    const double x = t.sites[f][index(k)].x;
    if (!std::isfinite(x)) continue;
    lo = std::min(lo, x), hi = std::max(hi, x);
  }
  return lo <= hi;
}

// Whether a foot is in stance at a frame by the events detected from the feet, which cut the sheet's stride
// (an event's frame is the first of its new state), so that the 0 % frame of a stride from right heel strike
// reads "R stance". Before a side's first event, the state that event ends.
bool detected_stance(const Trial& t, int side, std::size_t f) {
  bool seen = false, stance = false;
  for (const GaitEventRecord& e : t.events) {
    if (static_cast<int>(e.side) != side) continue;
    if (static_cast<std::size_t>(e.frame) > f) return seen ? stance : !e.heel_strike;
    stance = e.heel_strike;
    seen = true;
  }
  return seen ? stance : t.engine_stance[f][static_cast<std::size_t>(side)];
}

void draw_cell(cv::Mat& sheet, const cv::Rect& area, const Trial& t, std::size_t f, double pct, double span) {
  cv::Mat img = sheet(area);
  const cv::Rect cell(0, 0, area.width, area.height);
  cv::rectangle(img, cell, cv::Scalar(255, 255, 255), cv::FILLED);
  cv::rectangle(img, cell, cv::Scalar(215, 215, 215), 1);
  const auto& J = t.joints[f];
  const auto& S = t.sites[f];
  // Side on, centred on the feet, `span` m wide (both feet fit in every frame of the stride), the floor 22 px
  // above the cell's bottom.
  double lo = 0, hi = 0;
  double cx = feet_extent(t, f, lo, hi) ? 0.5 * (lo + hi) : 0.5 * (J[index(Joint::RAnkle)].x + J[index(Joint::LAnkle)].x);
  if (!std::isfinite(cx)) cx = J[index(Joint::HumanoidRoot)].x;
  const double scale = cell.width / span;
  const int floor_y = cell.y + cell.height - 22;
  auto px = [&](const glm::dvec3& p) {
    return cv::Point(cell.x + cell.width / 2 + static_cast<int>(std::lround((p.x - cx) * scale)),
                     floor_y - static_cast<int>(std::lround(p.y * scale)));
  };
  cv::rectangle(img, cv::Point(cell.x + 1, floor_y - static_cast<int>(kNearFloor * scale)),
                cv::Point(cell.x + cell.width - 2, floor_y), cv::Scalar(235, 235, 235), cv::FILLED);
  cv::line(img, cv::Point(cell.x + 1, floor_y), cv::Point(cell.x + cell.width - 2, floor_y), kFloor, 1, cv::LINE_AA);
  struct Leg { Joint knee, ankle, mid; Site heel, ball, toe; cv::Scalar colour; bool stance; };
  const bool r_st = detected_stance(t, 0, f), l_st = detected_stance(t, 1, f);
  const Leg legs[2] = {{Joint::LKnee, Joint::LAnkle, Joint::LMidtarsal, Site::LHeel, Site::LBall, Site::LToe, kLeft, l_st},
                       {Joint::RKnee, Joint::RAnkle, Joint::RMidtarsal, Site::RHeel, Site::RBall, Site::RToe, kRight, r_st}};
  // A recorded trial's points are NaN where its markers were not seen: those segments are not drawn.
  auto known = [](const glm::dvec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); };
  for (const Leg& g : legs) {
    const glm::dvec3 knee = J[index(g.knee)], ankle = J[index(g.ankle)], mid = J[index(g.mid)];
    const glm::dvec3 heel = S[index(g.heel)], ball = S[index(g.ball)], toe = S[index(g.toe)];
    const int w = g.stance ? 3 : 2;
    auto segment = [&](const glm::dvec3& a, const glm::dvec3& b) {
      if (known(a) && known(b)) cv::line(img, px(a), px(b), g.colour, w, cv::LINE_AA);
    };
    segment(knee, ankle);
    segment(ankle, heel);
    segment(heel, ball);
    segment(ankle, mid);
    segment(mid, toe);
    segment(ball, toe);
    for (Site s : {g.heel, g.ball, g.toe})
      if (known(S[index(s)]) && S[index(s)].y < kNearFloor) cv::circle(img, px(S[index(s)]), 4, kInk, cv::FILLED, cv::LINE_AA);
  }
  char text[96];
  std::snprintf(text, sizeof text, "%3.0f %%  %.2f s", pct, t.time[f]);
  cv::putText(img, text, cv::Point(cell.x + 6, cell.y + 16), cv::FONT_HERSHEY_SIMPLEX, 0.42, kInk, 1, cv::LINE_AA);
  std::snprintf(text, sizeof text, "R %s  L %s", r_st ? "stance" : "swing", l_st ? "stance" : "swing");
  cv::putText(img, text, cv::Point(cell.x + 6, cell.y + cell.height - 6), cv::FONT_HERSHEY_SIMPLEX, 0.36, kInk, 1,
              cv::LINE_AA);
}

}  // namespace

std::string contact_sheet_png(const StudyResult& study, const ContactSheetOptions& o) {
  const int n = std::max(1, o.frames), cols = std::max(1, std::min(o.columns, n));
  const int rows_per = (n + cols - 1) / cols;
  const int title_h = 26;
  const int subjects = static_cast<int>(study.subjects.size());
  cv::Mat img(subjects * (title_h + rows_per * o.cell_height) + 8, cols * o.cell_width, CV_8UC3, cv::Scalar(250, 250, 250));
  int y0 = 0;
  for (const SubjectResult& s : study.subjects) {
    const Trial& t = s.trial;
    const FrameSpan stride = right_stride(t, o.stride, "contact sheet");
    const auto f0 = static_cast<int>(stride.begin), f1 = static_cast<int>(stride.end);
    char title[160];
    std::snprintf(title, sizeof title, "%s: one stride from right heel strike (%.2f s), %d frames; dots: foot points within 5 mm of the floor",
                  t.label.c_str(), t.time[static_cast<std::size_t>(f1)] - t.time[static_cast<std::size_t>(f0)], n);
    cv::putText(img, title, cv::Point(8, y0 + 18), cv::FONT_HERSHEY_SIMPLEX, 0.5, kInk, 1, cv::LINE_AA);
    // One scale for the whole stride: its widest stance of the feet, with a margin, and at least 0.95 m.
    double span = 0.95;
    for (int f = f0; f <= f1; ++f) {
      double lo = 0, hi = 0;
      if (feet_extent(t, static_cast<std::size_t>(f), lo, hi)) span = std::max(span, hi - lo + 0.12);
    }
    for (int i = 0; i < n; ++i) {
      const double pct = 100.0 * i / n;
      const auto f = static_cast<std::size_t>(std::lround(f0 + (f1 - f0) * pct / 100.0));
      const cv::Rect cell((i % cols) * o.cell_width, y0 + title_h + (i / cols) * o.cell_height, o.cell_width, o.cell_height);
      draw_cell(img, cell, t, f, pct, span);
    }
    y0 += title_h + rows_per * o.cell_height;
  }
  return png_bytes(img);
}

void write_contact_sheet(const StudyResult& study, const std::string& path, const ContactSheetOptions& o) {
  write_file_atomic(path, contact_sheet_png(study, o));
}

}  // namespace agewalk
