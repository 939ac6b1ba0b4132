// The app's exports: the video, rendered on a worker thread with its own offscreen renderer while the
// window stays responsive (progress, cancel, a status-bar report either way), and the data files. It owns
// no gait logic: the study comes from the document, the files from analysis (export_study) and viz.
#pragma once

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
};

class ExportController : public QObject {
 public:
  // ask_path(save, title, filter, selected filter) asks for a file name; show_error(title, message) shows
  // a failure; both are the host window's.
  using AskPath = std::function<QString(bool, const QString&, const QString&, QString*)>;
  using ShowError = std::function<void(const QString&, const QString&)>;
  ExportController(QMainWindow* host, const Document& doc, AskPath ask_path, ShowError show_error);
  ~ExportController() override;

  // Exports on a worker thread; progress(frame, frames, fps) on the UI thread; done(ok, message). One at a
  // time: a second call while one runs does nothing.
  void export_video(const VideoExportSettings& s, std::function<void(int, int, double)> progress,
                    std::function<void(bool, QString)> done);
  void cancel() { cancel_ = true; }
  bool exporting() const { return exporting_; }
  // The dialogs of the File menu: video settings (starting from the window's layout) then a file name,
  // with a progress dialog; a data file by its extension.
  void video_dialog(Layout current);
  void data_dialog();

 private:
  QMainWindow* host_;
  const Document& doc_;
  AskPath ask_path_;
  ShowError show_error_;
  std::atomic<bool> cancel_{false};
  bool exporting_ = false;
};

}  // namespace agewalk
