// The desktop app's window: the 3D view in the middle; dockable charts, gait diagram, centre of mass and
// metrics; subjects and the profile editor; transport on the one clock; file menu and settings.
#pragma once

#include <utility>

#include <optional>

#include "qt_ui/document.h"
#include "qt_ui/export_controller.h"
#include "qt_ui/profile_editor.h"
#include "viz/views.h"

#include <QElapsedTimer>
#include <QMainWindow>

#include <functional>
#include <set>

class QCheckBox;
class QComboBox;
class QDockWidget;
class QDoubleSpinBox;
class QMenu;
class QSpinBox;
class QTableWidget;

namespace agewalk {

class SubjectsPanel;
class TransportBar;
class VtkPanel;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  Document& document() { return doc_; }
  // Opens a session; a bad file shows the loader's message and keeps the current session.
  bool open_session(const QString& path);
  // Adds a recorded trial (C3D) as a subject, and the model of the same person when there is room; a file that
  // says no age asks for it unless `age` is given. On an error shows it and changes nothing.
  bool add_trial(const QString& path, std::optional<int> age = std::nullopt);
  // View > Lifespan: each subject's speed over a simulated cohort's, by age, in a window of its own.
  void show_lifespan();
  VtkPanel* lifespan_panel() const { return lifespan_; }
  QString last_error() const { return last_error_; }
  // With unsaved changes, asks "Save changes?" (Save / Discard / Cancel); true when it may go on (saved
  // or discarded, or nothing to save). Opening another session and quitting ask it.
  bool maybe_save();
  // Save session as (a file dialog); true when saved.
  bool save_session_as();

  // Transport.
  void play(bool on);
  // Playback draws a frame per refresh of the screen; unpaced, as many as it can (to measure them).
  void set_unpaced(bool on);
  bool playing() const;
  void step_frames(int n);
  void step_stride(int n);
  void set_playback_speed(double x);
  double measured_fps() const;
  int playback_ticks() const;
  // From the last edit of a subject or profile until every visible panel showed it (rendered and painted).
  double last_edit_to_replot_ms() const { return edit_ms_; }
  bool replot_pending() const { return !replot_waiting_.empty(); }

  // The views, for tests and screenshots.
  std::vector<VtkPanel*> panels() const;
  QTableWidget* metrics_table() const { return metrics_; }
  // With three or four subjects, which two the A-versus-B table compares (indices into the study).
  void choose_compared(int a, int b);
  std::pair<int, int> compared() const;
  // The docked panels.
  SubjectsPanel* subjects() const { return subjects_; }
  // Skeleton, solid body or both (View > Body): remembered, and the scene rebuilt.
  void set_body_look(BodyLook look);
  BodyLook body_look() const { return style_.body; }
  // The ground reaction force arrows (View > Ground reaction forces): remembered, and the scene rebuilt.
  void set_forces_shown(bool on);
  bool forces_shown() const { return style_.forces; }
  ProfileEditor* profile_editor() const { return profile_editor_; }

  // Renders every view now (the first frame, or after a change).
  void redraw();
  // Exports on a worker thread; progress(frame, frames, fps) on the UI thread; done(ok, message).
  void export_video(const VideoExportSettings& s, std::function<void(int, int, double)> progress,
                    std::function<void(bool, QString)> done) {
    exports_->export_video(s, std::move(progress), std::move(done));
  }
  void cancel_export() { exports_->cancel(); }
  bool save_screenshot(const QString& path);

 protected:
  void dragEnterEvent(QDragEnterEvent* e) override;
  void dropEvent(QDropEvent* e) override;
  void closeEvent(QCloseEvent* e) override;
  // Below a usable height for both, the subjects panel and the profile editor share the left side as tabs
  // (the subjects' tab in front); above it they stand one over the other again.
  void resizeEvent(QResizeEvent* e) override;

 private:
  // A file dialog opening in the last folder used (save or open).
  QString ask_path(bool save, const QString& title, const QString& filter, QString* selected = nullptr);
  QDockWidget* add_dock(const QString& title, QWidget* w, Qt::DockWidgetArea area, const char* name);
  // Times the edit that started at `since` until every visible panel has shown it.
  void start_replot_timing(const QElapsedTimer& since);
  void panel_shown(VtkPanel* panel);
  void build_views();
  void build_transport();
  void build_menus();
  void build_teaching();
  void refresh_after_study();
  void refresh_metrics();
  void on_time(double t);
  void show_error(const QString& title, const QString& message);
  void add_recent(const QString& path);
  void apply_style();

  Document doc_;
  Style style_;
  VtkPanel* scene_ = nullptr;
  VtkPanel* angles_ = nullptr;
  VtkPanel* kinetics_ = nullptr;  // the kinetic charts, in a tab behind the angles
  VtkPanel* lifespan_ = nullptr;  // the subjects over a simulated cohort by age (View > Lifespan, hidden at first)
  VtkPanel* diagram_ = nullptr;
  VtkPanel* com_ = nullptr;
  QTableWidget* metrics_ = nullptr;
  QWidget* compare_bar_ = nullptr;  // A and B choosers over the table, shown with three or four subjects
  QComboBox* pick_a_ = nullptr;
  QComboBox* pick_b_ = nullptr;
  int chosen_a_ = -1, chosen_b_ = -1;  // the user's choice; -1: the study's own pair
  QMenu* recent_menu_ = nullptr;
  QMenu* body_menu_ = nullptr;
  QAction* forces_action_ = nullptr;
  QString last_error_;
  double edit_ms_ = 0;
  QElapsedTimer replot_clock_;
  std::set<VtkPanel*> replot_waiting_;
  SubjectsPanel* subjects_ = nullptr;
  TransportBar* transport_ = nullptr;
  bool compact_left_ = false;  // the subjects panel and the profile editor are tabs
  ExportController* exports_ = nullptr;  // owned by the window (a QObject child)
  ProfileEditor* profile_editor_ = nullptr;
};

}  // namespace agewalk
