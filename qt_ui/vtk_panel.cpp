#include "qt_ui/vtk_panel.h"

#include <QMouseEvent>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>

namespace agewalk {

VtkPanel::VtkPanel(QWidget* parent) : QVTKOpenGLNativeWidget(parent) {
  vtkNew<vtkGenericOpenGLRenderWindow> w;
  w->SetMultiSamples(0);
  setRenderWindow(w);
  setMinimumSize(160, 120);
}

VtkPanel::~VtkPanel() {
  charts_.clear();
  scene_.reset();
}

SceneView* VtkPanel::add_scene(const Style& style) {
  scene_ = std::make_unique<SceneView>(renderWindow(), Rect{}, style);
  return scene_.get();
}

ChartView* VtkPanel::add_chart(ChartKind kind, Rect area, const Style& style) {
  charts_.push_back(std::make_unique<ChartView>(renderWindow(), area, kind, style));
  return charts_.back().get();
}

void VtkPanel::set_study(const StudyResult& study) {
  if (scene_) scene_->set_study(study);
  for (auto& c : charts_) c->set_study(study);
}

void VtkPanel::set_style(const Style& style) {
  for (auto& c : charts_) c->set_style(style);
}

void VtkPanel::show_time(double t) {
  t_ = t;
  if (scene_) scene_->update(t);
  for (auto& c : charts_) c->update(t);
  renderWindow()->Render();
  ++frames_;
}

std::vector<ChartView*> VtkPanel::charts() const {
  std::vector<ChartView*> out;
  for (const auto& c : charts_) out.push_back(c.get());
  return out;
}

bool VtkPanel::scrub(QMouseEvent* e) {
  const double dpr = devicePixelRatioF();
  const int x = static_cast<int>(e->pos().x() * dpr), y = static_cast<int>((height() - e->pos().y()) * dpr);
  for (auto& c : charts_)
    if (const auto t = c->time_at(x, y, t_)) {
      emit scrubbed(*t);
      return true;
    }
  return false;
}

void VtkPanel::mousePressEvent(QMouseEvent* e) {
  if (scene_ || !scrub(e)) QVTKOpenGLNativeWidget::mousePressEvent(e);
}

void VtkPanel::mouseMoveEvent(QMouseEvent* e) {
  if (scene_ || !(e->buttons() & Qt::LeftButton) || !scrub(e)) QVTKOpenGLNativeWidget::mouseMoveEvent(e);
}

}  // namespace agewalk
