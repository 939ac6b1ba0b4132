// The gait diagram: stance bars of each foot of each subject over time, double support shaded behind
// them, the phase names over the first subject's right strides when asked for.
#include "viz/chart_kind.h"

#include <vtkAxis.h>
#include <vtkChartXY.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPlotLine.h>
#include <vtkRenderer.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cstring>

namespace agewalk {

namespace {

void fill(vtkChartXY* chart, const ChartCanvas& c) {
  const auto& subjects = c.study.subjects;
  const std::size_t n = subjects.size();
  c.style_chart(chart, "time (s)", "");
  chart->GetAxis(vtkAxis::BOTTOM)->SetRange(c.page, c.page + kChartPage);
  const double rows = static_cast<double>(2 * n);
  chart->GetAxis(vtkAxis::LEFT)->SetRange(-0.6, rows - 0.4);
  // Rows from the top: A right, A left, B right, ...
  vtkNew<vtkDoubleArray> ticks;
  vtkNew<vtkStringArray> labels;
  auto row_y = [&](std::size_t i, int side) { return rows - 1 - static_cast<double>(2 * i + static_cast<std::size_t>(side)); };
  for (std::size_t i = 0; i < n; ++i)
    for (int side = 0; side < 2; ++side) {
      ticks->InsertNextValue(row_y(i, side));
      labels->InsertNextValue(short_label(subjects[i].subject.subject.label, kRowLabel) + (side == 0 ? " R" : " L"));
    }
  chart->GetAxis(vtkAxis::LEFT)->SetCustomTickPositions(ticks, labels);
  chart->GetAxis(vtkAxis::LEFT)->SetGridVisible(false);
  // Bar thickness from the plot height the chart will have (about 70 % of the image).
  const float row_px = static_cast<float>(0.68 * c.height / (rows + 0.2));
  const Colour amber{245, 190, 60};
  for (std::size_t i = 0; i < n; ++i) {
    const Trial& tr = subjects[i].trial;
    const std::vector<TimeInterval> r = stance_intervals(tr, Side::Right), l = stance_intervals(tr, Side::Left);
    // Double support behind both of the subject's rows.
    auto ds = xy_table("t", "double support");
    for (const TimeInterval& iv : double_support_intervals(tr)) {
      add_row(ds, iv.begin, row_y(i, 0) - 0.5);
      add_row(ds, iv.end, row_y(i, 0) - 0.5);
    }
    if (ds->GetNumberOfRows() > 0) {
      auto* p = vtkPlotLine::SafeDownCast(c.line(chart, ds, amber, 150, 1.9f * row_px));
      p->PolyLineOff();
      p->SetLegendVisibility(false);
    }
    for (int side = 0; side < 2; ++side) {
      const Colour col = side == 0 ? c.style.right : c.style.left;
      // Swing: an empty track, a thin line along the row.
      auto track = xy_table("t", "swing");
      add_row(track, 0, row_y(i, side));
      add_row(track, study_duration(c.study), row_y(i, side));
      c.line(chart, track, col, 255, 1.5f)->SetLegendVisibility(false);
      auto bars = xy_table("t", "stance");
      for (const TimeInterval& iv : side == 0 ? r : l) {
        add_row(bars, iv.begin, row_y(i, side));
        add_row(bars, iv.end, row_y(i, side));
      }
      auto* p = vtkPlotLine::SafeDownCast(c.line(chart, bars, col, 255, 0.62f * row_px));
      p->PolyLineOff();
      p->SetLegendVisibility(false);
    }
  }
  chart->SetShowLegend(false);
}

// The phases of the first subject's right strides over its top row, where there is room for the names.
bool label_phases(ChartCanvas& c) {
  if (!c.style.phases || c.study.subjects.empty()) return false;
  const SubjectResult& s = c.study.subjects[0];
  const auto phases = gait_phases(s.metrics.stance_pct);
  const int fs = std::max(8, c.font() * 2 / 3);
  const double top_row = static_cast<double>(2 * c.study.subjects.size()) - 1;
  std::vector<double> strikes;
  for (const GaitEventRecord& e : s.trial.events)
    if (e.heel_strike && e.side == Side::Right) strikes.push_back(e.time);
  for (std::size_t k = 0; k + 1 < strikes.size(); ++k) {
    const double t0 = strikes[k], T = strikes[k + 1] - strikes[k];
    for (const GaitPhase& p : phases) {
      const double a = c.to_px(t0 + p.begin_pct / 100 * T), b = c.to_px(t0 + p.end_pct / 100 * T);
      const double need = 0.5 * fs * static_cast<double>(std::strlen(p.abbreviation)) + 2;
      if (b - a < need || a < c.px0 || b > c.px1) continue;
      vtkNew<vtkTextActor> text;
      text->SetInput(p.abbreviation);
      text->GetTextProperty()->SetFontSize(fs);
      text->GetTextProperty()->SetColor(0.3, 0.32, 0.38);
      text->GetTextProperty()->SetJustificationToCentered();
      text->GetTextProperty()->SetVerticalJustificationToBottom();
      text->GetPositionCoordinate()->SetCoordinateSystemToViewport();
      text->SetPosition(0.5 * (a + b), c.to_py(top_row + 0.33));
      c.renderer->AddActor2D(text);
    }
  }
  return true;
}

void cursors(const ChartCanvas&, double t, CursorSink& out) { out.line_at(t, Colour{30, 30, 30}); }

}  // namespace

extern const ChartKindSpec kGaitDiagramChart{"Stance bars, double support shaded", false, true, fill,
                                             label_phases, cursors, "Stance, double support"};

}  // namespace agewalk
