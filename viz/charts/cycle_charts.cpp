// The charts over the gait cycle: the joint angles (hip, knee, ankle, pelvis, shoulder, elbow) and the
// kinetics estimated from the motion (ground reaction force, ankle moment, joint powers). Each subject's mean
// curve with its +/- SD band and its toe off, the gait phases behind them when asked for.
#include "viz/chart_kind.h"

#include <vtkAxis.h>
#include <vtkChartXY.h>
#include <vtkNew.h>
#include <vtkPlot.h>
#include <vtkRenderer.h>
#include <vtkTable.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <algorithm>

namespace agewalk {

namespace {

// One curve over the cycle of a subject: its mean, its SD, over how many strides; a secondary curve (the
// ground reaction force's fore-aft part beside the vertical) is drawn thinner and lighter, without a band.
struct Series {
  const std::array<double, 101>* mean;
  const std::array<double, 101>* sd;
  int strides;
  bool primary;
};

Series angle_series(const SubjectResult& s, Angle a) {
  const std::size_t i = index(a);
  return {&s.curves.mean[i], &s.curves.sd[i], s.curves.strides[i], true};
}
Series kinetic_series(const SubjectResult& s, Kinetic q, bool primary = true) {
  const CycleCurve& c = s.kinetics.curve[index(q)];
  return {&c.mean, &c.sd, c.strides, primary};
}

std::vector<Series> series_of(ChartKind k, const SubjectResult& s) {
  switch (k) {
    case ChartKind::Hip: return {angle_series(s, Angle::HipFlexionR)};
    case ChartKind::Knee: return {angle_series(s, Angle::KneeFlexionR)};
    case ChartKind::Ankle: return {angle_series(s, Angle::AnkleFlexionR)};
    case ChartKind::PelvisTilt: return {angle_series(s, Angle::PelvisTilt)};
    case ChartKind::PelvisObliquity: return {angle_series(s, Angle::PelvisObliquity)};
    case ChartKind::PelvisRotation: return {angle_series(s, Angle::PelvisRotation)};
    case ChartKind::Shoulder: return {angle_series(s, Angle::ShoulderFlexionR)};
    case ChartKind::Elbow: return {angle_series(s, Angle::ElbowFlexionR)};
    case ChartKind::Grf:
      return {kinetic_series(s, Kinetic::GrfVerticalR), kinetic_series(s, Kinetic::GrfApR, false)};
    case ChartKind::AnkleMoment: return {kinetic_series(s, Kinetic::AnkleMomentR)};
    case ChartKind::AnklePower: return {kinetic_series(s, Kinetic::AnklePowerR)};
    case ChartKind::KneePower: return {kinetic_series(s, Kinetic::KneePowerR)};
    case ChartKind::HipAbductorMoment: return {kinetic_series(s, Kinetic::HipAbductorMomentR)};
    default: return {kinetic_series(s, Kinetic::HipPowerR)};
  }
}

const char* y_title_of(ChartKind k) {
  switch (k) {
    case ChartKind::Grf: return "body weights";
    case ChartKind::AnkleMoment:
    case ChartKind::HipAbductorMoment: return "N m/kg";
    case ChartKind::AnklePower:
    case ChartKind::KneePower:
    case ChartKind::HipPower: return "W/kg";
    default: return "deg";
  }
}

bool kinetic(ChartKind k) {
  return k == ChartKind::Grf || k == ChartKind::AnkleMoment || k == ChartKind::AnklePower ||
         k == ChartKind::KneePower || k == ChartKind::HipPower || k == ChartKind::HipAbductorMoment;
}

void fill(vtkChartXY* chart, const ChartCanvas& c) {
  const auto& subjects = c.study.subjects;
  double lo = 1e9, hi = -1e9;
  for (const SubjectResult& s : subjects)
    for (const Series& v : series_of(c.kind, s)) {
      if (v.strides < 1) continue;
      for (std::size_t k = 0; k <= 100; ++k) {
        const double sd = v.strides > 1 && v.primary ? (*v.sd)[k] : 0.0;
        lo = std::min(lo, (*v.mean)[k] - sd);
        hi = std::max(hi, (*v.mean)[k] + sd);
      }
    }
  if (lo > hi) lo = -1, hi = 1;  // nothing to draw: an empty plot with its axes
  if (kinetic(c.kind)) lo = std::min(lo, 0.0), hi = std::max(hi, 0.0);  // the zero line is in view
  // Padding in the chart's own units: a degree for the angles, a tenth of the span for the kinetics.
  const double pad = 0.08 * (hi - lo + (kinetic(c.kind) ? 0.0 : 1.0)) + (hi - lo <= 0 ? 0.1 : 0.0);
  lo -= pad;
  hi += pad + (c.style.phases ? 0.12 * (hi - lo) : 0.0);  // room for the phase names
  c.style_chart(chart, "gait cycle (%)", y_title_of(c.kind));
  chart->GetAxis(vtkAxis::BOTTOM)->SetRange(0, 100);
  c.value_axis(chart, lo, hi);
  if (c.style.phases && !subjects.empty()) {
    // Alternate bands for the phases of the first subject's cycle.
    const auto phases = gait_phases(subjects[0].metrics.stance_pct);
    for (std::size_t p = 0; p < phases.size(); p += 2) {
      const double mid = 0.5 * (phases[p].begin_pct + phases[p].end_pct);
      c.band(chart, {phases[p].begin_pct, mid, phases[p].end_pct}, {lo, lo, lo}, {hi, hi, hi}, Colour{230, 234, 242}, 255);
    }
  }
  if (kinetic(c.kind)) {  // the zero line: forces, moments and powers change sign
    auto t = xy_table("x", "zero");
    add_row(t, 0, 0);
    add_row(t, 100, 0);
    c.line(chart, t, Colour{120, 124, 132}, 200, 1.0f)->SetLegendVisibility(false);
  }
  std::vector<double> cycle(101), lower(101), upper(101);
  for (std::size_t k = 0; k <= 100; ++k) cycle[k] = static_cast<double>(k);
  for (std::size_t i = 0; i < subjects.size(); ++i) {
    const SubjectResult& s = subjects[i];
    const Colour col = c.subject_colour(i);
    for (const Series& v : series_of(c.kind, s)) {
      if (v.strides < 1) continue;
      if (v.primary && v.strides > 1) {  // mean +/- SD band
        for (std::size_t k = 0; k <= 100; ++k) {
          lower[k] = (*v.mean)[k] - (*v.sd)[k];
          upper[k] = (*v.mean)[k] + (*v.sd)[k];
        }
        c.band(chart, cycle, lower, upper, col, 60);
      }
      auto t = xy_table("cycle", short_label(s.subject.subject.label, kLegendLabel).c_str());
      for (std::size_t k = 0; k <= 100; ++k) add_row(t, static_cast<double>(k), (*v.mean)[k]);
      vtkPlot* p = c.line(chart, t, col, v.primary ? 255 : 150, v.primary ? 2.5f : 1.5f);
      if (!v.primary) p->SetLegendVisibility(false);
    }
    c.vertical(chart, s.curves.toe_off_pct[0], lo, hi, col, 170, true);  // toe off
  }
  c.legend(chart);
}

// Names of the gait phases along the top of the chart.
bool label_phases(ChartCanvas& c) {
  if (!c.style.phases || c.study.subjects.empty()) return false;
  for (const GaitPhase& p : gait_phases(c.study.subjects[0].metrics.stance_pct)) {
    vtkNew<vtkTextActor> a;
    a->SetInput(p.abbreviation);
    a->GetTextProperty()->SetFontSize(std::max(8, c.font() - 3));
    a->GetTextProperty()->SetColor(0.35, 0.38, 0.45);
    a->GetTextProperty()->SetJustificationToCentered();
    a->GetTextProperty()->SetVerticalJustificationToTop();
    a->GetPositionCoordinate()->SetCoordinateSystemToViewport();
    a->SetPosition(c.to_px(0.5 * (p.begin_pct + p.end_pct)), c.py1 - 2);
    c.renderer->AddActor2D(a);
  }
  return true;
}

// Each subject's cursor at its own phase of the cycle.
void cursors(const ChartCanvas& c, double t, CursorSink& out) {
  for_each_frame_at(c.study, t, [&](std::size_t i, const SubjectResult& s, std::size_t f) {
    out.line_at(100.0 * s.trial.phase[f], c.subject_colour(i));
  });
}

}  // namespace

extern const ChartKindSpec kHipChart{"Hip flexion (deg)", true, false, fill, label_phases, cursors};
extern const ChartKindSpec kKneeChart{"Knee flexion (deg)", true, false, fill, label_phases, cursors};
extern const ChartKindSpec kAnkleChart{"Ankle dorsiflexion (deg)", true, false, fill, label_phases, cursors};
extern const ChartKindSpec kPelvisTiltChart{"Pelvic tilt, anterior (deg)", true, false, fill, label_phases, cursors};
extern const ChartKindSpec kPelvisObliquityChart{"Pelvic obliquity, up (deg)", true, false, fill,
                                                 label_phases, cursors};
extern const ChartKindSpec kPelvisRotationChart{"Pelvic rotation, forward (deg)", true, false, fill,
                                                label_phases, cursors};
extern const ChartKindSpec kShoulderChart{"Shoulder flexion (deg)", true, false, fill, label_phases, cursors};
extern const ChartKindSpec kElbowChart{"Elbow flexion (deg)", true, false, fill, label_phases, cursors};
// Estimated from the motion (analysis/kinetics.h), right foot and leg. The short titles (narrow charts, as
// in the app's Kinetics tab) leave the unit to the value axis's title, so that the six keep one font size.
extern const ChartKindSpec kGrfChart{"Ground reaction force, est. (BW): vertical, fore-aft thin", true, false, fill,
                                     label_phases, cursors, "Ground force, est."};
extern const ChartKindSpec kAnkleMomentChart{"Ankle moment, est., plantarflexor + (N m/kg)", true, false, fill, label_phases,
                                             cursors, "Ankle moment, est."};
extern const ChartKindSpec kAnklePowerChart{"Ankle power, est., generation + (W/kg)", true, false, fill, label_phases, cursors,
                                            "Ankle power, est."};
extern const ChartKindSpec kKneePowerChart{"Knee power, est., generation + (W/kg)", true, false, fill, label_phases, cursors,
                                           "Knee power, est."};
extern const ChartKindSpec kHipPowerChart{"Hip power, est., generation + (W/kg)", true, false, fill, label_phases, cursors,
                                          "Hip power, est."};
extern const ChartKindSpec kHipAbductorMomentChart{"Hip abductor moment, est., frontal plane (N m/kg)", true, false, fill,
                                                   label_phases, cursors, "Hip abductors, est."};

}  // namespace agewalk
