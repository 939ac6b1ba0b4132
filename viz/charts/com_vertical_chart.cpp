// The centre of mass's vertical path over time, a page at a time, each subject's dot at the clock.
#include "viz/chart_kind.h"

#include <vtkAxis.h>
#include <vtkChartXY.h>
#include <vtkTable.h>

#include <algorithm>

namespace agewalk {

namespace {

void fill(vtkChartXY* chart, const ChartCanvas& c) {
  const auto& subjects = c.study.subjects;
  c.style_chart(chart, "time (s)", "cm");
  double lo = -1, hi = 1;
  for (std::size_t i = 0; i < subjects.size(); ++i) {
    const SubjectResult& s = subjects[i];
    auto t = xy_table("t", short_label(s.subject.subject.label, kLegendLabel).c_str());
    for (std::size_t k = 0; k < s.trial.frames(); ++k) {
      const double tt = s.trial.time[k];
      if (tt < c.page - 0.05 || tt > c.page + kChartPage + 0.05) continue;
      const double v = 100.0 * s.com.vertical[k];
      add_row(t, tt, v);
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    c.line(chart, t, c.subject_colour(i), 255, 2.0f);
  }
  const double pad = 0.15 * (hi - lo);
  chart->GetAxis(vtkAxis::BOTTOM)->SetRange(c.page, c.page + kChartPage);
  chart->GetAxis(vtkAxis::LEFT)->SetRange(lo - pad, hi + 2 * pad);
  c.legend(chart);
}

void cursors(const ChartCanvas& c, double t, CursorSink& out) {
  for_each_frame_at(c.study, t, [&](std::size_t i, const SubjectResult& s, std::size_t f) {
    if (f < s.com.vertical.size()) out.dot_at(t, 100.0 * s.com.vertical[f], c.subject_colour(i));
  });
  out.line_at(t, Colour{30, 30, 30});
}

}  // namespace

extern const ChartKindSpec kComVerticalChart{"Centre of mass, vertical (cm)", false, true, fill, nullptr, cursors,
                                             "COM, vertical (cm)"};

}  // namespace agewalk
