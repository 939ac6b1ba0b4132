// A Qt widget that shows viz views (the 3D scene or charts) in its VTK window, and turns clicks and drags
// on a chart into scrubbing of the one clock.
#pragma once

#include "viz/views.h"

#include <QVTKOpenGLNativeWidget.h>

#include <memory>
#include <vector>

namespace agewalk {

class VtkPanel : public QVTKOpenGLNativeWidget {
  Q_OBJECT
 public:
  explicit VtkPanel(QWidget* parent = nullptr);
  ~VtkPanel() override;
  SceneView* add_scene(const Style& style);
  ChartView* add_chart(ChartKind kind, Rect area, const Style& style);
  void set_study(const StudyResult& study);
  void set_style(const Style& style);
  // Moves every view to time t and renders.
  void show_time(double t);
  SceneView* scene() const { return scene_.get(); }
  std::vector<ChartView*> charts() const;
  int frames_rendered() const { return frames_; }

 signals:
  void scrubbed(double t);

 protected:
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;

 private:
  bool scrub(QMouseEvent* e);
  std::unique_ptr<SceneView> scene_;
  std::vector<std::unique_ptr<ChartView>> charts_;
  double t_ = 0;
  int frames_ = 0;
};

}  // namespace agewalk
