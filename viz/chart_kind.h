// Chart kinds, one file each under viz/charts/ (the angle charts share one), listed by AGEWALK_CHART_KINDS
// (analysis/session.h): what a ChartView draws for a kind and where its cursors go. The ChartView holds
// what all kinds share: the offscreen canvas, the picture cache, the cursors over it and the scrubbing.
// Internal to viz.
#pragma once

#include "viz/views.h"

#include <vtkSmartPointer.h>

#include <cstddef>
#include <string>
#include <vector>

class vtkChartXY;
class vtkPlot;
class vtkRenderer;
class vtkTable;

namespace agewalk {

constexpr double kChartPage = 4.0;      // s shown by the time charts
constexpr double kChartPageStep = 3.0;  // s between page starts: a second of overlap

// What a chart kind draws with, for one drawing of the picture.
struct ChartCanvas {
  const StudyResult& study;
  const Style& style;
  ChartKind kind;
  int width = 0, height = 0;        // the picture, pixels
  double page = 0;                  // first second shown by a time chart
  vtkRenderer* renderer = nullptr;  // for text drawn over the chart, or instead of one
  // The plot area in picture pixels and its data range, once the chart has been laid out.
  double px0 = 0, px1 = 1, py0 = 0, py1 = 1, xmin = 0, xmax = 1, ymin = 0, ymax = 1;

  double to_px(double x) const { return px0 + (x - xmin) / (xmax - xmin) * (px1 - px0); }
  double to_py(double y) const { return py0 + (y - ymin) / (ymax - ymin) * (py1 - py0); }
  int font() const;
  Colour subject_colour(std::size_t i) const { return style.subjects[i % style.subjects.size()]; }

  // The project's look: the kind's title, axis titles and fonts, fixed axes.
  void style_chart(vtkChartXY* chart, const char* x_title, const char* y_title) const;
  // The left axis over [lo, hi] with round-numbered ticks (steps of 1, 2 or 5 times a power of ten), at
  // least three of them labelled however short the chart: VTK's own choice can leave a single "0".
  void value_axis(vtkChartXY* chart, double lo, double hi) const;
  // The legend beside the plot, where no curve or cursor crosses it; none on a narrow chart (the subjects'
  // colours are keyed by their labels in the 3D view).
  void legend(vtkChartXY* chart) const;
  vtkPlot* line(vtkChartXY* chart, vtkTable* t, Colour c, unsigned char alpha, float width_px) const;
  void vertical(vtkChartXY* chart, double x, double y0, double y1, Colour c, unsigned char alpha, bool dashed) const;
  // A shaded band between lo and hi over x (SD bands, phase bands); not in the legend.
  void band(vtkChartXY* chart, const std::vector<double>& x, const std::vector<double>& lo, const std::vector<double>& hi,
            Colour c, unsigned char alpha) const;
};

vtkSmartPointer<vtkTable> xy_table(const char* xname, const char* yname);
void add_row(vtkTable* t, double x, double y);
// A subject's label in at most n characters: whole words while they fit ("65 y (stage 1)" -> "65 y"), else
// cut with a full stop.
std::string short_label(const std::string& label, std::size_t n);
// The longest a subject's label runs in a chart's legend (characters).
inline constexpr std::size_t kLegendLabel = 20;
// ... and in a view's label over its walkers.
inline constexpr std::size_t kViewLabel = 32;
// The gait diagram's rows: a subject's label, then R or L.
inline constexpr std::size_t kRowLabel = 14;

// For each subject with a trial: f(subject index, its result, its frame at time t).
template <typename F>
void for_each_frame_at(const StudyResult& study, double t, F f) {
  for (std::size_t i = 0; i < study.subjects.size(); ++i) {
    const SubjectResult& s = study.subjects[i];
    if (s.trial.frames() > 0) f(i, s, frame_at(s.trial, t));
  }
}

// Where a kind's cursors stand at a time, in the chart's data coordinates; the view turns them into marks
// in window pixels and drops those outside the plot.
class CursorSink {
 public:
  virtual ~CursorSink() = default;
  virtual void line_at(double x, Colour c) = 0;  // a vertical line across the plot
  virtual void dot_at(double x, double y, Colour c) = 0;
};

// A chart kind. Its name in sessions and on the command line is analysis's (kChartNames, session.h), in
// the order of ChartKind.
struct ChartKindSpec {
  const char* title;      // readable, with units
  bool over_gait_cycle;   // x is the gait cycle in %
  bool time_chart;        // x is time, shown a page (kChartPage s) at a time
  // Fills the chart; null for a kind drawn as text alone (then `after_layout` draws the whole picture).
  void (*fill)(vtkChartXY* chart, const ChartCanvas& c);
  // Optional: what is placed from the laid-out axes (phase names), or the whole text-only picture; true
  // when it placed anything (the picture is then rendered again).
  bool (*after_layout)(ChartCanvas& c);
  // Optional: the cursors at time t.
  void (*cursors)(const ChartCanvas& c, double t, CursorSink& out);
  // Optional: a shorter title for a chart too narrow for the readable one at the smallest font.
  const char* short_title = nullptr;
};

// The registry, in the order of ChartKind.
const ChartKindSpec& chart_kind_spec(ChartKind k);
std::size_t chart_kind_count();

}  // namespace agewalk
