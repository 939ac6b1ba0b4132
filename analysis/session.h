// A session (*.agewalk.json): what to compare, and how to show it. Loading validates every key and
// refuses the whole file on the first error, so a bad file never replaces a good session.
#pragma once

#include "engine/subject.h"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace agewalk {

// What a session may name: the views' layouts, camera presets and charts (viz draws them).
inline constexpr std::array<const char*, 4> kLayoutNames = {"side-by-side", "stacked", "lanes", "ghost"};
inline constexpr std::array<const char*, 5> kCameraNames = {"side", "front", "top", "three-quarter", "follow"};
inline constexpr std::array<const char*, 12> kChartNames = {
    "hip", "knee", "ankle", "pelvis-tilt", "pelvis-obliquity", "pelvis-rotation", "shoulder", "elbow",
    "gait-diagram", "com", "com-top", "metrics"};

struct VideoSettings {
  int width = 1920, height = 1080;
  double fps = 30;
  std::string layout = "side-by-side";  // one of kLayoutNames
  double playback_speed = 1.0;          // 0.5 = slow motion
  std::string camera = "side";          // one of kCameraNames
};

struct Session {
  static constexpr const char* kFormat = "agewalk-session/1";
  std::string title = "AgeWalk session";
  std::string pattern = "normative";
  std::string speed_law = "bohannon-andrews-2011";
  double duration = 12;                  // s
  std::optional<double> match_speed;     // m/s: walk every subject at this speed (speed-matched mode)
  std::uint32_t seed = 1;
  std::vector<Subject> subjects;
  VideoSettings video;
  std::vector<std::string> charts = {"knee", "hip", "gait-diagram", "com"};
  std::string folder;                    // of the session file, for relative gait-file paths

  static Session from_json_text(std::string_view text, const std::string& file);
  static Session load(const std::string& path);
  std::string to_json_text() const;
  void save(const std::string& path) const;  // atomic
};

// Parses the value of a subject's "speed": "preferred", a number in m/s, or "ramp:FROM:TO:SECONDS".
SpeedSpec parse_speed_spec(const std::string& text, const std::string& file, const std::string& key);

}  // namespace agewalk
