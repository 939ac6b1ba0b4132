// Charts (VTK charts) drawn once into an image on a small offscreen window of their own, then shown as the
// textured background of their region in the target window; the cursors are 2D lines and dots over it.
// Redrawing a chart with its text costs far more than a frame of the 3D scene in software rendering,
// and only the cursors move while the clock runs.
#include "viz/views.h"

#include "analysis/format.h"
#include "analysis/metric_table.h"
#include "viz/x_display.h"

#include <vtkActor2D.h>
#include <vtkAxis.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextActor.h>
#include <vtkContextScene.h>
#include <vtkCoordinate.h>
#include <vtkDoubleArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkPlotArea.h>
#include <vtkPlotLine.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty2D.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTexture.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace agewalk {

namespace {

constexpr double kPage = 4.0;        // s shown by the time charts
constexpr double kPageStep = 3.0;    // s between page starts: a second of overlap

Angle angle_of(ChartKind k) {
  switch (k) {
    case ChartKind::Hip: return Angle::HipFlexionR;
    case ChartKind::Knee: return Angle::KneeFlexionR;
    case ChartKind::Ankle: return Angle::AnkleFlexionR;
    case ChartKind::PelvisTilt: return Angle::PelvisTilt;
    case ChartKind::PelvisObliquity: return Angle::PelvisObliquity;
    case ChartKind::PelvisRotation: return Angle::PelvisRotation;
    case ChartKind::Shoulder: return Angle::ShoulderFlexionR;
    default: return Angle::ElbowFlexionR;
  }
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

}  // namespace

constexpr double kLineWidth = 2, kDotSize = 10;  // the cursors, pixels

namespace {
// A subject's label in at most n characters: whole words while they fit ("65 y (stage 1)" -> "65 y"),
// else cut with a full stop.
std::string short_label(const std::string& label, std::size_t n) {
  if (label.size() <= n) return label;
  const auto space = label.rfind(' ', n);
  if (space != std::string::npos && space > 0) return label.substr(0, space);
  return label.substr(0, n - 1) + ".";
}
}  // namespace

struct ChartView::Impl {
  vtkRenderWindow* window;
  Rect area;
  ChartKind kind;
  Style style;
  const StudyResult* study = nullptr;

  // Shown in the target window: the chart image as background, the cursors over it.
  vtkNew<vtkRenderer> overlay;
  vtkNew<vtkTexture> texture;
  vtkNew<vtkPolyData> lines, dots;
  vtkNew<vtkActor2D> lines_actor, dots_actor;

  // Where the chart is drawn.
  vtkNew<vtkRenderWindow> canvas;
  vtkNew<vtkRenderer> canvas_renderer;
  vtkNew<vtkWindowToImageFilter> grabber;
  vtkSmartPointer<vtkContextActor> canvas_actor;
  vtkSmartPointer<vtkContextScene> canvas_scene;

  std::vector<CursorMark> marks;  // the cursors in window pixels
  bool host = false;              // painted by the host: picture instead of the overlay
  std::vector<std::uint8_t> picture;
  int width = 0, height = 0;  // of the image, in pixels
  double page = -1;           // first second of a time chart's page
  bool dirty = true;
  int redraws = 0;
  // Plot area in image pixels and its data range.
  double px0 = 0, px1 = 1, py0 = 0, py1 = 1, xmin = 0, xmax = 1, ymin = 0, ymax = 1;

  Impl(vtkRenderWindow* w, Rect a, ChartKind k, const Style& s) : window(w), area(a), kind(k), style(s) {
    overlay->SetViewport(area.x0, area.y0, area.x1, area.y1);
    overlay->SetBackground(1, 1, 1);
    overlay->SetBackgroundTexture(texture);
    overlay->TexturedBackgroundOff();
    texture->InterpolateOff();
    for (vtkPolyData* pd : {lines.Get(), dots.Get()}) {
      vtkNew<vtkPoints> p;
      pd->SetPoints(p);
      vtkNew<vtkCellArray> c;
      if (pd == lines.Get()) pd->SetLines(c); else pd->SetVerts(c);
      vtkNew<vtkUnsignedCharArray> colours;
      colours->SetNumberOfComponents(4);
      pd->GetCellData()->SetScalars(colours);
    }
    for (auto [pd, actor] : {std::pair{lines.Get(), lines_actor.Get()}, std::pair{dots.Get(), dots_actor.Get()}}) {
      vtkNew<vtkPolyDataMapper2D> m;
      m->SetInputData(pd);
      m->SetScalarModeToUseCellData();
      m->SetColorModeToDirectScalars();
      vtkNew<vtkCoordinate> c;
      c->SetCoordinateSystemToViewport();
      m->SetTransformCoordinate(c);
      actor->SetMapper(m);
      overlay->AddActor2D(actor);
    }
    lines_actor->GetProperty()->SetLineWidth(static_cast<float>(kLineWidth));
    dots_actor->GetProperty()->SetPointSize(static_cast<float>(kDotSize));
    window->AddRenderer(overlay);

    canvas->SetDisplayId(x_display());
    canvas->SetOffScreenRendering(1);
    canvas->SetMultiSamples(0);
    canvas->AddRenderer(canvas_renderer);
    canvas_renderer->SetBackground(1, 1, 1);
    grabber->SetInput(canvas);
    grabber->SetInputBufferTypeToRGB();
    grabber->ReadFrontBufferOff();
    grabber->ShouldRerenderOff();
  }
  ~Impl() {
    if (!host) window->RemoveRenderer(overlay);
  }

  bool time_chart() const { return kind == ChartKind::GaitDiagram || kind == ChartKind::ComVertical; }

  // The page of a time chart that shows time t.
  double page_for(double t) const {
    const double d = study ? study_duration(*study) : 0;
    if (d <= kPage) return 0;
    const double p = std::floor(std::max(0.0, t) / kPageStep) * kPageStep;
    return std::min(p, d - kPage);
  }

  double last_t = 0;
  void update(double t) {
    last_t = t;
    int size[2] = {0, 0};
    const int* ws = window->GetSize();
    size[0] = static_cast<int>(std::lround((area.x1 - area.x0) * ws[0]));
    size[1] = static_cast<int>(std::lround((area.y1 - area.y0) * ws[1]));
    if (size[0] < 8 || size[1] < 8 || !study) return;
    const double p = time_chart() ? page_for(t) : 0;
    if (dirty || size[0] != width || size[1] != height || p != page) {
      width = size[0];
      height = size[1];
      page = p;
      draw_image();
      dirty = false;
    }
    place_cursors(t);
  }

  // Image x, y of a data point.
  double to_px(double x) const { return px0 + (x - xmin) / (xmax - xmin) * (px1 - px0); }
  double to_py(double y) const { return py0 + (y - ymin) / (ymax - ymin) * (py1 - py0); }

  // The cursors at time t, as marks in window pixels; without a host, also as the overlay's lines and dots
  // (in its viewport's pixels).
  void place_cursors(double t) {
    marks.clear();
    // The overlay's origin in the window, as VTK places a viewport.
    const int* ws = window->GetSize();
    const double ox = std::floor(area.x0 * ws[0] + 0.5), oy = std::floor(area.y0 * ws[1] + 0.5);
    auto vline = [&](double x, Colour c) {
      if (x >= px0 - 0.5 && x <= px1 + 0.5) marks.push_back({CursorMark::Line, ox + x, oy + py0, ox + x, oy + py1, kLineWidth, c});
    };
    auto dot = [&](double x, double y, Colour c) {
      if (x >= px0 && x <= px1 && y >= py0 && y <= py1) marks.push_back({CursorMark::Dot, ox + x, oy + y, ox + x, oy + y, kDotSize, c});
    };
    const Colour black{30, 30, 30};
    for (std::size_t i = 0; i < study->subjects.size(); ++i) {
      const Trial& tr = study->subjects[i].trial;
      if (tr.frames() == 0) continue;
      const std::size_t f = frame_at(tr, t);
      const Colour c = style.subjects[i % style.subjects.size()];
      if (over_gait_cycle(kind)) vline(to_px(100.0 * tr.phase[f]), c);
      const ComPath& com = study->subjects[i].com;
      if (f < com.vertical.size()) {
        if (kind == ChartKind::ComVertical) dot(to_px(t), to_py(100.0 * com.vertical[f]), c);
        if (kind == ChartKind::ComTop) dot(to_px(100.0 * com.forward[f]), to_py(100.0 * com.lateral[f]), c);
      }
    }
    if (time_chart()) vline(to_px(t), black);
    if (host) return;  // the host paints the marks
    vtkPoints* lp = lines->GetPoints();
    vtkPoints* dp = dots->GetPoints();
    lp->Reset();
    dp->Reset();
    vtkNew<vtkCellArray> lc, dc;
    vtkNew<vtkUnsignedCharArray> lcol, dcol;
    lcol->SetNumberOfComponents(4);
    dcol->SetNumberOfComponents(4);
    for (const CursorMark& m : marks) {
      const unsigned char rgba[4] = {m.colour.r, m.colour.g, m.colour.b, 255};
      if (m.kind == CursorMark::Line) {
        const vtkIdType ids[2] = {lp->InsertNextPoint(m.x0 - ox, m.y0 - oy, 0), lp->InsertNextPoint(m.x1 - ox, m.y1 - oy, 0)};
        lc->InsertNextCell(2, ids);
        lcol->InsertNextTypedTuple(rgba);
      } else {
        const vtkIdType id = dp->InsertNextPoint(m.x0 - ox, m.y0 - oy, 0);
        dc->InsertNextCell(1, &id);
        dcol->InsertNextTypedTuple(rgba);
      }
    }
    lines->SetLines(lc);
    lines->GetCellData()->SetScalars(lcol);
    dots->SetVerts(dc);
    dots->GetCellData()->SetScalars(dcol);
    lp->Modified();
    dp->Modified();
  }

  // Draws the chart into the canvas and copies it into the texture. The context actor (and with it the
  // device's cache of rendered text) lives as long as the view; only the chart item is new.
  void draw_image() {
    ++redraws;
    canvas->SetSize(width, height);
    canvas_renderer->RemoveAllViewProps();
    if (kind == ChartKind::Metrics) {
      draw_metrics();
      canvas->Render();
    } else {
      if (!canvas_actor) {
        canvas_actor = vtkSmartPointer<vtkContextActor>::New();
        canvas_scene = vtkSmartPointer<vtkContextScene>::New();
        canvas_actor->SetScene(canvas_scene);
        canvas_scene->SetRenderer(canvas_renderer);
      }
      canvas_renderer->AddActor(canvas_actor);
      canvas_scene->ClearItems();
      vtkNew<vtkChartXY> chart;
      canvas_scene->AddItem(chart);
      fill(chart);
      canvas->Render();  // lays the axes out and draws
      vtkAxis* bx = chart->GetAxis(vtkAxis::BOTTOM);
      vtkAxis* ly = chart->GetAxis(vtkAxis::LEFT);
      px0 = bx->GetPoint1()[0];
      px1 = bx->GetPoint2()[0];
      py0 = ly->GetPoint1()[1];
      py1 = ly->GetPoint2()[1];
      xmin = bx->GetMinimum();
      xmax = bx->GetMaximum();
      ymin = ly->GetMinimum();
      ymax = ly->GetMaximum();
      if (style.phases && (over_gait_cycle(kind) || kind == ChartKind::GaitDiagram)) {
        if (kind == ChartKind::GaitDiagram) label_diagram_phases(); else label_phases();  // from the axes just laid out
        canvas->Render();
      }
    }
    grabber->Modified();
    grabber->Update();
    if (host) {
      keep_picture(grabber->GetOutput());
      return;
    }
    vtkNew<vtkImageData> image;
    image->DeepCopy(grabber->GetOutput());
    texture->SetInputData(image);
    texture->Modified();
    overlay->TexturedBackgroundOn();
  }

  // The grabbed RGB image (bottom row first) as the host's picture (top row first, B G R A).
  void keep_picture(vtkImageData* image) {
    int dims[3];
    image->GetDimensions(dims);
    const auto w = static_cast<std::size_t>(dims[0]), h = static_cast<std::size_t>(dims[1]);
    const auto* rgb = static_cast<const std::uint8_t*>(image->GetScalarPointer());
    picture.resize(w * h * 4);
    for (std::size_t y = 0; y < h; ++y) {
      const std::uint8_t* src = rgb + (h - 1 - y) * w * 3;
      std::uint8_t* dst = picture.data() + y * w * 4;
      for (std::size_t x = 0; x < w; ++x, src += 3, dst += 4) {
        dst[0] = src[2];
        dst[1] = src[1];
        dst[2] = src[0];
        dst[3] = 255;
      }
    }
  }

  int font() const { return std::max(9, style.font_px); }

  void style_chart(vtkChartXY* chart, const char* x_title, const char* y_title) {
    chart->SetTitle(title(kind));
    chart->GetTitleProperties()->SetFontSize(font() + 2);
    chart->GetTitleProperties()->SetBold(true);
    chart->GetAxis(vtkAxis::BOTTOM)->SetTitle(x_title);
    chart->GetAxis(vtkAxis::LEFT)->SetTitle(y_title);
    for (int ax : {vtkAxis::BOTTOM, vtkAxis::LEFT}) {
      chart->GetAxis(ax)->GetTitleProperties()->SetFontSize(font());
      chart->GetAxis(ax)->GetTitleProperties()->SetBold(false);
      chart->GetAxis(ax)->GetLabelProperties()->SetFontSize(font());
      chart->GetAxis(ax)->SetBehavior(vtkAxis::FIXED);
    }
  }

  // The legend beside the plot (the chart makes room for it), where no curve or cursor crosses it. A
  // narrow chart keeps its width for the plot and shows none: the subjects' colours are keyed by their
  // labels in the 3D view.
  void legend(vtkChartXY* chart) {
    chart->SetShowLegend(width >= 300);
    chart->GetLegend()->SetInline(false);
    chart->GetLegend()->GetLabelProperties()->SetFontSize(font());
    chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
    chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
  }

  vtkPlot* line(vtkChartXY* chart, vtkTable* t, Colour c, unsigned char alpha, float width_px) {
    vtkPlot* p = chart->AddPlot(vtkChart::LINE);
    p->SetInputData(t, 0, 1);
    p->SetColor(c.r, c.g, c.b, alpha);
    p->SetWidth(width_px);
    return p;
  }

  void vertical(vtkChartXY* chart, double x, double y0, double y1, Colour c, unsigned char alpha, bool dashed) {
    auto t = xy_table("x", "y");
    add_row(t, x, y0);
    add_row(t, x, y1);
    vtkPlot* p = line(chart, t, c, alpha, 1.5f);
    if (dashed) p->GetPen()->SetLineType(vtkPen::DASH_LINE);
    p->SetLegendVisibility(false);
  }

  void fill(vtkChartXY* chart) {
    const auto& subjects = study->subjects;
    if (over_gait_cycle(kind)) {
      const std::size_t a = index(angle_of(kind));
      double lo = 1e9, hi = -1e9;
      for (const SubjectResult& s : subjects)
        for (std::size_t k = 0; k <= 100; ++k) {
          const double sd = s.curves.strides[a] > 1 ? s.curves.sd[a][k] : 0.0;
          lo = std::min(lo, s.curves.mean[a][k] - sd);
          hi = std::max(hi, s.curves.mean[a][k] + sd);
        }
      const double pad = 0.08 * (hi - lo + 1);
      lo -= pad;
      hi += pad + (style.phases ? 0.12 * (hi - lo) : 0.0);  // room for the phase names
      style_chart(chart, "gait cycle (%)", "deg");
      chart->GetAxis(vtkAxis::BOTTOM)->SetRange(0, 100);
      chart->GetAxis(vtkAxis::LEFT)->SetRange(lo, hi);
      if (style.phases && !subjects.empty()) {
        // Alternate bands for the phases of the first subject's cycle.
        const auto phases = gait_phases(subjects[0].metrics.stance_pct);
        for (std::size_t p = 0; p < phases.size(); p += 2) {
          vtkNew<vtkTable> t;
          vtkNew<vtkDoubleArray> xs, y0, y1;
          xs->SetName("x");
          y0->SetName("lo");
          y1->SetName("hi");
          const double mid = 0.5 * (phases[p].begin_pct + phases[p].end_pct);
          for (double x : {phases[p].begin_pct, mid, phases[p].end_pct}) {
            xs->InsertNextValue(x);
            y0->InsertNextValue(lo);
            y1->InsertNextValue(hi);
          }
          t->AddColumn(xs);
          t->AddColumn(y0);
          t->AddColumn(y1);
          auto* area_plot = vtkPlotArea::SafeDownCast(chart->AddPlot(vtkChart::AREA));
          area_plot->SetInputData(t);
          area_plot->SetInputArray(0, "x");
          area_plot->SetInputArray(1, "lo");
          area_plot->SetInputArray(2, "hi");
          area_plot->SetColor(static_cast<unsigned char>(230), 234, 242, 255);
          area_plot->SetLegendVisibility(false);
        }
      }
      for (std::size_t i = 0; i < subjects.size(); ++i) {
        const SubjectResult& s = subjects[i];
        const Colour c = style.subjects[i % style.subjects.size()];
        if (s.curves.strides[a] > 1) {  // mean +/- SD band
          vtkNew<vtkTable> t;
          vtkNew<vtkDoubleArray> xs, y0, y1;
          xs->SetName("x");
          y0->SetName("lo");
          y1->SetName("hi");
          for (std::size_t k = 0; k <= 100; ++k) {
            xs->InsertNextValue(static_cast<double>(k));
            y0->InsertNextValue(s.curves.mean[a][k] - s.curves.sd[a][k]);
            y1->InsertNextValue(s.curves.mean[a][k] + s.curves.sd[a][k]);
          }
          t->AddColumn(xs);
          t->AddColumn(y0);
          t->AddColumn(y1);
          auto* band = vtkPlotArea::SafeDownCast(chart->AddPlot(vtkChart::AREA));
          band->SetInputData(t);
          band->SetInputArray(0, "x");
          band->SetInputArray(1, "lo");
          band->SetInputArray(2, "hi");
          band->SetColor(c.r, c.g, c.b, 60);
          band->SetLegendVisibility(false);
        }
        auto t = xy_table("cycle", s.subject.subject.label.c_str());
        for (std::size_t k = 0; k <= 100; ++k) add_row(t, static_cast<double>(k), s.curves.mean[a][k]);
        line(chart, t, c, 255, 2.5f);
        vertical(chart, s.curves.toe_off_pct[0], lo, hi, c, 170, true);  // toe off
      }
      legend(chart);
    } else if (kind == ChartKind::GaitDiagram) {
      fill_gait_diagram(chart);
    } else if (kind == ChartKind::ComVertical) {
      style_chart(chart, "time (s)", "cm");
      double lo = -1, hi = 1;
      for (std::size_t i = 0; i < subjects.size(); ++i) {
        const SubjectResult& s = subjects[i];
        auto t = xy_table("t", s.subject.subject.label.c_str());
        for (std::size_t k = 0; k < s.trial.frames(); ++k) {
          const double tt = s.trial.time[k];
          if (tt < page - 0.05 || tt > page + kPage + 0.05) continue;
          const double v = 100.0 * s.com.vertical[k];
          add_row(t, tt, v);
          lo = std::min(lo, v);
          hi = std::max(hi, v);
        }
        line(chart, t, style.subjects[i % style.subjects.size()], 255, 2.0f);
      }
      const double pad = 0.15 * (hi - lo);
      chart->GetAxis(vtkAxis::BOTTOM)->SetRange(page, page + kPage);
      chart->GetAxis(vtkAxis::LEFT)->SetRange(lo - pad, hi + 2 * pad);
      legend(chart);
    } else if (kind == ChartKind::ComTop) {
      style_chart(chart, "forward sway (cm)", "lateral sway (cm)");
      double ext = 1;
      for (std::size_t i = 0; i < subjects.size(); ++i) {
        const SubjectResult& s = subjects[i];
        auto t = xy_table("forward", s.subject.subject.label.c_str());
        // Away from the trial's ends, where the moving average is one-sided.
        const auto skip = static_cast<std::size_t>(s.metrics.stride_time_s * s.trial.rate);
        for (std::size_t k = skip; k + skip < s.trial.frames(); ++k) {
          add_row(t, 100.0 * s.com.forward[k], 100.0 * s.com.lateral[k]);
          ext = std::max({ext, std::fabs(100.0 * s.com.forward[k]), std::fabs(100.0 * s.com.lateral[k])});
        }
        line(chart, t, style.subjects[i % style.subjects.size()], 200, 1.5f);
      }
      ext *= 1.2;
      chart->GetAxis(vtkAxis::BOTTOM)->SetRange(-ext, ext);
      chart->GetAxis(vtkAxis::LEFT)->SetRange(-ext, 1.35 * ext);
      legend(chart);
    }
  }

  void fill_gait_diagram(vtkChartXY* chart) {
    const auto& subjects = study->subjects;
    const std::size_t n = subjects.size();
    style_chart(chart, "time (s)", "");
    chart->GetAxis(vtkAxis::BOTTOM)->SetRange(page, page + kPage);
    const double rows = static_cast<double>(2 * n);
    chart->GetAxis(vtkAxis::LEFT)->SetRange(-0.6, rows - 0.4);
    // Rows from the top: A right, A left, B right, ...
    vtkNew<vtkDoubleArray> ticks;
    vtkNew<vtkStringArray> labels;
    auto row_y = [&](std::size_t i, int side) { return rows - 1 - static_cast<double>(2 * i + static_cast<std::size_t>(side)); };
    for (std::size_t i = 0; i < n; ++i)
      for (int side = 0; side < 2; ++side) {
        ticks->InsertNextValue(row_y(i, side));
        labels->InsertNextValue(short_label(subjects[i].subject.subject.label, 10) + (side == 0 ? " R" : " L"));
      }
    chart->GetAxis(vtkAxis::LEFT)->SetCustomTickPositions(ticks, labels);
    chart->GetAxis(vtkAxis::LEFT)->SetGridVisible(false);
    // Bar thickness from the plot height the chart will have (about 70 % of the image).
    const float row_px = static_cast<float>(0.68 * height / (rows + 0.2));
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
        auto* p = vtkPlotLine::SafeDownCast(line(chart, ds, amber, 150, 1.9f * row_px));
        p->PolyLineOff();
        p->SetLegendVisibility(false);
      }
      for (int side = 0; side < 2; ++side) {
        const Colour c = side == 0 ? style.right : style.left;
        // Swing: an empty track, a thin line along the row.
        auto track = xy_table("t", "swing");
        add_row(track, 0, row_y(i, side));
        add_row(track, study_duration(*study), row_y(i, side));
        line(chart, track, c, 255, 1.5f)->SetLegendVisibility(false);
        auto bars = xy_table("t", "stance");
        for (const TimeInterval& iv : side == 0 ? r : l) {
          add_row(bars, iv.begin, row_y(i, side));
          add_row(bars, iv.end, row_y(i, side));
        }
        auto* p = vtkPlotLine::SafeDownCast(line(chart, bars, c, 255, 0.62f * row_px));
        p->PolyLineOff();
        p->SetLegendVisibility(false);
      }
    }
    chart->SetShowLegend(false);
  }

  // Names of the gait phases along the top of a gait-cycle chart.
  void label_phases() {
    if (study->subjects.empty()) return;
    for (const GaitPhase& p : gait_phases(study->subjects[0].metrics.stance_pct)) {
      vtkNew<vtkTextActor> a;
      a->SetInput(p.abbreviation);
      a->GetTextProperty()->SetFontSize(std::max(8, font() - 3));
      a->GetTextProperty()->SetColor(0.35, 0.38, 0.45);
      a->GetTextProperty()->SetJustificationToCentered();
      a->GetTextProperty()->SetVerticalJustificationToTop();
      a->GetPositionCoordinate()->SetCoordinateSystemToViewport();
      a->SetPosition(to_px(0.5 * (p.begin_pct + p.end_pct)), py1 - 2);
      canvas_renderer->AddActor2D(a);
    }
  }

  // The phases of the first subject's right strides over its top row, where there is room for the names.
  void label_diagram_phases() {
    if (study->subjects.empty()) return;
    const SubjectResult& s = study->subjects[0];
    const auto phases = gait_phases(s.metrics.stance_pct);
    const int fs = std::max(8, font() * 2 / 3);
    const double top_row = static_cast<double>(2 * study->subjects.size()) - 1;
    std::vector<double> strikes;
    for (const GaitEventRecord& e : s.trial.events)
      if (e.heel_strike && e.side == Side::Right) strikes.push_back(e.time);
    for (std::size_t k = 0; k + 1 < strikes.size(); ++k) {
      const double t0 = strikes[k], T = strikes[k + 1] - strikes[k];
      for (const GaitPhase& p : phases) {
        const double a = to_px(t0 + p.begin_pct / 100 * T), b = to_px(t0 + p.end_pct / 100 * T);
        const double need = 0.5 * fs * static_cast<double>(std::strlen(p.abbreviation)) + 2;
        if (b - a < need || a < px0 || b > px1) continue;
        vtkNew<vtkTextActor> text;
        text->SetInput(p.abbreviation);
        text->GetTextProperty()->SetFontSize(fs);
        text->GetTextProperty()->SetColor(0.3, 0.32, 0.38);
        text->GetTextProperty()->SetJustificationToCentered();
        text->GetTextProperty()->SetVerticalJustificationToBottom();
        text->GetPositionCoordinate()->SetCoordinateSystemToViewport();
        text->SetPosition(0.5 * (a + b), to_py(top_row + 0.33));
        canvas_renderer->AddActor2D(text);
      }
    }
  }

  // The A-versus-B table: one column per subject, then B - A and its percentage for two subjects.
  void draw_metrics() {
    const auto& subjects = study->subjects;
    std::vector<const MetricInfo*> rows;
    for (const MetricInfo& m : metric_table())
      if (m.show & MetricInfo::kPanel) rows.push_back(&m);
    const int nrows = static_cast<int>(rows.size()) + 2;
    const int fs = std::min(font(), static_cast<int>(0.62 * height / nrows));
    const bool two = subjects.size() == 2;
    const std::size_t ncols = 1 + subjects.size() + (two ? 2 : 0);
    std::vector<std::string> cols(ncols);
    cols[0] = std::string(title(kind)) + "\n";
    for (std::size_t i = 0; i < subjects.size(); ++i) {
      cols[1 + i] = short_label(subjects[i].subject.subject.label, 12) + "\n";
    }
    if (two) {
      cols[3] = "B - A\n";
      cols[4] = "%\n";
    }
    for (const MetricInfo* r : rows) {
      cols[0] += std::string("\n") + r->label + " (" + r->unit + ")";
      for (std::size_t i = 0; i < subjects.size(); ++i) cols[1 + i] += "\n" + format_metric(*r, subjects[i].metrics.*r->field);
      if (two) {
        const double a = subjects[0].metrics.*r->field, b = subjects[1].metrics.*r->field;
        cols[3] += "\n" + format_metric(*r, b - a, true);
        const double pct = relative_change_pct(r->unit, a, b);
        cols[4] += "\n" + (std::isnan(pct) ? std::string("-") : format_number("%+.0f %%", pct));
      }
    }
    // Column positions: the names take the first 40 %, the numbers share the rest, right-aligned.
    for (std::size_t c = 0; c < ncols; ++c) {
      vtkNew<vtkTextActor> a;
      a->SetInput(cols[c].c_str());
      vtkTextProperty* tp = a->GetTextProperty();
      tp->SetFontSize(fs);
      tp->SetColor(0.12, 0.12, 0.15);
      tp->SetVerticalJustificationToTop();
      tp->SetLineSpacing(1.15);
      if (c >= 1 && c <= subjects.size()) {
        const Colour sc = style.subjects[(c - 1) % style.subjects.size()];
        tp->SetColor(0.75 * sc.r / 255.0, 0.75 * sc.g / 255.0, 0.75 * sc.b / 255.0);
      }
      a->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
      if (c == 0) {
        tp->SetJustificationToLeft();
        a->SetPosition(0.03, 0.95);
      } else {
        tp->SetJustificationToRight();
        a->SetPosition(0.40 + 0.58 * static_cast<double>(c) / static_cast<double>(ncols - 1), 0.95);
      }
      canvas_renderer->AddActor2D(a);
    }
  }
};

ChartView::ChartView(vtkRenderWindow* window, Rect area, ChartKind kind, const Style& style)
    : impl_(std::make_unique<Impl>(window, area, kind, style)) {}
ChartView::~ChartView() = default;

void ChartView::set_study(const StudyResult& study) {
  impl_->study = &study;
  impl_->dirty = true;
}
void ChartView::set_style(const Style& style) {
  impl_->style = style;
  impl_->dirty = true;
}
ChartKind ChartView::kind() const { return impl_->kind; }
void ChartView::update(double t) { impl_->update(t); }
int ChartView::redraws() const { return impl_->redraws; }
Rect ChartView::area() const { return impl_->area; }
const std::vector<CursorMark>& ChartView::cursors() const { return impl_->marks; }
void ChartView::set_painted_by_host(bool host) {
  if (host == impl_->host) return;
  impl_->host = host;
  if (host) impl_->window->RemoveRenderer(impl_->overlay); else impl_->window->AddRenderer(impl_->overlay);
  impl_->dirty = true;  // the picture or the texture, at the next update
}
const std::vector<std::uint8_t>& ChartView::picture() const { return impl_->picture; }
int ChartView::picture_width() const { return impl_->picture.empty() ? 0 : impl_->width; }
int ChartView::picture_height() const { return impl_->picture.empty() ? 0 : impl_->height; }
double ChartView::time() const { return impl_->last_t; }

std::optional<double> ChartView::time_at(int x, int y, double now) const {
  const Impl& m = *impl_;
  if (!m.study || m.width == 0 || m.study->subjects.empty()) return std::nullopt;
  const int* ws = m.window->GetSize();
  const double px = x - m.area.x0 * ws[0], py = y - m.area.y0 * ws[1];
  if (px < m.px0 || px > m.px1 || py < m.py0 - 4 || py > m.py1 + 4) return std::nullopt;
  const double v = m.xmin + (px - m.px0) / (m.px1 - m.px0) * (m.xmax - m.xmin);
  if (m.time_chart()) return std::clamp(v, 0.0, study_duration(*m.study));
  if (!over_gait_cycle(m.kind)) return std::nullopt;
  // A gait-cycle chart: that percentage of the first subject's current cycle.
  const Trial& tr = m.study->subjects[0].trial;
  if (tr.frames() < 2) return std::nullopt;
  std::size_t f = frame_at(tr, now), a = f, b = f;
  while (a > 0 && tr.phase[a - 1] <= tr.phase[a]) --a;
  while (b + 1 < tr.frames() && tr.phase[b + 1] >= tr.phase[b]) ++b;
  const double t0 = tr.time[a];
  // The cycle runs from phase 0 (before t0 by phase[a] / rate) to phase 1; the rate from the frames.
  const double rate = (b > a) ? (tr.phase[b] - tr.phase[a]) / (tr.time[b] - tr.time[a]) : 1.0;
  const double start = t0 - tr.phase[a] / rate;
  return std::clamp(start + v / 100.0 / rate, 0.0, study_duration(*m.study));
}

}  // namespace agewalk
