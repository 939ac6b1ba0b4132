// The app's exports: the video, rendered on a worker thread with its own offscreen renderer while the
// window stays responsive (progress, cancel, a status-bar report either way), and the data files. It owns
// no gait logic: the study comes from the document, the files from analysis (export_study) and viz.
#pragma once

#include "qt_ui/document_panel.h"
#include "viz/views.h"

#include <QObject>
#include <QString>

#include <atomic>
#include <functional>

class QMainWindow;

namespace agewalk {

class Document;

struct VideoExportSettings {
  QString path;
  int width = 1280, height = 720;
  double fps = 30, playback_speed = 1;
  Layout layout = Layout::SideBySide;
  BodyLook body = BodyLook::Skeleton;
  bool forces = false;  // the ground reaction force arrows
};

class ExportController : public QObject {
 public:
  // The host window's file dialogs and error messages (hooks.ask_path, hooks.show_error).
  ExportController(QMainWindow* host, const Document& doc, const PanelHooks& hooks);
  ~ExportController() override;

  // Exports on a worker thread; progress(frame, frames, fps) on the UI thread; done(ok, message). One at a
  // time: a second call while one runs does nothing.
  void export_video(const VideoExportSettings& s, std::function<void(int, int, double)> progress,
                    std::function<void(bool, QString)> done);
  void cancel() { cancel_ = true; }
  bool exporting() const { return exporting_; }
  // The dialogs of the File menu: video settings (starting from the window's layout) then a file name,
  // with a progress dialog; a data file by its extension.
  void video_dialog(Layout current, BodyLook body, bool forces);
  void data_dialog();

 private:
  QMainWindow* host_;
  const Document& doc_;
  decltype(PanelHooks::ask_path) ask_path_;
  decltype(PanelHooks::show_error) show_error_;
  std::atomic<bool> cancel_{false};
  bool exporting_ = false;
};

}  // namespace agewalk
