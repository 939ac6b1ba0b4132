// A figure of curves over the gait cycle (0-100 %), for reports and teaching: each series a line in its
// colour, solid or dashed, with a legend, axes, a grid and vertical event lines (e.g. each curve's toe off).
// Drawn with OpenCV, no X server needed.
#pragma once

#include "analysis/trial_compare.h"
#include "analysis/validation.h"
#include "viz/views.h"

#include <string>
#include <vector>

namespace agewalk {

struct CurveSeries {
  std::string name;
  Colour colour{0, 0, 0};
  std::vector<double> y;  // evenly over the cycle, first at 0 %, last at 100 %
  bool dashed = false;
};

struct EventLine {
  double x_pct = 0;
  std::string name;  // drawn at the top of the line
  Colour colour{0, 0, 0};
};

struct CurveFigure {
  std::string title, subtitle, y_label, x_label = "gait cycle (%)";
  std::vector<CurveSeries> series;
  std::vector<EventLine> events;
  int width = 900, height = 520;
};

// PNG bytes. Throws std::invalid_argument for a figure without a series of at least two samples.
std::string curve_figure_png(const CurveFigure& figure);
// Writes it (temporary file, then rename).
void write_curve_figure(const CurveFigure& figure, const std::string& path);

// The report's figures, one per joint: Winter's stride, the pattern and the realised walker, with the
// toe-off of each. Written as winter-hip.png, winter-knee.png and winter-ankle.png into `folder` (which must
// exist); returns the paths written.
std::vector<CurveFigure> winter_figures(const WinterComparison& comparison);
std::vector<std::string> write_winter_figures(const WinterComparison& comparison, const std::string& folder);

// The report's kinetics figures (section 7): the vertical ground reaction force, the ankle moment and the ankle
// and hip powers of the young and the old walker (kinetic_walkers()), right side, with each one's toe off.
// Written as kinetics-grf.png, kinetics-ankle-moment.png, kinetics-ankle-power.png, kinetics-hip-power.png
// and kinetics-hip-abductor-moment.png into `folder`; returns the paths written.
std::vector<CurveFigure> kinetic_figures(const std::array<SubjectResult, 2>& walkers);
std::vector<std::string> write_kinetic_figures(const std::array<SubjectResult, 2>& walkers, const std::string& folder);

// A recorded walk's hip, knee and ankle curves beside the model of the same person's, with each one's toe
// off: trial-hip.png, trial-knee.png and trial-ankle.png in `folder`; returns the paths written.
std::vector<CurveFigure> trial_figures(const TrialComparison& comparison);
std::vector<std::string> write_trial_figures(const TrialComparison& comparison, const std::string& folder);

}  // namespace agewalk
