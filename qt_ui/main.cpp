// agewalk: the desktop app. `agewalk [SESSION] [--screenshot FILE.png]`.
#include "qt_ui/main_window.h"
#include "qt_ui/vtk_panel.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QFileInfo>
#include <QSurfaceFormat>
#include <QTimer>
#include <QVTKOpenGLNativeWidget.h>
#include <X11/Xlib.h>

#include <cstdio>

int main(int argc, char** argv) {
  XInitThreads();  // the video export renders on a thread of its own
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  QApplication::setOrganizationName("AgeWalk");
  QApplication::setApplicationName("agewalk");
  QCommandLineParser cli;
  cli.setApplicationDescription("AgeWalk: young and aged gait side by side");
  cli.addHelpOption();
  cli.addPositionalArgument("session", "A session file (*.agewalk.json); the default sample without one");
  QCommandLineOption shot("screenshot", "Open the window, wait until every view has rendered, save it as PNG and exit",
                          "FILE.png");
  cli.addOption(shot);
  QCommandLineOption bench("benchmark-playback", "Play for SECONDS with every panel, print the frame rate and exit",
                           "SECONDS");
  cli.addOption(bench);
  QCommandLineOption size("size", "Window size, e.g. 1280x800", "WxH");
  cli.addOption(size);
  QCommandLineOption views("views",
                           "How the 3D view and the charts reach the screen: pictures (VTK renders offscreen, the "
                           "panels paint the pictures), opengl (QVTKOpenGLNativeWidget panels) or auto (pictures "
                           "under software OpenGL, OpenGL widgets with a GPU)",
                           "MODE", "auto");
  cli.addOption(views);
  cli.process(app);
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
  if (session.isEmpty()) {
    std::fprintf(stderr, "agewalk: the default sample session is not here; open one with File > Open\n");
  } else if (!w.open_session(session)) {
    std::fprintf(stderr, "agewalk: %s\n", w.last_error().toLocal8Bit().constData());
    if (cli.isSet(shot)) return 2;
  }
  if (cli.isSet(size)) {
    const QStringList wh = cli.value(size).split('x');
    if (wh.size() == 2 && wh[0].toInt() >= 640 && wh[1].toInt() >= 400) w.resize(wh[0].toInt(), wh[1].toInt());
  }
  w.show();
  if (cli.isSet(shot)) {
    const QString out = cli.value(shot);
    // After the window is laid out and every view has drawn at its final size.
    QTimer::singleShot(800, &w, [&w, &app, out] {
      w.document().set_time(2.0);
      w.redraw();
      QTimer::singleShot(400, &w, [&w, &app, out] {
        const bool ok = w.save_screenshot(out);
        std::fprintf(ok ? stdout : stderr, ok ? "wrote %s\n" : "agewalk: cannot write %s\n", out.toLocal8Bit().constData());
        app.exit(ok ? 0 : 2);
      });
    });
  }
  if (cli.isSet(bench)) {
    const int ms = static_cast<int>(1000 * cli.value(bench).toDouble());
    QTimer::singleShot(1000, &w, [&w, &app, ms] {
      w.play(true);
      QTimer::singleShot(ms, &w, [&w, &app] {
        w.play(false);
        std::printf("playback: %.1f frames/s (%dx%d window, every panel, %s)\n", w.measured_fps(), w.width(), w.height(),
                    agewalk::VtkPanel::backend() == agewalk::VtkPanel::Backend::Pictures ? "pictures" : "OpenGL widgets");
        app.exit(0);
      });
    });
  }
  return app.exec();
}
