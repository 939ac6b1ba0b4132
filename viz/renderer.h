// Offscreen rendering of a session: each subject's walker in its own viewport (side by side), with the
// ground grid, footprints and the centre-of-mass trail, and a title bar; frames grabbed for video or PNG.
// No VTK in this header: the pipeline lives in renderer.cpp.
#pragma once

#include "analysis/study.h"

#include <memory>
#include <string>
#include <vector>

namespace agewalk {

struct RenderOptions {
  int width = 1280, height = 720;
  bool multisampling = false;  // off for video: four times faster in software rendering
  bool charts = true;          // hip, knee and ankle curves along the bottom, with cursors
};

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
  // Writes the last drawn frame as PNG (temporary file, then rename).
  void save_png(const std::string& path);
  int width() const;
  int height() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The time line of a study: the longest trial.
double study_duration(const StudyResult& study);

}  // namespace agewalk
