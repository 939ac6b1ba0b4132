// agewalk: the desktop app. `agewalk [SESSION] [--screenshot FILE.png] [--size WxH] [--views MODE] [--body LOOK] [--forces]
// [--benchmark-playback SECONDS [--paced]] [--benchmark-edits N]`.
#include "analysis/study.h"
#include "qt_ui/main_window.h"
#include "qt_ui/subjects_panel.h"
#include "qt_ui/vtk_panel.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QDockWidget>
#include <QFileInfo>
#include <QComboBox>
#include <QSpinBox>
#include <QSurfaceFormat>
#include <QTableWidget>
#include <QTimer>
#include <X11/Xlib.h>

#include <algorithm>
#include <cstdlib>
#include <memory>
#include <string>
#include <cstdio>
#include <vector>

namespace {

const char* backend_name() {
  return agewalk::VtkPanel::backend() == agewalk::VtkPanel::Backend::Pictures ? "pictures" : "OpenGL widgets";
}

// --benchmark-edits: edits one after the other, each once the last one is on screen, alternately the
// second subject's age (80 <-> 40) and the first subject's hip scale (1.0 <-> 0.8).
class EditBenchmark {
 public:
  explicit EditBenchmark(agewalk::MainWindow& w) : w_(w) {}
  void start(int n) {
    n_ = n;
    QTimer::singleShot(1000, &w_, [this] { step(); });
  }

 private:
  void step() {
    if (w_.replot_pending()) {  // the last edit is not on screen yet
      QTimer::singleShot(0, &w_, [this] { step(); });
      return;
    }
    if (made_ > static_cast<int>(times_.size())) {
      times_.push_back(w_.last_edit_to_replot_ms());
      recompute_.push_back(w_.document().last_recompute_ms());
    }
    if (static_cast<int>(times_.size()) == n_ + 2) {
      report();
      return;
    }
    if (made_++ % 2 == 0) {
      QSpinBox* age = w_.subjects()->age_box(1);
      age->setValue(age->value() == 80 ? 40 : 80);
    } else {
      w_.profile_editor()->subject_box()->setCurrentIndex(0);
      QTableWidgetItem* hip = w_.profile_editor()->table()->item(agewalk::ProfileEditor::row_of(agewalk::Dof::HipFlexion), 0);
      hip->setText(hip->text().toDouble() == 1.0 ? "0.8" : "1.0");
    }
    QTimer::singleShot(0, &w_, [this] { step(); });
  }
  void report() {
    // The first edit of each kind warms up (first use of its code paths and shaders): reported apart.
    std::vector<double> t(times_.begin() + 2, times_.end()), r(recompute_.begin() + 2, recompute_.end());
    std::sort(t.begin(), t.end());
    std::sort(r.begin(), r.end());
    double sum = 0;
    for (double x : t) sum += x;
    std::printf("edit to replot over %d edits: median %.1f ms, mean %.1f, worst %.1f; first age and hip edits %.1f and "
                "%.1f ms (%dx%d window, every panel, %s); of which the subject's re-run: median %.1f ms\n",
                n_, t[t.size() / 2], sum / static_cast<double>(t.size()), t.back(), times_[0], times_[1], w_.width(),
                w_.height(), backend_name(), r[r.size() / 2]);
    QCoreApplication::exit(0);
  }
  agewalk::MainWindow& w_;
  int n_ = 0, made_ = 0;
  std::vector<double> times_, recompute_;
};

}  // namespace

int main(int argc, char** argv) {
  agewalk::reuse_large_allocations();
  // The help needs no screen: it is printed without connecting to one. Without a screen, the window cannot
  // open: said plainly (Qt's platform plugin would abort).
  bool help = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    help = help || a == "-h" || a == "--help" || a == "-?" || a == "--help-all";
  }
  std::unique_ptr<QCoreApplication> application;
  if (help) {
    application = std::make_unique<QCoreApplication>(argc, argv);  // the parser prints the help and exits below
  } else {
    // The views render through VTK's X11 OpenGL window, whatever Qt's platform: an X server is needed.
    const char* display = std::getenv("DISPLAY");
    if (!display || !*display) {
      std::fprintf(stderr, "agewalk: no screen to open the window on (DISPLAY is not set): run it on a desktop, or "
                           "under xvfb-run for --screenshot and the benchmarks; agewalk-cli works without one\n");
      return 2;
    }
    XInitThreads();  // the video export renders on a thread of its own
    agewalk::VtkPanel::prepare_surface_format();
    application = std::make_unique<QApplication>(argc, argv);
  }
  QCoreApplication& app = *application;
  QApplication::setOrganizationName("AgeWalk");
  QApplication::setApplicationName("agewalk");
  QCommandLineParser cli;
  cli.setApplicationDescription("AgeWalk: young and aged gait side by side");
  cli.addHelpOption();
  cli.addPositionalArgument("session", "A session file (*.agewalk.json); the default sample without one");
  QCommandLineOption shot("screenshot", "Open the window, wait until every view has rendered, save it as PNG and exit",
                          "FILE.png");
  cli.addOption(shot);
  QCommandLineOption bench("benchmark-playback",
                           "Play for SECONDS with every panel, as many frames as it can (not one per refresh of the "
                           "screen), print the frame rate and exit",
                           "SECONDS");
  cli.addOption(bench);
  QCommandLineOption edits("benchmark-edits",
                           "Edit N times (after two warm-up edits), alternately the second subject's age (80 <-> 40) "
                           "and the first one's hip scale (1.0 <-> 0.8), each time waiting until every panel shows it; "
                           "print the edit-to-replot times and exit",
                           "N");
  cli.addOption(edits);
  QCommandLineOption paced("paced", "With --benchmark-playback: one frame per refresh of the screen, as playback does");
  cli.addOption(paced);
  QCommandLineOption size("size", "Window size, e.g. 1280x800 (1024x600 to 7680x4320)", "WxH");
  cli.addOption(size);
  QCommandLineOption views("views",
                           "How the 3D view and the charts reach the screen: pictures (VTK renders offscreen, the "
                           "panels paint the pictures), opengl (QVTKOpenGLNativeWidget panels) or auto (pictures "
                           "under software OpenGL, OpenGL widgets with a GPU)",
                           "MODE", "auto");
  cli.addOption(views);
  QCommandLineOption body("body", "How the walkers are drawn: skeleton, solid or both (a translucent body over the skeleton)",
                          "LOOK");
  cli.addOption(body);
  QCommandLineOption forces("forces", "Draw each foot's ground reaction force as an arrow (View > Ground reaction forces)");
  cli.addOption(forces);
  QCommandLineOption kinetics("kinetics", "Show the Kinetics tab (forces, moments and powers) in front of the joint angles");
  cli.addOption(kinetics);
  cli.process(app);
  if (cli.isSet(shot) && !cli.value(shot).endsWith(".png", Qt::CaseInsensitive)) {
    std::fprintf(stderr, "agewalk: --screenshot %s: a screenshot is a PNG file: name it *.png\n",
                 cli.value(shot).toLocal8Bit().constData());
    return 2;
  }
  if (cli.isSet(shot)) {  // where it goes, said before anything is drawn
    const QFileInfo file(cli.value(shot));
    const QFileInfo folder(file.absolutePath());
    const char* problem = file.isDir()          ? "is a folder: name a file in it"
                          : !folder.isDir()     ? "cannot create the file: its folder does not exist"
                          : !folder.isWritable() ? "cannot create the file: its folder is not writable"
                                                 : nullptr;
    if (problem) {
      std::fprintf(stderr, "agewalk: --screenshot %s: %s\n", cli.value(shot).toLocal8Bit().constData(), problem);
      return 2;
    }
  }
  const QString mode = cli.value(views);
  if (mode != "auto" && mode != "pictures" && mode != "opengl") {
    std::fprintf(stderr, "agewalk: --views is %s; allowed: auto, pictures, opengl\n", mode.toLocal8Bit().constData());
    return 2;
  }
  agewalk::VtkPanel::set_backend(agewalk::choose_backend(mode.toStdString()));
  agewalk::MainWindow w;
  // Without a session: the default sample, from the source tree the program was built from, or beside
  // the program (an installed copy).
  QString session;
  if (!cli.positionalArguments().isEmpty()) {
    session = cli.positionalArguments().first();
  } else {
    const QString name = "sample_sessions/young-vs-elderly.agewalk.json";
    for (const QString& dir : {QString(AGEWALK_SOURCE_DIR), QCoreApplication::applicationDirPath() + "/../share/agewalk",
                               QCoreApplication::applicationDirPath() + "/../.."})
      if (QFileInfo::exists(dir + "/" + name)) {
        session = dir + "/" + name;
        break;
      }
  }
  // A recorded trial given instead of a session: it is added to the default session (its age asked for when
  // the file says none), as File > Add a recorded trial does.
  QString trial;
  for (const char* ext : {".c3d", ".mot", ".sto", ".csv"})
    if (session.endsWith(ext, Qt::CaseInsensitive)) trial = session;
  if (!trial.isEmpty()) {
    if (cli.isSet(shot)) {
      std::fprintf(stderr, "agewalk: %s is a recorded trial, not a session: name it in a session (\"trial\": FILE) to take a screenshot\n",
                   trial.toLocal8Bit().constData());
      return 2;
    }
    session.clear();
    const QString name = "sample_sessions/young-vs-elderly.agewalk.json";
    for (const QString& dir : {QString(AGEWALK_SOURCE_DIR), QCoreApplication::applicationDirPath() + "/../share/agewalk",
                               QCoreApplication::applicationDirPath() + "/../.."})
      if (session.isEmpty() && QFileInfo::exists(dir + "/" + name)) session = dir + "/" + name;
  }
  if (session.isEmpty()) {
    std::fprintf(stderr, "agewalk: the default sample session is not here; open one with File > Open\n");
  } else if (!w.open_session(session)) {
    std::fprintf(stderr, "agewalk: %s\n", w.last_error().toLocal8Bit().constData());
    if (cli.isSet(shot)) return 2;
  }
  if (cli.isSet(body)) {
    try {
      w.set_body_look(agewalk::parse_body_look(cli.value(body).toStdString()));
    } catch (const std::invalid_argument& e) {
      std::fprintf(stderr, "agewalk: --body: %s\n", e.what());
      return 2;
    }
  }
  if (cli.isSet(forces)) w.set_forces_shown(true);
  if (cli.isSet(size)) {
    const QStringList wh = cli.value(size).split('x');
    bool ok_w = false, ok_h = false;
    const int ww = wh.size() == 2 ? wh[0].toInt(&ok_w) : 0, hh = wh.size() == 2 ? wh[1].toInt(&ok_h) : 0;
    if (!ok_w || !ok_h || ww < 1024 || hh < 600 || ww > 7680 || hh > 4320) {
      std::fprintf(stderr, "agewalk: --size must be WIDTHxHEIGHT from 1024x600 to 7680x4320, got '%s'\n",
                   cli.value(size).toLocal8Bit().constData());
      return 2;
    }
    w.resize(ww, hh);
  }
  w.show();
  if (!trial.isEmpty()) QTimer::singleShot(0, &w, [&w, trial] { w.add_trial(trial); });
  if (cli.isSet(kinetics))
    if (auto* dock = w.findChild<QDockWidget*>("kinetics")) dock->raise();
  if (cli.isSet(shot)) {
    const QString out = cli.value(shot);
    // Once the window is laid out (the event loop has run), the clock is set and every view redrawn; the
    // picture is taken when each panel has shown a frame since then (polled, at most 20 s).
    QTimer::singleShot(0, &w, [&w, &app, out] {
      w.document().set_time(2.0);
      w.redraw();
      std::vector<int> before;
      for (agewalk::VtkPanel* p : w.panels()) before.push_back(p->frames_rendered());
      auto* poll = new QTimer(&w);
      auto waited = std::make_shared<int>(0);
      QObject::connect(poll, &QTimer::timeout, &w, [&w, &app, out, before, poll, waited] {
        const std::vector<agewalk::VtkPanel*> panels = w.panels();
        bool drawn = true;
        for (std::size_t i = 0; i < panels.size(); ++i)
          drawn = drawn && (!panels[i]->on_screen() || panels[i]->frames_rendered() > before[i]);
        if (!drawn && (*waited += 50) < 20000) return;
        poll->stop();
        const bool ok = drawn && w.save_screenshot(out);
        if (!drawn) std::fprintf(stderr, "agewalk: the views did not draw within 20 s; no screenshot\n");
        else std::fprintf(ok ? stdout : stderr, ok ? "wrote %s\n" : "agewalk: cannot write %s\n", out.toLocal8Bit().constData());
        app.exit(ok ? 0 : 2);
      });
      poll->start(50);
    });
  }
  if (cli.isSet(bench)) {
    const int ms = static_cast<int>(1000 * cli.value(bench).toDouble());
    const bool paced_run = cli.isSet(paced);
    QTimer::singleShot(1000, &w, [&w, &app, ms, paced_run] {
      w.set_unpaced(!paced_run);
      w.play(true);
      QTimer::singleShot(ms, &w, [&w, &app] {
        w.play(false);
        std::printf("playback: %.1f frames/s (%dx%d window, every panel, %s; %d ticks)\n", w.measured_fps(), w.width(),
                    w.height(), backend_name(), w.playback_ticks());
        app.exit(0);
      });
    });
  }
  EditBenchmark edit_bench(w);
  if (cli.isSet(edits)) {
    if (w.document().study().subjects.size() < 2) {
      std::fprintf(stderr, "agewalk: --benchmark-edits needs a session with two subjects or more\n");
      return 2;
    }
    edit_bench.start(std::max(1, cli.value(edits).toInt()));
  }
  return app.exec();
}
