// A Qt widget that shows viz views (the 3D scene or charts); clicks and drags on a chart scrub the one
// clock, on the 3D view they turn the camera. Two ways to get the views on screen:
// - pictures: the views draw into an offscreen VTK window (viz Canvas) and the widget paints its picture.
//   Under software OpenGL (llvmpipe, no GPU) this is what makes 60 frames/s: every OpenGL widget in a
//   window makes Qt compose the whole window through OpenGL for each frame, several times the cost of
//   drawing the views.
// - OpenGL widgets: the views draw into a QVTKOpenGLNativeWidget inside the panel (with a GPU).
#pragma once

#include "viz/views.h"

#include <QImage>
#include <QWidget>

#include <memory>
#include <string>
#include <vector>

class QVTKOpenGLNativeWidget;
class vtkRenderWindow;

namespace agewalk {

class Canvas;

class VtkPanel : public QWidget {
  Q_OBJECT
 public:
  enum class Backend { Pictures, OpenGLWidgets };
  // For panels made from now on; chosen once at start-up (main: --views).
  static void set_backend(Backend b);
  static Backend backend();
  // Sets the application's default OpenGL surface format to the one VTK's widgets need; call it before the
  // QApplication is made (main and the tests do), so that no other file needs a VTK header.
  static void prepare_surface_format();

  explicit VtkPanel(QWidget* parent = nullptr);
  ~VtkPanel() override;
  SceneView* add_scene(const Style& style);
  ChartView* add_chart(ChartKind kind, Rect area, const Style& style);
  void set_study(const StudyResult& study);
  void set_style(const Style& style);
  // Moves every view to time t; the panel draws them at its next paint (once however many moves came
  // before it).
  void show_time(double t);
  SceneView* scene() const { return scene_.get(); }
  std::vector<ChartView*> charts() const;
  // Pictures drawn and shown.
  int frames_rendered() const { return frames_; }
  // Visible and not covered (a dock in a tab behind another is neither drawn nor kept up to date).
  bool on_screen() const;
  Backend panel_backend() const { return gl_ ? Backend::OpenGLWidgets : Backend::Pictures; }

 signals:
  void scrubbed(double t);
  void frameShown();

 protected:
  void paintEvent(QPaintEvent* e) override;
  void showEvent(QShowEvent* e) override;
  void resizeEvent(QResizeEvent* e) override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseDoubleClickEvent(QMouseEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;
  bool eventFilter(QObject* watched, QEvent* e) override;

 private:
  vtkRenderWindow* window() const;
  bool scrub(const QMouseEvent* e);
  // A click, drag, wheel or double click: on a chart it scrubs; on the 3D view a drag orbits the camera,
  // the wheel zooms and a double click goes back to the preset. True when it was used.
  bool pointer(QEvent* e);
  void fit_canvas();
  int chart_redraws() const;
  std::unique_ptr<Canvas> canvas_;        // pictures
  QVTKOpenGLNativeWidget* gl_ = nullptr;  // OpenGL widgets
  QImage picture_;
  QPoint last_pos_;
  bool stale_ = true;  // the picture no longer shows the views
  bool behind_ = false;  // out of sight when the clock last moved
  int redraws_shown_ = -1;  // the charts' image redraws when the picture was rendered
  std::unique_ptr<SceneView> scene_;
  std::vector<std::unique_ptr<ChartView>> charts_;
  double t_ = 0;
  int frames_ = 0;
};

// "pictures", "opengl", or "auto": pictures when VTK's OpenGL rasterises in software, OpenGL widgets
// otherwise.
VtkPanel::Backend choose_backend(const std::string& mode);

}  // namespace agewalk
