#include "viz/canvas.h"

#include "engine/cpu_state.h"
#include "viz/pixels.h"
#include "viz/x_display.h"

#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <vector>

namespace agewalk {

struct Canvas::Impl {
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkUnsignedCharArray> rgba;  // as read: bottom row first
  std::vector<std::uint8_t> bgra;     // as shown: top row first
  int renders = 0;
};

Canvas::Canvas(int width, int height) : impl_(std::make_unique<Impl>()) {
  vtkRenderWindow* w = impl_->window;
  w->SetDisplayId(x_display());
  w->SetOffScreenRendering(1);
  w->SwapBuffersOff();  // read back, never shown: no copy to the hidden X window (a round trip to the X server)
  w->SetMultiSamples(0);
  resize(width, height);
}

Canvas::~Canvas() = default;

vtkRenderWindow* Canvas::window() const { return impl_->window; }

void Canvas::resize(int width, int height) { impl_->window->SetSize(std::max(1, width), std::max(1, height)); }

int Canvas::width() const { return impl_->window->GetSize()[0]; }
int Canvas::height() const { return impl_->window->GetSize()[1]; }

const std::uint8_t* Canvas::render() {
  vtkRenderWindow* w = impl_->window;
  w->Render();
  const int width = Canvas::width(), height = Canvas::height();
  w->GetRGBACharPixelData(0, 0, width - 1, height - 1, 0, impl_->rgba);
  impl_->bgra.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  vtk_pixels_to_bgr(impl_->rgba->GetPointer(0), 4, width, height, 4, impl_->bgra.data());
  ++impl_->renders;
  clear_upper_vector_state();
  return impl_->bgra.data();
}

int Canvas::renders() const { return impl_->renders; }

std::string opengl_renderer() {
  Canvas probe(8, 8);
  vtkNew<vtkRenderer> r;
  probe.window()->AddRenderer(r);
  probe.window()->Render();
  // "OpenGL vendor string: ...\nOpenGL renderer string: llvmpipe (...)\n..."
  const std::string report = probe.window()->ReportCapabilities() ? probe.window()->ReportCapabilities() : "";
  const std::string key = "OpenGL renderer string:";
  const auto at = report.find(key);
  if (at == std::string::npos) return "";
  auto begin = report.find_first_not_of(' ', at + key.size());
  const auto end = report.find('\n', at);
  if (begin == std::string::npos || begin > end) begin = end;
  return report.substr(begin, end - begin);
}

bool software_opengl(const std::string& renderer) {
  for (const char* name : {"llvmpipe", "softpipe", "swrast"})
    if (renderer.find(name) != std::string::npos) return true;
  return false;
}

}  // namespace agewalk
