#include "qt_ui/vtk_panel.h"

#include <QSurfaceFormat>

#include "viz/canvas.h"
#include "engine/cpu_state.h"

#include <QMouseEvent>
#include <QWheelEvent>
#include <QPainter>
#include <QTimer>
#include <QVBoxLayout>
#include <QVTKOpenGLNativeWidget.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>

#include <algorithm>
#include <cmath>

namespace agewalk {

namespace {
VtkPanel::Backend g_backend = VtkPanel::Backend::Pictures;
}

VtkPanel::Backend choose_backend(const std::string& mode) {
  if (mode == "pictures") return VtkPanel::Backend::Pictures;
  if (mode == "opengl") return VtkPanel::Backend::OpenGLWidgets;
  return software_opengl(opengl_renderer()) ? VtkPanel::Backend::Pictures : VtkPanel::Backend::OpenGLWidgets;
}

void VtkPanel::prepare_surface_format() { QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat()); }

void VtkPanel::set_backend(Backend b) { g_backend = b; }
VtkPanel::Backend VtkPanel::backend() { return g_backend; }

VtkPanel::VtkPanel(QWidget* parent) : QWidget(parent) {
  setMinimumSize(160, 120);
  if (g_backend == Backend::OpenGLWidgets) {
    gl_ = new QVTKOpenGLNativeWidget(this);
    vtkNew<vtkGenericOpenGLRenderWindow> w;
    w->SetMultiSamples(0);
    gl_->setRenderWindow(w);
    gl_->installEventFilter(this);
    auto* l = new QVBoxLayout(this);
    l->setContentsMargins(0, 0, 0, 0);
    l->addWidget(gl_);
    connect(gl_, &QOpenGLWidget::frameSwapped, this, [this] {
      ++frames_;
      emit frameShown();
    });
  } else {
    canvas_ = std::make_unique<Canvas>(width(), height());
    setAttribute(Qt::WA_OpaquePaintEvent);  // the picture covers the whole panel
  }
}

VtkPanel::~VtkPanel() {
  charts_.clear();
  scene_.reset();
}

vtkRenderWindow* VtkPanel::window() const { return gl_ ? gl_->renderWindow() : canvas_->window(); }

SceneView* VtkPanel::add_scene(const Style& style) {
  scene_.reset();
  scene_ = std::make_unique<SceneView>(window(), Rect{}, style);
  return scene_.get();
}

ChartView* VtkPanel::add_chart(ChartKind kind, Rect area, const Style& style) {
  charts_.push_back(std::make_unique<ChartView>(window(), area, kind, style));
  // As pictures, the panel paints each chart's picture and its cursors (nothing to render per frame).
  if (canvas_) charts_.back()->set_painted_by_host(true);
  return charts_.back().get();
}

int VtkPanel::chart_redraws() const {
  int n = 0;
  for (const auto& c : charts_) n += c->redraws();
  return n;
}

void VtkPanel::set_study(const StudyResult& study) {
  if (scene_) scene_->set_study(study);
  for (auto& c : charts_) c->set_study(study);
  stale_ = true;
}

void VtkPanel::set_style(const Style& style) {
  for (auto& c : charts_) c->set_style(style);
  stale_ = true;
}

void VtkPanel::show_time(double t) {
  t_ = t;
  // A panel out of sight (a dock closed or in a tab behind another) catches up when it is painted.
  if (!on_screen()) {
    behind_ = true;
    return;
  }
  behind_ = false;
  if (scene_) scene_->update(t);
  for (auto& c : charts_) c->update(t);
  if (gl_) {
    gl_->renderWindow()->Render();
    clear_upper_vector_state();
  } else {
    // The 3D view changes with every move; a chart panel's picture only when a chart image was redrawn
    // (new data, size or page), else only its cursors move, which paintEvent draws.
    if (scene_ || chart_redraws() != redraws_shown_) stale_ = true;
    update();
  }
}

std::vector<ChartView*> VtkPanel::charts() const {
  std::vector<ChartView*> out;
  for (const auto& c : charts_) out.push_back(c.get());
  return out;
}

void VtkPanel::fit_canvas() {
  const double dpr = devicePixelRatioF();
  const int w = static_cast<int>(std::lround(width() * dpr)), h = static_cast<int>(std::lround(height() * dpr));
  if (w != canvas_->width() || h != canvas_->height()) {
    canvas_->resize(w, h);
    stale_ = true;
    // Charts lay themselves out at update(), for their window's size.
    for (auto& c : charts_) c->update(t_);
  }
}

bool VtkPanel::on_screen() const {
  // The OpenGL widget covers the whole panel: what of it can be seen is what of the panel can.
  const QWidget* w = gl_ ? static_cast<const QWidget*>(gl_) : this;
  return w->isVisible() && !w->visibleRegion().isEmpty();
}

void VtkPanel::showEvent(QShowEvent* e) {
  QWidget::showEvent(e);
  if (behind_) show_time(t_);
}

void VtkPanel::resizeEvent(QResizeEvent* e) {
  QWidget::resizeEvent(e);
  if (canvas_) fit_canvas();
}

void VtkPanel::paintEvent(QPaintEvent*) {
  if (behind_) {  // brought into sight: the views catch up with the clock
    behind_ = false;
    if (scene_) scene_->update(t_);
    for (auto& c : charts_) c->update(t_);
    stale_ = true;
  }
  if (gl_) return;
  fit_canvas();
  QPainter p(this);
  const double dpr = devicePixelRatioF(), h = canvas_->height();
  if (scene_) {
    if (stale_ || picture_.isNull()) {
      const std::uint8_t* px = canvas_->render();
      // The canvas keeps the pixels until its next render, and the picture is only painted before then.
      picture_ = QImage(px, canvas_->width(), canvas_->height(), canvas_->width() * 4, QImage::Format_RGB32);
      picture_.setDevicePixelRatio(dpr);
    }
    p.drawImage(0, 0, picture_);
  } else {
    p.fillRect(rect(), Qt::white);
    const double w = canvas_->width();
    for (const auto& c : charts_) {
      if (c->picture_width() == 0) continue;
      QImage img(c->picture().data(), c->picture_width(), c->picture_height(), c->picture_width() * 4, QImage::Format_RGB32);
      img.setDevicePixelRatio(dpr);
      const Rect a = c->area();
      p.drawImage(QPointF(std::floor(a.x0 * w + 0.5) / dpr, (h - std::floor(a.y1 * h + 0.5)) / dpr), img);
    }
  }
  if (stale_) {
    stale_ = false;
    redraws_shown_ = chart_redraws();
    ++frames_;
    emit frameShown();
  }
  // The charts' cursors, from window pixels with the origin bottom left.
  p.setRenderHint(QPainter::Antialiasing, false);
  for (const auto& c : charts_)
    for (const CursorMark& m : c->cursors()) {
      const QColor colour(m.colour.r, m.colour.g, m.colour.b);
      if (m.kind == CursorMark::Line) {
        p.fillRect(QRectF((m.x0 - m.size / 2) / dpr, (h - m.y1) / dpr, m.size / dpr, (m.y1 - m.y0) / dpr), colour);
      } else {
        p.fillRect(QRectF((m.x0 - m.size / 2) / dpr, (h - m.y0 - m.size / 2) / dpr, m.size / dpr, m.size / dpr), colour);
      }
    }
}

bool VtkPanel::scrub(const QMouseEvent* e) {
  const QWidget* on = gl_ ? static_cast<const QWidget*>(gl_) : this;
  const double dpr = on->devicePixelRatioF();
  const int x = static_cast<int>(e->pos().x() * dpr), y = static_cast<int>((on->height() - e->pos().y()) * dpr);
  for (auto& c : charts_)
    if (const auto t = c->time_at(x, y, t_)) {
      emit scrubbed(*t);
      return true;
    }
  return false;
}

bool VtkPanel::pointer(QEvent* e) {
  switch (e->type()) {
    case QEvent::MouseButtonPress: {
      const auto* m = static_cast<QMouseEvent*>(e);
      last_pos_ = m->pos();
      return scene_ ? m->button() == Qt::LeftButton : scrub(m);
    }
    case QEvent::MouseMove: {
      const auto* m = static_cast<QMouseEvent*>(e);
      if (!(m->buttons() & Qt::LeftButton)) return false;
      if (!scene_) return scrub(m);
      // Dragging turns the camera about the walkers: across the width is half a turn.
      const QPoint d = m->pos() - last_pos_;
      last_pos_ = m->pos();
      scene_->orbit(-180.0 * d.x() / std::max(1, width()), 90.0 * d.y() / std::max(1, height()));
      show_time(t_);
      return true;
    }
    case QEvent::Wheel: {
      if (!scene_) return false;
      const auto* w = static_cast<QWheelEvent*>(e);
      scene_->zoom(std::pow(1.1, w->angleDelta().y() / 120.0));
      show_time(t_);
      return true;
    }
    case QEvent::MouseButtonDblClick:
      if (!scene_) return false;
      scene_->reset_view();  // back to the preset
      show_time(t_);
      return true;
    default:
      return false;
  }
}

void VtkPanel::mousePressEvent(QMouseEvent* e) {
  if (!pointer(e)) QWidget::mousePressEvent(e);
}
void VtkPanel::mouseMoveEvent(QMouseEvent* e) {
  if (!pointer(e)) QWidget::mouseMoveEvent(e);
}
void VtkPanel::mouseDoubleClickEvent(QMouseEvent* e) {
  if (!pointer(e)) QWidget::mouseDoubleClickEvent(e);
}
void VtkPanel::wheelEvent(QWheelEvent* e) {
  if (!pointer(e)) QWidget::wheelEvent(e);
}

bool VtkPanel::eventFilter(QObject* watched, QEvent* e) {
  // The OpenGL widget's pointer events do what they do on a picture (VTK's interactor does not see them).
  if (watched == gl_ && pointer(e)) return true;
  // Brought into sight, the OpenGL view catches up with the clock after this paint.
  if (watched == gl_ && e->type() == QEvent::Paint && behind_) QTimer::singleShot(0, this, [this] { show_time(t_); });
  return QWidget::eventFilter(watched, e);
}

}  // namespace agewalk
