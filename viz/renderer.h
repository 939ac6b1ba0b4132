// Offscreen rendering of a session: the 3D views, a row of charts along the bottom and a title bar in one
// frame, grabbed for video or PNG. No VTK in this header: the pipeline lives in renderer.cpp.
#pragma once

#include "viz/views.h"

#include <memory>
#include <string>
#include <vector>

namespace agewalk {

struct RenderOptions {
  int width = 1280, height = 720;
  bool multisampling = false;  // off for video: four times faster in software rendering
  bool title = true;           // the title bar with the session's title
  bool scene = true;           // the 3D views
  Layout layout = Layout::SideBySide;
  Camera camera = Camera::Side;
  std::vector<ChartKind> charts = {ChartKind::Knee, ChartKind::Hip, ChartKind::GaitDiagram, ChartKind::ComVertical};
  Style style;
};

// Bottom-up RGB (grab_rgb) to top-down BGR (grab_bgr), in place of out.
void rgb_to_bgr(const std::vector<unsigned char>& rgb, int width, int height, std::vector<unsigned char>& out);

// Reads a session's video settings and charts into render options (throws std::invalid_argument on
// names viz does not know).
RenderOptions render_options(const Session& session);

class Renderer {
 public:
  // The study's trials must have been recorded over the same time line (one clock).
  Renderer(const StudyResult& study, const RenderOptions& options);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Draws every view at time t (s on the study's clock).
  void draw(double t);
  // The last drawn frame, top row first, 3 bytes per pixel in BGR order (OpenCV's).
  const std::vector<unsigned char>& grab_bgr();
  // The last drawn frame as the window holds it: bottom row first, RGB (to convert on another thread:
  // rgb_to_bgr below).
  const std::vector<unsigned char>& grab_rgb();
  // Writes the last drawn frame as PNG (temporary file, then rename).
  void save_png(const std::string& path);
  int width() const;
  int height() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace agewalk
