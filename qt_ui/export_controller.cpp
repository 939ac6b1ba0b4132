#include "qt_ui/export_controller.h"

#include "analysis/export_study.h"
#include "qt_ui/document.h"
#include "viz/renderer.h"
#include "viz/video.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QElapsedTimer>
#include <QFormLayout>
#include <QMainWindow>
#include <QProgressDialog>
#include <QSpinBox>
#include <QStatusBar>
#include <QThread>

namespace agewalk {

ExportController::ExportController(QMainWindow* host, const Document& doc, const PanelHooks& hooks)
    : QObject(host), host_(host), doc_(doc), ask_path_(hooks.ask_path), show_error_(hooks.show_error) {}

ExportController::~ExportController() { cancel_ = true; }

// A worker thread renders the video with its own offscreen renderer (its own X connection and GL
// context), so the window stays responsive; it owns a copy of the study.
class ExportThread : public QThread {
 public:
  ExportThread(StudyResult study, VideoExportSettings s, std::atomic<bool>& cancel)
      : study_(std::move(study)), s_(std::move(s)), cancel_(cancel) {}
  std::function<void(int, int, double)> progress;
  bool ok = false;
  QString message;

 protected:
  void run() override {
    try {
      RenderOptions o;
      o.width = s_.width;
      o.height = s_.height;
      o.layout = s_.layout;
      o.style.body = s_.body;
      o.style.forces = s_.forces;
      Renderer r(study_, o);
      VideoOptions v;
      v.fps = s_.fps;
      v.playback_speed = s_.playback_speed;
      QElapsedTimer timer;
      timer.start();
      const VideoReport rep = write_video(r, study_, s_.path.toStdString(), v, [&](int k, int n) {
        if (progress) progress(k, n, k / std::max(1e-9, static_cast<double>(timer.nsecsElapsed()) / 1e9));
        return !cancel_.load();
      });
      ok = true;
      message = QString("wrote %1: %2 frames, %3x%4, %5 frames/s")
                    .arg(QString::fromStdString(rep.path)).arg(rep.frames).arg(rep.width).arg(rep.height)
                    .arg(rep.render_fps, 0, 'f', 1);
    } catch (const std::exception& e) {
      message = e.what();
    }
  }

 private:
  StudyResult study_;
  VideoExportSettings s_;
  std::atomic<bool>& cancel_;
};

void ExportController::export_video(const VideoExportSettings& s, std::function<void(int, int, double)> progress,
                              std::function<void(bool, QString)> done) {
  if (exporting_) return;
  exporting_ = true;
  cancel_ = false;
  auto* th = new ExportThread(doc_.study(), s, cancel_);
  th->progress = [this, progress](int k, int n, double fps) {
    QMetaObject::invokeMethod(this, [progress, k, n, fps] { if (progress) progress(k, n, fps); }, Qt::QueuedConnection);
  };
  connect(th, &QThread::finished, this, [this, th, done, path = s.path] {
    exporting_ = false;
    // What happened, said where the user looks after the progress dialog closes.
    if (th->ok) host_->statusBar()->showMessage(th->message, 8000);
    else if (cancel_) host_->statusBar()->showMessage("Export cancelled: nothing was written to " + path, 8000);
    if (done) done(th->ok, th->message);
    th->deleteLater();
  });
  th->start();
}

void ExportController::video_dialog(Layout current, BodyLook current_body, bool current_forces) {
  QDialog dlg(host_);
  dlg.setWindowTitle("Export video");
  auto* f = new QFormLayout(&dlg);
  auto* size = new QComboBox;
  size->addItems({"1280x720", "1920x1080", "854x480"});
  auto* fps = new QSpinBox;
  fps->setRange(5, 60);
  fps->setValue(30);
  auto* layout = new QComboBox;
  for (const char* n : kLayoutNames) layout->addItem(n);
  layout->setCurrentText(name(current));
  auto* body = new QComboBox;
  for (const char* n : kBodyLookNames) body->addItem(n);
  body->setCurrentText(name(current_body));
  body->setToolTip("How the walkers are drawn: the skeleton, a solid body, or the body translucent over the skeleton");
  auto* forces = new QCheckBox("arrows from the centres of pressure");
  forces->setChecked(current_forces);
  forces->setToolTip("Each foot's ground reaction force, estimated from the motion, with the stance's butterfly");
  auto* speed = new QComboBox;
  for (double x : {0.25, 0.5, 1.0, 2.0}) speed->addItem(QString("%1x").arg(x), x);
  speed->setCurrentIndex(2);
  f->addRow("Size", size);
  f->addRow("Frames per second", fps);
  f->addRow("Layout", layout);
  f->addRow("Body", body);
  f->addRow("Ground reaction forces", forces);
  f->addRow("Playback speed", speed);
  auto* bb = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  f->addRow(bb);
  connect(bb, &QDialogButtonBox::accepted, &dlg, &QDialog::accept);
  connect(bb, &QDialogButtonBox::rejected, &dlg, &QDialog::reject);
  if (dlg.exec() != QDialog::Accepted) return;
  QString path = ask_path_(true, "Export video", "MP4 video (*.mp4)", nullptr);
  if (path.isEmpty()) return;
  if (!path.endsWith(".mp4", Qt::CaseInsensitive) && !path.endsWith(".avi", Qt::CaseInsensitive)) path += ".mp4";
  VideoExportSettings s;
  s.path = path;
  const QStringList wh = size->currentText().split('x');
  s.width = wh[0].toInt();
  s.height = wh[1].toInt();
  s.fps = fps->value();
  s.layout = parse_layout(layout->currentText().toStdString());
  s.body = parse_body_look(body->currentText().toStdString());
  s.forces = forces->isChecked();
  s.playback_speed = speed->currentData().toDouble();
  auto* bar = new QProgressDialog("Rendering the video...", "Cancel", 0, 100, host_);
  bar->setWindowModality(Qt::WindowModal);
  bar->setAttribute(Qt::WA_DeleteOnClose);
  bar->show();
  connect(bar, &QProgressDialog::canceled, this, [this] { cancel(); });
  export_video(
      s, [bar](int k, int n, double rate) {
        bar->setMaximum(n);
        bar->setValue(k);
        bar->setLabelText(QString("Rendering the video: frame %1 of %2, %3 frames/s").arg(k).arg(n).arg(rate, 0, 'f', 1));
      },
      [this, bar](bool ok, QString msg) {
        bar->close();
        if (!ok && !cancel_) show_error_("Export video", msg);
      });
}

void ExportController::data_dialog() {
  QString filter;
  const QString path = ask_path_(true, "Export data",
                                "Metrics JSON (*.json);;Time series CSV (*.csv);;BVH motion (*.bvh);;"
                                "OpenSim motion (*.mot);;C3D (*.c3d)",
                                &filter);
  if (path.isEmpty()) return;
  const std::string p = path.toStdString();
  const std::string ext = p.substr(p.find_last_of('.') + 1);
  try {
    QString left_out;
    for (const ExportedFile& f : export_study(doc_.study(), ext, p))
      if (!f.note.empty()) left_out += "; " + QString::fromStdString(f.note);
    host_->statusBar()->showMessage("exported " + path + left_out, 8000);
  } catch (const std::exception& e) {
    show_error_("Export data", e.what());
  }
}

}  // namespace agewalk
