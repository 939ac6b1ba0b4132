// A session (*.agewalk.json): what to compare, and how to show it. Loading validates every key and
// refuses the whole file on the first error, so a bad file never replaces a good session.
#pragma once

#include "engine/pattern.h"
#include "engine/subject.h"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace agewalk {

// What a session may name: the views' layouts, camera presets and charts (viz draws them).
inline constexpr std::array<const char*, 4> kLayoutNames = {"side-by-side", "stacked", "lanes", "ghost"};
inline constexpr std::array<const char*, 5> kCameraNames = {"side", "front", "top", "three-quarter", "follow"};
// How the walkers are drawn: the stick skeleton, a solid body, or the body translucent over the skeleton.
inline constexpr std::array<const char*, 3> kBodyLookNames = {"skeleton", "solid", "both"};
// The chart kinds, in order: X(name in code, name in sessions and on the command line). Adding a kind is a
// line here and its file under viz/charts/ (which defines k<Name>Chart, how it is drawn).
#define AGEWALK_CHART_KINDS(X)                                                                   \
  X(Hip, "hip") X(Knee, "knee") X(Ankle, "ankle") /* over the gait cycle */                      \
  X(PelvisTilt, "pelvis-tilt") X(PelvisObliquity, "pelvis-obliquity")                            \
  X(PelvisRotation, "pelvis-rotation") X(Shoulder, "shoulder") X(Elbow, "elbow")                 \
  X(Grf, "grf") X(AnkleMoment, "ankle-moment") /* kinetics over the cycle, from the motion */     \
  X(AnklePower, "ankle-power") X(KneePower, "knee-power") X(HipPower, "hip-power")               \
  X(HipAbductorMoment, "hip-abductor-moment") /* frontal plane */                                \
  X(GaitDiagram, "gait-diagram") /* stance and swing bars over time, each foot of each subject */ \
  X(ComVertical, "com")          /* vertical centre of mass over time */                         \
  X(ComTop, "com-top")           /* lateral against forward centre of mass (the bow tie) */      \
  X(Metrics, "metrics")          /* the A-versus-B table */                                      \
  X(Lifespan, "lifespan")        /* each subject's speed over a simulated cohort's, by age */
#define AGEWALK_CHART_NAME(name, session_name) session_name,
inline constexpr std::array kChartNames = {AGEWALK_CHART_KINDS(AGEWALK_CHART_NAME)};
#undef AGEWALK_CHART_NAME

struct VideoSettings {
  int width = 1920, height = 1080;
  double fps = 30;
  std::string layout = "side-by-side";  // one of kLayoutNames
  double playback_speed = 1.0;          // 0.5 = slow motion
  std::string camera = "side";          // one of kCameraNames
  std::string body = "skeleton";        // one of kBodyLookNames
  bool forces = false;                  // the ground reaction force arrows in the 3D views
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

// That a pattern, speed law or gait (a built-in name or a file) loads; else a LoadError naming `source` (a
// session file or a command-line option) and `key`, saying what is wrong with it.
void check_pattern_name(const std::string& source, const std::string& key, const std::string& name);
void check_speed_law_name(const std::string& source, const std::string& key, const std::string& name);
void check_gait_name(const std::string& source, const std::string& key, const std::string& name);
// That a gait, personifying a pattern, keeps the hip, knee and ankle within what a body can do at each of its
// key speeds (the knee, say, never bent backwards beyond 10 deg); else a LoadError naming `source` and `key`
// with the angle, where in the cycle and the allowed range.
void check_gait_angles(const std::string& source, const std::string& key, const std::string& pattern,
                       const std::string& gait);
// The same for a loaded pattern and gait; `gait_name` and `pattern_name` are how the message names them.
void check_gait_angles(const std::string& source, const std::string& key, const Pattern& pattern,
                       const std::string& pattern_name, const Profile& gait, const std::string& gait_name);

// Each subject's "match" names a recorded subject (one with a "trial") of the same list; else LoadError naming
// the file and the subject's key.
void check_matches(const std::vector<Subject>& subjects, const std::string& file);

// Parses the value of a subject's "speed": "preferred", a number in m/s, or "ramp:FROM:TO:SECONDS".
SpeedSpec parse_speed_spec(const std::string& text, const std::string& file, const std::string& key);

// A path and step overrides written as on the command line and in the app: "X:Z/X:Z/..." (floor points, m) and
// "INDEX:SCALE/..."; empty text is no path, no overrides. Throw std::invalid_argument saying what is wrong and
// what is allowed; the _text functions write them back.
WalkPath parse_path_text(const std::string& text, double turn_radius = PathLimits::kTurnRadiusDefault);
std::vector<StepOverride> parse_steps_text(const std::string& text);
std::string path_text(const WalkPath& path);
std::string steps_text(const std::vector<StepOverride>& steps);

}  // namespace agewalk
