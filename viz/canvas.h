// An offscreen VTK window whose pictures a toolkit paints (the desktop app's panels): the views draw into
// window(), render() reads the picture back. Under software OpenGL this is several times cheaper than
// OpenGL widgets, which a toolkit composes with the rest of the window on every frame.
// No VTK in this header (the window is only named).
#pragma once

#include <cstdint>
#include <memory>
#include <string>

class vtkRenderWindow;

namespace agewalk {

class Canvas {
 public:
  Canvas(int width, int height);
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  vtkRenderWindow* window() const;
  void resize(int width, int height);  // in pixels, at least 1 x 1
  int width() const;
  int height() const;
  // Renders the window and returns its picture: width() * height() pixels, top row first, each 4 bytes
  // B, G, R, A in memory (Qt's QImage::Format_RGB32 on little-endian machines). Valid until the next
  // render() or resize().
  const std::uint8_t* render();
  int renders() const;  // how many pictures have been rendered

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The OpenGL renderer that VTK's windows get on this display ("llvmpipe (LLVM 15.0.6, 256 bits)"), and
// whether it rasterises in software (llvmpipe, softpipe, swrast).
std::string opengl_renderer();
bool software_opengl(const std::string& renderer);

}  // namespace agewalk
