// A crowd for animators (`agewalk-cli render --crowd N [--scene corridor|plaza]`): the people of
// analysis/crowd.h, drawn as one mesh of lines for every skeleton and instanced spheres for the heads (not an
// actor per walker), coloured by age, on the corridor's floor or the plaza's with its fountain. No VTK in this
// header.
#pragma once

#include "analysis/crowd.h"
#include "viz/video.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace agewalk {

struct CrowdOptions {
  int walkers = 200;
  double duration = 10;  // s walked (the video's length)
  std::uint32_t seed = 1;
  int width = 1280, height = 720;
  int threads = 0;  // for walking the trials; 0: one per core
  CrowdScene scene = CrowdScene::Corridor;
};

class CrowdRenderer : public FrameSource {
 public:
  // Walks every person's trial first (about 2.5 ms each); throws std::invalid_argument for options outside
  // their ranges (1-5000 walkers, 0.5-600 s).
  explicit CrowdRenderer(const CrowdOptions& options);
  ~CrowdRenderer() override;
  CrowdRenderer(const CrowdRenderer&) = delete;
  CrowdRenderer& operator=(const CrowdRenderer&) = delete;

  int width() const override;
  int height() const override;
  void draw(double t) override;
  const std::vector<unsigned char>& grab_rgb() override;
  void save_png(const std::string& path);  // the last drawn frame (temporary file, then rename)
  double walk_seconds() const;             // what walking the trials took

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace agewalk
