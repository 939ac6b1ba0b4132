// The centre of mass seen from above: lateral against forward sway about steady walking (the bow tie).
#include "viz/chart_kind.h"

#include <vtkAxis.h>
#include <vtkChartXY.h>
#include <vtkTable.h>

#include <algorithm>
#include <cmath>

namespace agewalk {

namespace {

void fill(vtkChartXY* chart, const ChartCanvas& c) {
  const auto& subjects = c.study.subjects;
  c.style_chart(chart, "forward sway (cm)", "lateral sway (cm)");
  double ext = 1;
  for (std::size_t i = 0; i < subjects.size(); ++i) {
    const SubjectResult& s = subjects[i];
    auto t = xy_table("forward", short_label(s.subject.subject.label, kLegendLabel).c_str());
    // Away from the trial's ends, where the moving average is one-sided (a short recorded trial: its middle).
    const auto stride = static_cast<std::size_t>(std::max(0.0, s.metrics.stride_time_s) * s.trial.rate);
    const std::size_t skip = s.trial.frames() >= 3 * stride ? stride : s.trial.frames() / 6;
    for (std::size_t k = skip; k + skip < s.trial.frames(); ++k) {
      add_row(t, 100.0 * s.com.forward[k], 100.0 * s.com.lateral[k]);
      ext = std::max({ext, std::fabs(100.0 * s.com.forward[k]), std::fabs(100.0 * s.com.lateral[k])});
    }
    c.line(chart, t, c.subject_colour(i), 200, 1.5f);
  }
  ext *= 1.2;
  chart->GetAxis(vtkAxis::BOTTOM)->SetRange(-ext, ext);
  chart->GetAxis(vtkAxis::LEFT)->SetRange(-ext, 1.35 * ext);
  c.legend(chart);
}

void cursors(const ChartCanvas& c, double t, CursorSink& out) {
  for_each_frame_at(c.study, t, [&](std::size_t i, const SubjectResult& s, std::size_t f) {
    if (f < s.com.vertical.size()) out.dot_at(100.0 * s.com.forward[f], 100.0 * s.com.lateral[f], c.subject_colour(i));
  });
}

}  // namespace

extern const ChartKindSpec kComTopChart{"COM, top view (cm)", false, false, fill, nullptr, cursors};

}  // namespace agewalk
