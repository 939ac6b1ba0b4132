// What the chart kinds share (see chart_kind.h), and their registry.
#include "viz/chart_kind.h"


#include "analysis/session.h"
#include "viz/fonts.h"

#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkPlotArea.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace agewalk {

// Each kind's spec, k<Name>Chart, is defined in its file under viz/charts/; the list is analysis's
// (AGEWALK_CHART_KINDS, session.h), in the order of ChartKind.
#define AGEWALK_CHART_SPEC_DECLARATION(name, session_name) extern const ChartKindSpec k##name##Chart;
AGEWALK_CHART_KINDS(AGEWALK_CHART_SPEC_DECLARATION)
#undef AGEWALK_CHART_SPEC_DECLARATION

namespace {
#define AGEWALK_CHART_SPEC(name, session_name) &k##name##Chart,
const ChartKindSpec* const kRegistry[] = {AGEWALK_CHART_KINDS(AGEWALK_CHART_SPEC)};
#undef AGEWALK_CHART_SPEC
}  // namespace

const ChartKindSpec& chart_kind_spec(ChartKind k) {
  const auto i = static_cast<std::size_t>(k);
  if (i >= chart_kind_count()) throw std::invalid_argument("unknown chart kind");
  return *kRegistry[i];
}
std::size_t chart_kind_count() { return sizeof(kRegistry) / sizeof(kRegistry[0]); }

int ChartCanvas::font() const { return std::max(9, style.font_px); }

namespace {

// How wide a text is, in widths of a Latin letter: wide (CJK and similar) characters count about two.
double text_chars(const std::string& t) {
  double n = 0;
  for (std::size_t i = 0; i < t.size();) {
    const auto c = static_cast<unsigned char>(t[i]);
    const std::size_t len = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : 4;
    n += len >= 3 ? 1.8 : 1.0;
    i += len;
  }
  return n;
}

}  // namespace

void ChartCanvas::style_chart(vtkChartXY* chart, const char* x_title, const char* y_title) const {
  // The title fits the picture's width: a chart too narrow for its readable title at the full size takes its
  // short title (so that the charts of one grid keep one size), then a smaller font (bold text is about 0.6
  // of its size wide per character), never below 9 px.
  const ChartKindSpec& spec = chart_kind_spec(kind);
  // VTK centres the title over the plot, right of the left axis's labels, so it must also fit the plot's
  // width: most charts' labels are a few digits (the 0.92 leaves room for them), the gait diagram's are the
  // subjects' names (about 0.55 of the font wide per character; the title's face about 0.5 of its size).
  double plot = width;
  if (kind == ChartKind::GaitDiagram)
    for (const SubjectResult& s : study.subjects)
      plot = std::min(plot, width - 8.0 - 0.55 * font() * text_chars(short_label(s.subject.subject.label, kRowLabel) + " R"));
  auto fitting = [&](const char* t) {
    const double n = static_cast<double>(std::strlen(t));
    return std::min(0.92 * width / (0.6 * n), 0.95 * std::max(plot, 0.3 * width) / (0.5 * n));
  };
  const char* title = spec.short_title && fitting(spec.title) < font() + 2 ? spec.short_title : spec.title;
  chart->SetTitle(title);
  const double fit = fitting(title);
  chart->GetTitleProperties()->SetFontSize(std::max(9, std::min(font() + 2, static_cast<int>(fit))));
  chart->GetTitleProperties()->SetBold(true);
  chart->GetAxis(vtkAxis::BOTTOM)->SetTitle(x_title);
  chart->GetAxis(vtkAxis::LEFT)->SetTitle(y_title);
  for (int ax : {vtkAxis::BOTTOM, vtkAxis::LEFT}) {
    chart->GetAxis(ax)->GetTitleProperties()->SetFontSize(font());
    chart->GetAxis(ax)->GetTitleProperties()->SetBold(false);
    chart->GetAxis(ax)->GetLabelProperties()->SetFontSize(font());
    chart->GetAxis(ax)->SetBehavior(vtkAxis::FIXED);
    // The gait diagram's rows are named after the subjects.
    use_font_for(chart->GetAxis(ax)->GetLabelProperties(), all_labels(study));
  }
}

void ChartCanvas::value_axis(vtkChartXY* chart, double lo, double hi) const {
  vtkAxis* axis = chart->GetAxis(vtkAxis::LEFT);
  axis->SetRange(lo, hi);
  if (!(hi > lo)) return;
  // About one label per 45 pixels of a plot (the chart's height less its title and the bottom axis), three
  // to six.
  const int wanted = std::clamp(static_cast<int>((height - 4.0 * font()) / 45.0), 3, 6);
  const double raw = (hi - lo) / wanted;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / magnitude;
  double step = (f < 1.5 ? 1.0 : f < 3.5 ? 2.0 : f < 7.5 ? 5.0 : 10.0) * magnitude;
  auto count = [&](double s) { return static_cast<int>(std::floor(hi / s) - std::ceil(lo / s)) + 1; };
  while (count(step) < 3) {  // the next finer round step: 10 -> 5 -> 2 -> 1
    const double mantissa = step / std::pow(10.0, std::floor(std::log10(step) + 1e-9));
    step /= std::fabs(mantissa - 5.0) < 0.01 ? 2.5 : 2.0;
  }
  const int decimals = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  vtkNew<vtkDoubleArray> positions;
  vtkNew<vtkStringArray> labels;
  char text[32];
  for (double v = std::ceil(lo / step) * step; v <= hi + 1e-9 * step; v += step) {
    const double tick = std::fabs(v) < 1e-9 * step ? 0.0 : v;
    positions->InsertNextValue(tick);
    std::snprintf(text, sizeof text, "%.*f", decimals, tick);
    labels->InsertNextValue(text);
  }
  axis->SetCustomTickPositions(positions, labels);
}

void ChartCanvas::legend(vtkChartXY* chart) const {
  // Narrower, the legend covers the curves; the subjects' colours are named by their labels in the 3D view.
  chart->SetShowLegend(width >= 400);
  chart->GetLegend()->SetInline(false);
  chart->GetLegend()->GetLabelProperties()->SetFontSize(font());
  use_font_for(chart->GetLegend()->GetLabelProperties(), all_labels(study));
  chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
  chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
}

vtkPlot* ChartCanvas::line(vtkChartXY* chart, vtkTable* t, Colour c, unsigned char alpha, float width_px) const {
  vtkPlot* p = chart->AddPlot(vtkChart::LINE);
  // A line needs two points: a single one (a decade of one, a trial's last frame) is drawn as itself, none
  // not at all (a recorded trial outside the page shown).
  if (t->GetNumberOfRows() == 1) t->InsertNextRow(t->GetRow(0));
  if (t->GetNumberOfRows() == 0) p->SetVisible(false);
  p->SetInputData(t, 0, 1);
  p->SetColor(c.r, c.g, c.b, alpha);
  p->SetWidth(width_px);
  return p;
}

void ChartCanvas::vertical(vtkChartXY* chart, double x, double y0, double y1, Colour c, unsigned char alpha,
                           bool dashed) const {
  auto t = xy_table("x", "y");
  add_row(t, x, y0);
  add_row(t, x, y1);
  vtkPlot* p = line(chart, t, c, alpha, 1.5f);
  if (dashed) p->GetPen()->SetLineType(vtkPen::DASH_LINE);
  p->SetLegendVisibility(false);
}

void ChartCanvas::band(vtkChartXY* chart, const std::vector<double>& x, const std::vector<double>& lo,
                       const std::vector<double>& hi, Colour c, unsigned char alpha) const {
  vtkNew<vtkTable> t;
  vtkNew<vtkDoubleArray> xs, y0, y1;
  xs->SetName("x");
  y0->SetName("lo");
  y1->SetName("hi");
  for (std::size_t k = 0; k < x.size(); ++k) {
    xs->InsertNextValue(x[k]);
    y0->InsertNextValue(lo[k]);
    y1->InsertNextValue(hi[k]);
  }
  t->AddColumn(xs);
  t->AddColumn(y0);
  t->AddColumn(y1);
  auto* area = vtkPlotArea::SafeDownCast(chart->AddPlot(vtkChart::AREA));
  area->SetInputData(t);
  area->SetInputArray(0, "x");
  area->SetInputArray(1, "lo");
  area->SetInputArray(2, "hi");
  area->SetColor(c.r, c.g, c.b, alpha);
  area->SetLegendVisibility(false);
}

vtkSmartPointer<vtkTable> xy_table(const char* xname, const char* yname) {
  auto t = vtkSmartPointer<vtkTable>::New();
  vtkNew<vtkDoubleArray> xs, ys;
  xs->SetName(xname);
  ys->SetName(yname);
  t->AddColumn(xs);
  t->AddColumn(ys);
  return t;
}

void add_row(vtkTable* t, double x, double y) {
  vtkDoubleArray::SafeDownCast(t->GetColumn(0))->InsertNextValue(x);
  vtkDoubleArray::SafeDownCast(t->GetColumn(1))->InsertNextValue(y);
}

std::string short_label(const std::string& label, std::size_t n) {
  // Counted in characters, not bytes (a label may be in any script), and never cut inside one.
  auto start = [&](std::size_t i) { return (static_cast<unsigned char>(label[i]) & 0xC0) != 0x80; };
  auto offset_of = [&](std::size_t k) {  // bytes of the first k characters
    std::size_t c = 0;
    for (std::size_t i = 0; i < label.size(); ++i)
      if (start(i) && c++ == k) return i;
    return label.size();
  };
  if (offset_of(n) >= label.size()) return label;
  if (n == 0) return "";
  const std::size_t cut = offset_of(n);
  // A parenthesis that does not fit goes whole ("65 y (stage 1)" -> "65 y").
  const auto paren = label.rfind(" (", cut);
  const auto close = paren == std::string::npos ? std::string::npos : label.find(')', paren);
  if (paren != std::string::npos && paren > 0 && (close == std::string::npos || close >= cut)) return label.substr(0, paren);
  const auto space = label.rfind(' ', cut);
  if (space != std::string::npos && space > 0) return label.substr(0, space);
  return label.substr(0, offset_of(n - 1)) + ".";
}

}  // namespace agewalk
