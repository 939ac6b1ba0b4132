// Charts (VTK charts) drawn once into an image on a small offscreen window of their own, then shown as the
// textured background of their region in the target window; the cursors are 2D lines and dots over it.
// Redrawing a chart with its text costs far more than a frame of the 3D scene in software rendering,
// and only the cursors move while the clock runs.
#include "viz/views.h"

#include "viz/chart_kind.h"
#include "engine/cpu_state.h"
#include "viz/pixels.h"
#include "viz/x_display.h"

#include <vtkActor2D.h>
#include <vtkAxis.h>
#include <vtkPropCollection.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkChartXY.h>
#include <vtkContextActor.h>
#include <vtkContextScene.h>
#include <vtkCoordinate.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty2D.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTexture.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <vector>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace agewalk {

namespace {
constexpr double kLineWidth = 2, kDotSize = 10;  // the cursors, pixels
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
  vtkNew<vtkUnsignedCharArray> pixels;  // the canvas read back for a host (RGB, bottom row first)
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

  Impl(vtkRenderWindow* w, Rect a, ChartKind k, const Style& s)
      : window(w), area(a), kind(k), style(s), spec(chart_kind_spec(k)) {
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
    canvas->SwapBuffersOff();  // read back, never shown: no copy to the hidden X window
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

  const ChartKindSpec& spec;
  bool time_chart() const { return spec.time_chart; }

  // The page of a time chart that shows time t.
  double page_for(double t) const {
    const double d = study ? study_duration(*study) : 0;
    if (d <= kChartPage) return 0;
    const double p = std::floor(std::max(0.0, t) / kChartPageStep) * kChartPageStep;
    return std::min(p, d - kChartPage);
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

  // What the kind draws with, as the view stands now.
  ChartCanvas canvas_of() const {
    ChartCanvas c{*study, style, kind};
    c.width = width;
    c.height = height;
    c.page = page;
    c.renderer = canvas_renderer;
    c.px0 = px0, c.px1 = px1, c.py0 = py0, c.py1 = py1;
    c.xmin = xmin, c.xmax = xmax, c.ymin = ymin, c.ymax = ymax;
    return c;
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
    struct Sink : CursorSink {
      const Impl& m;
      decltype(vline)& line;
      decltype(dot)& point;
      Sink(const Impl& impl, decltype(vline)& l, decltype(dot)& d) : m(impl), line(l), point(d) {}
      void line_at(double x, Colour c) override { line(m.to_px(x), c); }
      void dot_at(double x, double y, Colour c) override { point(m.to_px(x), m.to_py(y), c); }
    } sink(*this, vline, dot);
    if (spec.cursors) spec.cursors(canvas_of(), t, sink);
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
    // What the last drawing added goes; the context actor stays: removing it would release its device's
    // shaders, buffers and text textures (vtkViewport::RemoveViewProp), which every redraw then rebuilt.
    {
      std::vector<vtkProp*> drop;
      vtkPropCollection* props = canvas_renderer->GetViewProps();
      props->InitTraversal();
      while (vtkProp* prop = props->GetNextProp())
        if (prop != canvas_actor.Get()) drop.push_back(prop);
      for (vtkProp* prop : drop) canvas_renderer->RemoveViewProp(prop);
    }
    ChartCanvas c = canvas_of();
    if (!spec.fill) {
      if (spec.after_layout) spec.after_layout(c);
      canvas->Render();
    } else {
      if (!canvas_actor) {
        canvas_actor = vtkSmartPointer<vtkContextActor>::New();
        canvas_scene = vtkSmartPointer<vtkContextScene>::New();
        canvas_actor->SetScene(canvas_scene);
        canvas_scene->SetRenderer(canvas_renderer);
      }
      if (!canvas_renderer->HasViewProp(canvas_actor)) canvas_renderer->AddActor(canvas_actor);
      canvas_scene->ClearItems();
      vtkNew<vtkChartXY> chart;
      canvas_scene->AddItem(chart);
      spec.fill(chart, c);
      canvas->Render();  // lays the axes out and draws
      clear_upper_vector_state();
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
      ChartCanvas laid_out = canvas_of();  // with the axes just laid out
      if (spec.after_layout && spec.after_layout(laid_out)) canvas->Render();
    }
    if (host) {  // read straight into the picture's buffer: no image pipeline to run
      canvas->GetPixelData(0, 0, width - 1, height - 1, 0, pixels, 0);
      clear_upper_vector_state();
      picture.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
      vtk_pixels_to_bgr(pixels->GetPointer(0), 3, width, height, 4, picture.data());
      return;
    }
    grabber->Modified();
    grabber->Update();
    clear_upper_vector_state();
    vtkNew<vtkImageData> image;
    image->DeepCopy(grabber->GetOutput());
    texture->SetInputData(image);
    texture->Modified();
    overlay->TexturedBackgroundOn();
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
  if (!m.spec.over_gait_cycle) return std::nullopt;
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
