#include "viz/curve_figure.h"

#include "viz/png.h"

#include "engine/atomic_file.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace agewalk {

namespace {

const cv::Scalar kInk(40, 40, 40), kGrid(225, 225, 225), kAxis(120, 120, 120);

cv::Scalar bgr(const Colour& c) { return cv::Scalar(c.b, c.g, c.r); }

// A tick step of 1, 2 or 5 times a power of ten giving about `want` intervals over the span.
double nice_step(double span, int want) {
  const double raw = span / std::max(1, want);
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= raw) return m * p;
  return 10 * p;
}

int text_width(const std::string& s, double scale) {
  int base = 0;
  return cv::getTextSize(s, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &base).width;
}

void dashed_polyline(cv::Mat& img, const std::vector<cv::Point>& pts, const cv::Scalar& c, int width) {
  // Dashes of 10 px along the path, gaps of 6.
  double along = 0;
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const cv::Point2d a = pts[i - 1], b = pts[i];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    for (double s = 0; s < len;) {
      const double phase = std::fmod(along, 16.0);
      const double run = phase < 10 ? std::min(10 - phase, len - s) : std::min(16 - phase, len - s);
      if (phase < 10) {
        const cv::Point2d p = a + (b - a) * (s / len), q = a + (b - a) * ((s + run) / len);
        cv::line(img, cv::Point(cvRound(p.x), cvRound(p.y)), cv::Point(cvRound(q.x), cvRound(q.y)), c, width, cv::LINE_AA);
      }
      s += std::max(run, 1e-6);
      along += std::max(run, 1e-6);
    }
  }
}

}  // namespace

std::string curve_figure_png(const CurveFigure& fig) {
  double lo = 1e300, hi = -1e300;
  for (const CurveSeries& s : fig.series)
    for (double v : s.y) lo = std::min(lo, v), hi = std::max(hi, v);
  bool drawable = false;
  for (const CurveSeries& s : fig.series) drawable = drawable || s.y.size() >= 2;
  if (!drawable) throw std::invalid_argument("curve figure '" + fig.title + "': no series with two samples or more");
  if (hi - lo < 1e-9) lo -= 1, hi += 1;
  const double step = nice_step(hi - lo, 6);
  lo = std::floor(lo / step) * step;
  hi = std::ceil(hi / step) * step;

  cv::Mat img(fig.height, fig.width, CV_8UC3, cv::Scalar(255, 255, 255));
  const int left = 70, right = 24, top = fig.subtitle.empty() ? 48 : 70, bottom = 56;
  const int legend_h = 24;
  const cv::Rect plot(left, top + legend_h, fig.width - left - right, fig.height - top - bottom - legend_h);
  auto px = [&](double x_pct, double y) {
    return cv::Point(plot.x + static_cast<int>(std::lround(x_pct / 100.0 * plot.width)),
                     plot.y + plot.height - static_cast<int>(std::lround((y - lo) / (hi - lo) * plot.height)));
  };
  // Title, centred.
  cv::putText(img, fig.title, cv::Point(std::max(4, (fig.width - text_width(fig.title, 0.62)) / 2), 28),
              cv::FONT_HERSHEY_SIMPLEX, 0.62, kInk, 1, cv::LINE_AA);
  if (!fig.subtitle.empty())
    cv::putText(img, fig.subtitle, cv::Point(std::max(4, (fig.width - text_width(fig.subtitle, 0.48)) / 2), 52),
                cv::FONT_HERSHEY_SIMPLEX, 0.48, kInk, 1, cv::LINE_AA);
  // Grid and ticks.
  char b[32];
  for (double y = lo; y <= hi + 1e-9; y += step) {
    const cv::Point p = px(0, y);
    cv::line(img, p, cv::Point(plot.x + plot.width, p.y), kGrid, 1);
    std::snprintf(b, sizeof b, "%g", std::fabs(y) < 1e-9 ? 0.0 : y);
    cv::putText(img, b, cv::Point(plot.x - 8 - text_width(b, 0.42), p.y + 5), cv::FONT_HERSHEY_SIMPLEX, 0.42, kInk, 1,
                cv::LINE_AA);
  }
  for (int x = 0; x <= 100; x += 10) {
    const cv::Point p = px(x, lo);
    cv::line(img, cv::Point(p.x, plot.y), p, kGrid, 1);
    std::snprintf(b, sizeof b, "%d", x);
    cv::putText(img, b, cv::Point(p.x - text_width(b, 0.42) / 2, p.y + 18), cv::FONT_HERSHEY_SIMPLEX, 0.42, kInk, 1,
                cv::LINE_AA);
  }
  if (lo < 0 && hi > 0) cv::line(img, px(0, 0), px(100, 0), kAxis, 1);
  cv::rectangle(img, plot, kAxis, 1);
  cv::putText(img, fig.x_label, cv::Point(plot.x + (plot.width - text_width(fig.x_label, 0.48)) / 2, fig.height - 14),
              cv::FONT_HERSHEY_SIMPLEX, 0.48, kInk, 1, cv::LINE_AA);
  // The y label, turned a quarter: drawn flat, then rotated into place.
  {
    const int w = text_width(fig.y_label, 0.48) + 4;
    cv::Mat flat(22, std::max(w, 1), CV_8UC3, cv::Scalar(255, 255, 255));
    cv::putText(flat, fig.y_label, cv::Point(2, 16), cv::FONT_HERSHEY_SIMPLEX, 0.48, kInk, 1, cv::LINE_AA);
    cv::Mat turned;
    cv::rotate(flat, turned, cv::ROTATE_90_COUNTERCLOCKWISE);
    const int y0 = std::max(0, plot.y + (plot.height - turned.rows) / 2);
    if (y0 + turned.rows <= img.rows) turned.copyTo(img(cv::Rect(6, y0, turned.cols, turned.rows)));
  }
  // Event lines, dotted, named at the top.
  for (const EventLine& e : fig.events) {
    const int x = px(std::clamp(e.x_pct, 0.0, 100.0), lo).x;
    for (int y = plot.y; y < plot.y + plot.height; y += 6) cv::line(img, cv::Point(x, y), cv::Point(x, y + 3), bgr(e.colour), 1);
    cv::putText(img, e.name, cv::Point(std::min(x + 4, plot.x + plot.width - text_width(e.name, 0.38) - 2), plot.y + 14),
                cv::FONT_HERSHEY_SIMPLEX, 0.38, bgr(e.colour), 1, cv::LINE_AA);
  }
  // Curves, clipped to the plot.
  cv::Mat inside = img(plot);
  for (const CurveSeries& s : fig.series) {
    if (s.y.size() < 2) continue;
    std::vector<cv::Point> pts;
    for (std::size_t i = 0; i < s.y.size(); ++i) {
      const cv::Point p = px(100.0 * static_cast<double>(i) / static_cast<double>(s.y.size() - 1), s.y[i]);
      pts.emplace_back(p.x - plot.x, p.y - plot.y);
    }
    if (s.dashed) dashed_polyline(inside, pts, bgr(s.colour), 2);
    else cv::polylines(inside, pts, false, bgr(s.colour), 2, cv::LINE_AA);
  }
  // Legend in one row above the plot.
  int x = plot.x;
  for (const CurveSeries& s : fig.series) {
    const int y = top + legend_h / 2;
    if (s.dashed) dashed_polyline(img, {cv::Point(x, y), cv::Point(x + 28, y)}, bgr(s.colour), 2);
    else cv::line(img, cv::Point(x, y), cv::Point(x + 28, y), bgr(s.colour), 2, cv::LINE_AA);
    cv::putText(img, s.name, cv::Point(x + 34, y + 5), cv::FONT_HERSHEY_SIMPLEX, 0.45, kInk, 1, cv::LINE_AA);
    x += 34 + text_width(s.name, 0.45) + 24;
  }
  return png_bytes(img);
}

void write_curve_figure(const CurveFigure& figure, const std::string& path) {
  write_file_atomic(path, curve_figure_png(figure));
}

std::vector<CurveFigure> winter_figures(const WinterComparison& c) {
  const char* titles[3] = {"Hip flexion", "Knee flexion", "Ankle dorsiflexion"};
  const Colour winter{30, 30, 30}, pattern{40, 110, 200}, walker{215, 95, 20};
  std::vector<CurveFigure> out;
  for (int k = 0; k < 3; ++k) {
    CurveFigure f;
    char t[200];
    std::snprintf(t, sizeof t, "%s against Winter's stride (%.2f m/s)", titles[k], c.speed);
    f.title = t;
    std::snprintf(t, sizeof t, "walker r %.3f, RMS %.1f deg;  pattern r %.3f, RMS %.1f deg;  toe off: Winter %.1f %%, walker %.1f %%",
                  c.walker_r[k], c.walker_rms[k], c.pattern_r[k], c.pattern_rms[k], c.stance_pct, c.walker_stance_pct);
    f.subtitle = t;
    f.y_label = k == 2 ? "dorsiflexion + (deg)" : "flexion + (deg)";
    f.series = {{"Winter (Table A.1)", winter, c.winter[k], false},
                {"pattern", pattern, c.pattern[k], true},
                {"walker (realised)", walker, c.walker[k], false}};
    f.events = {{c.stance_pct, "toe off", winter}, {c.pattern_stance_pct, "", pattern}, {c.walker_stance_pct, "", walker}};
    f.width = 1000;
    out.push_back(f);
  }
  return out;
}

std::vector<std::string> write_winter_figures(const WinterComparison& c, const std::string& folder) {
  std::vector<std::string> paths;
  const std::vector<CurveFigure> figs = winter_figures(c);
  for (int k = 0; k < 3; ++k) {
    const std::string p = folder + "/winter-" + WinterComparison::kJoints[k] + ".png";
    write_curve_figure(figs[static_cast<std::size_t>(k)], p);
    paths.push_back(p);
  }
  return paths;
}

namespace {
struct KineticFigureSpec {
  const char* file;
  Kinetic quantity;
  const char* title;
  const char* y_label;
  const char* literature;
};
constexpr KineticFigureSpec kKineticFigures[] = {
    {"grf", Kinetic::GrfVerticalR, "Vertical ground reaction force", "body weights",
     "published, young adults: two peaks of 1.05-1.2 BW, a mid-stance valley of 0.7-0.8"},
    {"ankle-moment", Kinetic::AnkleMomentR, "Ankle moment, plantarflexor +", "N m/kg", "published peak: 1.3-1.7 N m/kg"},
    {"ankle-power", Kinetic::AnklePowerR, "Ankle power, generation +", "W/kg",
     "published push-off peak A2: 3-4 W/kg; older about 2.9 against 3.5 (Judge et al. 1996)"},
    {"hip-power", Kinetic::HipPowerR, "Hip power, generation +", "W/kg", "published pull-off peak H3: 1-1.6 W/kg"},
    {"hip-abductor-moment", Kinetic::HipAbductorMomentR, "Hip abductor moment (frontal plane)", "N m/kg",
     "published: two humps of about 0.7-1.1 N m/kg over stance"},
};
}  // namespace

std::vector<CurveFigure> kinetic_figures(const std::array<SubjectResult, 2>& w) {
  const Colour colours[2] = {{31, 90, 180}, {230, 120, 20}};
  std::vector<CurveFigure> out;
  for (const KineticFigureSpec& k : kKineticFigures) {
    CurveFigure f;
    char t[240];
    std::snprintf(t, sizeof t, "%s, estimated from the motion (right side)", k.title);
    f.title = t;
    f.subtitle = k.literature;
    f.y_label = k.y_label;
    for (std::size_t i = 0; i < 2; ++i) {
      const CycleCurve& c = w[i].kinetics.curve[index(k.quantity)];
      std::snprintf(t, sizeof t, "%.0f y woman, %.2f m/s", w[i].subject.subject.age, w[i].metrics.speed_mps);
      f.series.push_back({t, colours[i], std::vector<double>(c.mean.begin(), c.mean.end()), false});
      f.events.push_back({w[i].curves.toe_off_pct[0], i == 0 ? "toe off" : "", colours[i]});
    }
    f.width = 1000;
    out.push_back(f);
  }
  return out;
}

std::vector<std::string> write_kinetic_figures(const std::array<SubjectResult, 2>& w, const std::string& folder) {
  std::vector<std::string> paths;
  const std::vector<CurveFigure> figs = kinetic_figures(w);
  for (std::size_t k = 0; k < figs.size(); ++k) {
    const std::string p = folder + "/kinetics-" + kKineticFigures[k].file + ".png";
    write_curve_figure(figs[k], p);
    paths.push_back(p);
  }
  return paths;
}

std::vector<CurveFigure> trial_figures(const TrialComparison& c) {
  const char* titles[3] = {"Hip flexion", "Knee flexion", "Ankle dorsiflexion"};
  const Colour lab{30, 30, 30}, model{215, 95, 20};
  std::vector<CurveFigure> out;
  for (std::size_t k = 0; k < 3; ++k) {
    CurveFigure f;
    char t[240];
    std::snprintf(t, sizeof t, "%s: this trial beside the model of the same person", titles[k]);
    f.title = t;
    // At the trial's speed, the one the model was asked to walk (as the table says it).
    std::snprintf(t, sizeof t, "%.0f y %s, %.2f m, at %.2f m/s;  r %.3f, RMS %.1f deg;  toe off: trial %.1f %%, model %.1f %%",
                  c.person.age, std::string(name(*c.person.sex)).c_str(), c.person.height, c.model.subject.subject.speed.value, c.r[k],
                  c.rms[k], c.lab_toe_off_pct, c.model_toe_off_pct);
    f.subtitle = t;
    f.y_label = k == 2 ? "dorsiflexion + (deg)" : "flexion + (deg)";
    f.series = {{"this trial (markers, mean of both sides)", lab, std::vector<double>(c.lab_curve[k].begin(), c.lab_curve[k].end()), false},
                {"model of the same person", model, std::vector<double>(c.model_curve[k].begin(), c.model_curve[k].end()), false}};
    f.events = {{c.lab_toe_off_pct, "toe off", lab}, {c.model_toe_off_pct, "", model}};
    f.width = 1000;
    out.push_back(f);
  }
  return out;
}

std::vector<std::string> write_trial_figures(const TrialComparison& c, const std::string& folder) {
  const char* files[3] = {"trial-hip.png", "trial-knee.png", "trial-ankle.png"};
  std::vector<std::string> paths;
  const std::vector<CurveFigure> figs = trial_figures(c);
  for (std::size_t k = 0; k < figs.size(); ++k) {
    const std::string p = folder + "/" + files[k];
    write_curve_figure(figs[k], p);
    paths.push_back(p);
  }
  return paths;
}

}  // namespace agewalk
