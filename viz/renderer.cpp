#include "viz/renderer.h"

#include "engine/atomic_file.h"
#include "engine/cpu_state.h"
#include "viz/fonts.h"
#include "viz/pixels.h"
#include "viz/x_display.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <cstring>

namespace agewalk {

RenderOptions render_options(const Session& session) {
  RenderOptions o;
  o.width = session.video.width;
  o.height = session.video.height;
  o.layout = parse_layout(session.video.layout);
  o.camera = parse_camera(session.video.camera);
  o.style.body = parse_body_look(session.video.body);
  o.style.forces = session.video.forces;
  o.charts = parse_charts(session.charts);
  return o;
}

struct Renderer::Impl {
  const StudyResult& study;
  RenderOptions options;
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderer> title_view;
  vtkNew<vtkTextActor> title;
  std::unique_ptr<SceneView> scene;
  std::vector<std::unique_ptr<ChartView>> charts;
  std::vector<unsigned char> bgr, rgb;
  // Reads the frame just rendered; made once, and told not to render the window again.
  vtkNew<vtkWindowToImageFilter> grabber;

  Impl(const StudyResult& s, const RenderOptions& o) : study(s), options(o) {
    window->SetDisplayId(x_display());
    window->SetOffScreenRendering(1);
    window->SwapBuffersOff();  // read back, never shown: no copy to the hidden X window
    window->SetSize(o.width, o.height);
    window->SetMultiSamples(o.multisampling ? 4 : 0);
    if (options.style.font_px <= 0)
      options.style.font_px = std::max(10, o.height / 60);
    const double title_h = o.title ? 0.08 : 0.0;
    if (o.title) {
      title_view->SetViewport(0, 1 - title_h, 1, 1);
      title_view->SetBackground(0.16, 0.18, 0.22);
      title->SetInput(study.title.c_str());
      use_font_for(title->GetTextProperty(), study.title);
      // As large as a thirty-second of the height, and small enough that a long title fits across (a
      // character is about 0.55 of the font size wide; wider in CJK).
      double ems = 0;  // the title's width in font sizes: about 0.55 a character, 1 for a CJK or emoji one
      for (unsigned char ch : study.title)
        if ((ch & 0xC0) != 0x80) ems += ch >= 0xE3 ? 1.0 : 0.55;
      const int fitting = static_cast<int>(0.94 * o.width / std::max(ems, 1.0));
      title->GetTextProperty()->SetFontSize(std::max(8, std::min(std::max(12, o.height / 32), fitting)));
      title->GetTextProperty()->SetColor(1, 1, 1);
      title->GetTextProperty()->SetJustificationToCentered();
      title->GetTextProperty()->SetVerticalJustificationToCentered();
      title->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
      title->SetPosition(0.5, 0.5);
      title_view->AddActor2D(title);
      window->AddRenderer(title_view);
    }
    // Charts along the bottom (the whole area without a scene), in one row, or two for more than four.
    const std::size_t n = o.charts.size();
    const double top = 1 - title_h;
    const double chart_h = n == 0 ? 0.0 : (o.scene ? (n > 4 ? 0.5 : 0.34) : top);
    const std::size_t rows = n > 4 ? 2 : 1, per_row = (n + rows - 1) / std::max<std::size_t>(rows, 1);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t r = i / per_row, c = i % per_row;
      const std::size_t in_row = std::min(per_row, n - r * per_row);
      Rect a{static_cast<double>(c) / static_cast<double>(in_row), chart_h * (1 - static_cast<double>(r + 1) / static_cast<double>(rows)),
             static_cast<double>(c + 1) / static_cast<double>(in_row), chart_h * (1 - static_cast<double>(r) / static_cast<double>(rows))};
      charts.push_back(std::make_unique<ChartView>(window, a, o.charts[i], options.style));
      charts.back()->set_study(study);
    }
    if (o.scene) {
      scene = std::make_unique<SceneView>(window, Rect{0, chart_h, 1, top}, options.style);
      scene->set_layout(o.layout);
      scene->set_camera(o.camera);
      scene->set_study(study);
    }
    grabber->SetInput(window);
    grabber->SetInputBufferTypeToRGB();
    grabber->ReadFrontBufferOff();
    grabber->ShouldRerenderOff();
  }
};

Renderer::Renderer(const StudyResult& study, const RenderOptions& options)
    : impl_(std::make_unique<Impl>(study, options)) {}
Renderer::~Renderer() = default;

int Renderer::width() const { return impl_->options.width; }
int Renderer::height() const { return impl_->options.height; }

void Renderer::draw(double t) {
  if (impl_->scene) impl_->scene->update(t);
  for (auto& c : impl_->charts) c->update(t);
  impl_->window->Render();
  clear_upper_vector_state();
}

const std::vector<unsigned char>& Renderer::grab_rgb() {
  vtkWindowToImageFilter* grab = impl_->grabber;
  grab->Modified();
  grab->Update();
  clear_upper_vector_state();
  vtkImageData* img = grab->GetOutput();
  int dims[3];
  img->GetDimensions(dims);
  const auto* src = static_cast<const unsigned char*>(img->GetScalarPointer());
  impl_->rgb.assign(src, src + static_cast<std::size_t>(dims[0]) * static_cast<std::size_t>(dims[1]) * 3);
  return impl_->rgb;
}

const std::vector<unsigned char>& Renderer::grab_bgr() {
  rgb_to_bgr(grab_rgb(), impl_->options.width, impl_->options.height, impl_->bgr);
  return impl_->bgr;
}

void rgb_to_bgr(const std::vector<unsigned char>& rgb, int w, int h, std::vector<unsigned char>& out) {
  out.resize(rgb.size());
  if (rgb.size() != static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3) return;
  vtk_pixels_to_bgr(rgb.data(), 3, w, h, 3, out.data());
}

void Renderer::save_png(const std::string& path) {
  vtkWindowToImageFilter* grab = impl_->grabber;
  grab->Modified();
  grab->Update();
  vtkNew<vtkPNGWriter> png;
  png->SetInputConnection(grab->GetOutputPort());
  png->WriteToMemoryOn();
  png->Write();
  vtkUnsignedCharArray* bytes = png->GetResult();
  write_file_atomic(path, std::string_view(reinterpret_cast<const char*>(bytes->GetPointer(0)),
                                           static_cast<std::size_t>(bytes->GetNumberOfTuples())));
}

}  // namespace agewalk
