// The views of a study, each drawn into a region of any VTK render window: an offscreen window for
// videos, snapshots and tests, or a desktop widget's window. They all follow one clock: update(t) moves
// the walkers and the cursors; set_study() is the only call that rebuilds data.
// No VTK in this header (the window is only named); the pipelines live in scene_view.cpp and chart_view.cpp.
#pragma once

#include "analysis/study.h"

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

class vtkRenderWindow;

namespace agewalk {

// Where a view sits in its window, as fractions of the window (x to the right, y up, as VTK's viewports).
struct Rect {
  double x0 = 0, y0 = 0, x1 = 1, y1 = 1;
};

// How the subjects share the 3D area: one viewport each (side by side or stacked), one scene with parallel
// lanes, or one lane with the other subjects superimposed, translucent, on the first (ghost).
enum class Layout { SideBySide, Stacked, Lanes, Ghost };
// Camera presets. All of them travel with the walkers along the walkway (a camera on a dolly, smoothed);
// follow rides behind and above the first walker, looking the way it walks.
enum class Camera { Side, Front, Top, ThreeQuarter, Follow };
// How a walker is drawn: the stick skeleton (its joints are what the charts measure), a solid body, or the
// body translucent over the skeleton.
enum class BodyLook { Skeleton, Solid, Both };
#define AGEWALK_CHART_ENUM(name, session_name) name,
enum class ChartKind { AGEWALK_CHART_KINDS(AGEWALK_CHART_ENUM) };  // analysis/session.h lists them
#undef AGEWALK_CHART_ENUM

// The names used by sessions and the command line (analysis/session.h lists the same ones).
Layout parse_layout(const std::string& name);  // throws std::invalid_argument naming the allowed values
Camera parse_camera(const std::string& name);
BodyLook parse_body_look(const std::string& name);  // "skeleton", "solid" or "both"; throws naming them
ChartKind parse_chart(const std::string& name);
std::vector<ChartKind> parse_charts(const std::vector<std::string>& names);
const char* name(Layout l);
const char* name(Camera c);
const char* name(BodyLook b);
const char* name(ChartKind k);
// A readable title with units, e.g. "Knee flexion (deg)".
const char* title(ChartKind k);
bool over_gait_cycle(ChartKind k);

struct Colour {
  unsigned char r, g, b;
};
constexpr double kForceMetresPerBw = 0.5;  // a force arrow's length per body weight in the 3D views
struct Style {
  Colour right{46, 160, 67}, left{214, 60, 50};  // skeleton sides (Vicon convention)
  std::array<Colour, 4> subjects{{{31, 90, 180}, {230, 120, 20}, {120, 60, 160}, {20, 140, 140}}};  // in charts
  int font_px = 0;            // base font size of labels and charts; 0: from the window height
  bool phases = false;        // gait phases (LR, MSt, ...) behind the gait-cycle charts and the gait diagram
  BodyLook body = BodyLook::Skeleton;  // how the walkers are drawn in the 3D views
  // Each foot's ground reaction force (estimated from the motion) as an arrow from its centre of pressure,
  // kForceMetresPerBw long per body weight, with the vectors of the stance so far drawn thin behind it
  // along the floor (Pedotti's "butterfly", seen from the side).
  bool forces = false;
  double ghost_opacity = 0.45;
};

class SceneView {
 public:
  SceneView(vtkRenderWindow* window, Rect area, const Style& style);
  ~SceneView();
  SceneView(const SceneView&) = delete;
  SceneView& operator=(const SceneView&) = delete;

  // Rebuilds the walkers for a study (its trials on one time line). The study must outlive the view or
  // the next set_study().
  void set_study(const StudyResult& study);
  void set_layout(Layout layout);
  void set_camera(Camera camera);
  // Skeleton, solid body or both: the walkers are built again.
  void set_body_look(BodyLook look);
  BodyLook body_look() const;
  Layout layout() const;
  Camera camera() const;
  // The viewer's turn on top of the preset, kept while the walkers move: orbit about the focal point
  // (degrees; elevation held within +/-80 of the preset), zoom (> 1 closer), and back to the preset
  // (set_camera also goes back).
  void orbit(double azimuth_deg, double elevation_deg);
  void zoom(double factor);
  void reset_view();
  // Poses every walker at time t (s) and moves the cameras. Does not render.
  void update(double t);
  double time() const;  // of the last update
  // The label drawn over a subject's walker at the last update (empty without one).
  std::string label(std::size_t subject) const;
  // In the lanes layout each walker carries its name over its head: where (world, m) at the last update, and
  // whether it has one.
  bool tag_position(std::size_t subject, double world[3]) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// A cursor as a host draws it over a chart's picture: a vertical line from (x0, y0) to (x1, y1) or a square
// dot of side `size` centred on (x0, y0); window pixels, origin bottom left.
struct CursorMark {
  enum Kind { Line, Dot } kind = Line;
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  double size = 2;  // line width or dot side, pixels
  Colour colour{0, 0, 0};
};

class ChartView {
 public:
  // The chart is drawn once into an image (data, axes, legend), shown as the background of its region;
  // update() only moves the cursors over it. The image is redrawn when the data, the size or the page
  // of a time chart change.
  ChartView(vtkRenderWindow* window, Rect area, ChartKind kind, const Style& style);
  ~ChartView();
  ChartView(const ChartView&) = delete;
  ChartView& operator=(const ChartView&) = delete;

  void set_study(const StudyResult& study);
  Rect area() const;
  void set_style(const Style& style);
  ChartKind kind() const;
  // Moves the cursors to time t (s). Does not render the window.
  void update(double t);
  // Scrubbing: the time on the clock that a click at window pixel (x, y) (origin bottom left) points to,
  // near the current time now; nothing when the click is outside the plot area.
  std::optional<double> time_at(int x, int y, double now) const;
  // How many times the chart image has been drawn (to check that playback does not redraw it).
  int redraws() const;
  // The cursors of the last update().
  const std::vector<CursorMark>& cursors() const;
  // Painted by the host: the view no longer draws into its window (which still gives its size); the host
  // paints picture() at the view's area and the cursors over it. The desktop app does so: playback then
  // renders nothing for the charts, and an edit renders each chart once.
  void set_painted_by_host(bool host);
  // The chart's picture (with painted_by_host): top row first, 4 bytes per pixel B, G, R, A in memory (as
  // viz Canvas); empty before the first update() with data.
  const std::vector<std::uint8_t>& picture() const;
  int picture_width() const;
  int picture_height() const;
  // The time of the last update (s), where the cursors stand.
  double time() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace agewalk
