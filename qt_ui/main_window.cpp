#include "qt_ui/main_window.h"

#include "analysis/export.h"
#include "analysis/export_study.h"
#include "analysis/metric_table.h"
#include "engine/atomic_file.h"
#include "engine/error.h"
#include "qt_ui/subjects_panel.h"
#include "qt_ui/transport_bar.h"
#include "qt_ui/vtk_panel.h"
#include "viz/chart_kind.h"
#include "viz/renderer.h"
#include "viz/strobe.h"
#include "viz/video.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QColorDialog>
#include <QComboBox>
#include <QDockWidget>
#include <QInputDialog>
#include <QDragEnterEvent>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QHeaderView>
#include <QSignalBlocker>
#include <QVBoxLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QSaveFile>
#include <QScrollArea>
#include <QScreen>
#include <QSettings>
#include <QStatusBar>
#include <QTableWidget>
#include <QTextBrowser>

#include <cmath>

// The library's resources (the teaching text): a static library's resources are registered by hand.
static void init_qt_ui_resources() { Q_INIT_RESOURCE(qt_ui); }

namespace agewalk {

namespace {
// The docks' layout version, saved with the window state: raised when docks are added or moved (2: the
// Kinetics tab behind the joint angles), so that a layout saved before is not restored over the new docks.
constexpr int kDockLayoutVersion = 2;
}  // namespace

namespace {




}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle("AgeWalk[*]");
  setAcceptDrops(true);
  setDockNestingEnabled(true);
  // What the panels ask of the window.
  const PanelHooks hooks{[this](bool save, const QString& title, const QString& filter, QString* selected) {
                           return ask_path(save, title, filter, selected);
                         },
                         [this](const QString& title, const QString& message) { show_error(title, message); },
                         [this](const QElapsedTimer& since) { start_replot_timing(since); }};
  exports_ = new ExportController(this, doc_, hooks);
  QSettings settings;
  style_.font_px = 12;
  if (settings.contains("colours/right")) {
    const QColor r = settings.value("colours/right").value<QColor>(), l = settings.value("colours/left").value<QColor>();
    style_.right = {static_cast<unsigned char>(r.red()), static_cast<unsigned char>(r.green()), static_cast<unsigned char>(r.blue())};
    style_.left = {static_cast<unsigned char>(l.red()), static_cast<unsigned char>(l.green()), static_cast<unsigned char>(l.blue())};
  }
  style_.phases = settings.value("view/phases", false).toBool();
  try {
    style_.body = parse_body_look(settings.value("view/body", "skeleton").toString().toStdString());
    style_.forces = settings.value("view/forces", false).toBool();
  } catch (const std::invalid_argument&) {
    style_.body = BodyLook::Skeleton;  // a settings file from elsewhere: the default
  }
  build_views();
  subjects_ = new SubjectsPanel(doc_, style_, hooks, this);
  auto* scroll = new QScrollArea;
  scroll->setWidget(subjects_);
  scroll->setWidgetResizable(true);
  add_dock("Subjects", scroll, Qt::LeftDockWidgetArea, "subjects");
  profile_editor_ = new ProfileEditor(doc_, style_, hooks, this);
  // Scrolled like the subjects, so that its table does not hold the window taller than a 720-line screen.
  auto* profile_scroll = new QScrollArea;
  profile_scroll->setWidget(profile_editor_);
  profile_scroll->setWidgetResizable(true);
  add_dock("Profile editor", profile_scroll, Qt::LeftDockWidgetArea, "profile");
  build_teaching();
  build_transport();
  build_menus();
  // Made now: a status bar that appeared with the first message would shrink every view under it then.
  statusBar()->showMessage("Drag an age slider: the walker and every plot follow", 8000);
  connect(&doc_, &Document::studyChanged, this, &MainWindow::refresh_after_study);
  connect(&doc_, &Document::sessionReplaced, this, [this] {
    subjects_->rebuild();
    profile_editor_->refresh();
  });
  connect(&doc_, &Document::timeChanged, this, &MainWindow::on_time);
  // The title shows '*' while the session has unsaved changes.
  connect(&doc_, &Document::modifiedChanged, this, [this](bool m) { setWindowModified(m); });
  // 1600x1000, or the screen's room where it has less.
  const QSize room = screen() ? screen()->availableSize() : QSize(1600, 1000);
  resize(std::min(1600, room.width()), std::min(1000, room.height()));
  // Room for every column of the A-versus-B table (metric, A, B, B - A, %) beside the 3D view.
  if (auto* m = findChild<QDockWidget*>("metrics")) resizeDocks({m}, {410}, Qt::Horizontal);
  restoreGeometry(settings.value("window/geometry").toByteArray());
  // A state saved with other docks (an older version's) is not restored: the docks keep the layout above.
  restoreState(settings.value("window/state").toByteArray(), kDockLayoutVersion);
}

MainWindow::~MainWindow() {
  exports_->cancel();
  // A line edit with the focus reports its edit when it loses it: now, while the document it edits is alive,
  // not while the window's members are being destroyed under it.
  if (QWidget* focus = QApplication::focusWidget(); focus && isAncestorOf(focus)) focus->clearFocus();
}

QDockWidget* MainWindow::add_dock(const QString& title, QWidget* w, Qt::DockWidgetArea area, const char* name) {
  auto* d = new QDockWidget(title, this);
  d->setObjectName(name);  // the key of its place in the saved window state
  d->setWidget(w);
  addDockWidget(area, d);
  return d;
}

QString MainWindow::ask_path(bool save, const QString& title, const QString& filter, QString* selected) {
  const QString folder = QSettings().value("files/last_folder").toString();
  return save ? QFileDialog::getSaveFileName(this, title, folder, filter, selected)
              : QFileDialog::getOpenFileName(this, title, folder, filter, selected);
}

void MainWindow::build_views() {
  scene_ = new VtkPanel(this);
  scene_->add_scene(style_);
  setCentralWidget(scene_);
  angles_ = new VtkPanel(this);
  const ChartKind kinds[] = {ChartKind::Hip, ChartKind::Knee, ChartKind::Ankle};
  for (int i = 0; i < 3; ++i) angles_->add_chart(kinds[i], {i / 3.0, 0, (i + 1) / 3.0, 1}, style_);
  angles_->setMinimumHeight(220);
  diagram_ = new VtkPanel(this);
  diagram_->add_chart(ChartKind::GaitDiagram, {}, style_);
  // The kinetics estimated from the motion, in a tab behind the joint angles (the View menu's docks).
  kinetics_ = new VtkPanel(this);
  const ChartKind kinetic[] = {ChartKind::Grf, ChartKind::AnkleMoment, ChartKind::AnklePower, ChartKind::KneePower,
                               ChartKind::HipPower, ChartKind::HipAbductorMoment};
  // Three across and two down: the sagittal forces, moments and powers, and the frontal plane's hip moment.
  for (int i = 0; i < 6; ++i) {
    const double x = (i % 3) / 3.0, top = i < 3 ? 1.0 : 0.5;
    kinetics_->add_chart(kinetic[i], {x, top - 0.5, x + 1 / 3.0, top}, style_);
  }
  kinetics_->setMinimumHeight(220);
  com_ = new VtkPanel(this);
  com_->add_chart(ChartKind::ComVertical, {0, 0, 0.5, 1}, style_);
  com_->add_chart(ChartKind::ComTop, {0.5, 0, 1, 1}, style_);
  metrics_ = new QTableWidget(this);
  metrics_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  metrics_->verticalHeader()->setVisible(false);
  // The numbers keep their width; the metric's name takes what is left of the dock, shortened with an
  // ellipsis when the dock is narrow (its tooltip has it whole), so the last column is never cut off.
  metrics_->setTextElideMode(Qt::ElideRight);
  metrics_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  auto* a = add_dock("Joint angles over the gait cycle", angles_, Qt::BottomDockWidgetArea, "angles");
  auto* g = add_dock("Gait diagram", diagram_, Qt::BottomDockWidgetArea, "diagram");
  auto* c = add_dock("Centre of mass", com_, Qt::BottomDockWidgetArea, "com");
  splitDockWidget(a, g, Qt::Horizontal);
  splitDockWidget(g, c, Qt::Horizontal);
  resizeDocks({a, g, c}, {5, 3, 3}, Qt::Horizontal);  // three gait-cycle charts side by side need the room
  auto* k = add_dock("Kinetics (estimated from the motion)", kinetics_, Qt::BottomDockWidgetArea, "kinetics");
  tabifyDockWidget(a, k);
  a->raise();
  // With more than two subjects, the two compared are chosen above the table.
  auto* metrics_box = new QWidget(this);
  auto* metrics_layout = new QVBoxLayout(metrics_box);
  metrics_layout->setContentsMargins(0, 0, 0, 0);
  metrics_layout->setSpacing(2);
  compare_bar_ = new QWidget(metrics_box);
  auto* bar = new QHBoxLayout(compare_bar_);
  bar->setContentsMargins(4, 2, 4, 0);
  pick_a_ = new QComboBox(compare_bar_);
  pick_b_ = new QComboBox(compare_bar_);
  for (QComboBox* box : {pick_a_, pick_b_}) {
    box->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    box->setMinimumContentsLength(8);
  }
  pick_a_->setToolTip("Subject A: the table's first column");
  pick_b_->setToolTip("Subject B: the table's second column (B - A is B's value minus A's)");
  bar->addWidget(new QLabel("A", compare_bar_));
  bar->addWidget(pick_a_, 1);
  bar->addWidget(new QLabel("B", compare_bar_));
  bar->addWidget(pick_b_, 1);
  compare_bar_->hide();
  metrics_layout->addWidget(compare_bar_);
  metrics_layout->addWidget(metrics_, 1);
  auto picked = [this] {
    if (pick_a_->signalsBlocked()) return;
    choose_compared(pick_a_->currentIndex(), pick_b_->currentIndex());
  };
  connect(pick_a_, QOverload<int>::of(&QComboBox::currentIndexChanged), this, picked);
  connect(pick_b_, QOverload<int>::of(&QComboBox::currentIndexChanged), this, picked);
  add_dock("A versus B", metrics_box, Qt::RightDockWidgetArea, "metrics");
  for (VtkPanel* p : panels()) connect(p, &VtkPanel::frameShown, this, [this, p] { panel_shown(p); });
  for (VtkPanel* p : {angles_, kinetics_, diagram_, com_})
    connect(p, &VtkPanel::scrubbed, this, [this](double t) {
      play(false);
      doc_.set_time(t);
    });
}

void MainWindow::start_replot_timing(const QElapsedTimer& since) {
  replot_clock_ = since;
  replot_waiting_.clear();
  for (VtkPanel* p : panels())
    if (p->on_screen()) replot_waiting_.insert(p);
}

void MainWindow::panel_shown(VtkPanel* panel) {
  if (replot_waiting_.erase(panel) == 0 || !replot_waiting_.empty()) return;
  // Every visible panel has shown the edit.
  edit_ms_ = static_cast<double>(replot_clock_.nsecsElapsed()) / 1e6;
  statusBar()->showMessage(QString("edit to replot: %1 ms").arg(edit_ms_, 0, 'f', 1), 4000);
}

void MainWindow::build_teaching() {
  init_qt_ui_resources();
  auto* text = new QTextBrowser(this);
  text->setObjectName("teaching");
  // The teaching text is a resource (qt_ui/resources/what-changes-with-age.html), edited as HTML.
  QFile f(":/agewalk/what-changes-with-age.html");
  text->setHtml(f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll()) : QString("(the teaching text is missing)"));
  add_dock("What changes with age", text, Qt::RightDockWidgetArea, "age");
}

void MainWindow::build_transport() {
  transport_ = new TransportBar(doc_, [this] { return scene_->frames_rendered(); }, statusBar(), style_.phases, this);
  addToolBar(transport_);
  connect(transport_, &TransportBar::cameraChosen, this, [this](Camera c) {
    scene_->scene()->set_camera(c);
    redraw();
  });
  connect(transport_, &TransportBar::layoutChosen, this, [this](Layout l) {
    scene_->scene()->set_layout(l);
    redraw();
  });
  connect(transport_, &TransportBar::phasesToggled, this, [this](bool on) {
    style_.phases = on;
    apply_style();
  });
}

void MainWindow::build_menus() {
  QMenu* file = menuBar()->addMenu("&File");
  file->addAction("&Open session...", this, [this] {
    if (!maybe_save()) return;
    const QString f = ask_path(false, "Open session", "Sessions (*.agewalk.json);;All files (*)");
    if (!f.isEmpty()) open_session(f);
  }, QKeySequence::Open);
  file->addAction("&Save session as...", this, [this] { save_session_as(); }, QKeySequence::SaveAs);
  file->addAction("Add a recorded &trial (C3D)...", this, [this] {
    const QString f = ask_path(false, "Add a recorded trial", "C3D files (*.c3d *.C3D);;All files (*)");
    if (!f.isEmpty()) add_trial(f);
  });
  recent_menu_ = file->addMenu("Recent sessions");
  add_recent({});
  file->addSeparator();
  file->addAction("Export &video...", this, [this] { exports_->video_dialog(transport_->layout(), style_.body, style_.forces); });
  file->addAction("Export screens&hot...", this, [this] {
    const QString f = ask_path(true, "Screenshot", "PNG (*.png)");
    if (!f.isEmpty() && !save_screenshot(f)) show_error("Screenshot", "Could not write " + f);
  });
  file->addAction("Export &data...", this, [this] { exports_->data_dialog(); });
  file->addAction("Export s&trobe picture...", this, [this] {
    const QString f = ask_path(true, "Strobe picture: one stride, a figure every 5 % of the cycle", "PNG (*.png)");
    if (f.isEmpty()) return;
    try {
      write_strobe(doc_.study(), f.toStdString());
      statusBar()->showMessage("wrote " + f, 6000);
    } catch (const std::exception& e) {
      show_error("Strobe picture", e.what());
    }
  });
  file->addSeparator();
  file->addAction("&Quit", this, &QWidget::close, QKeySequence::Quit);
  QMenu* view = menuBar()->addMenu("&View");
  view->addAction("Side colours...", this, [this] {
    const QColor r = QColorDialog::getColor(QColor(style_.right.r, style_.right.g, style_.right.b), this, "Right side");
    if (!r.isValid()) return;
    const QColor l = QColorDialog::getColor(QColor(style_.left.r, style_.left.g, style_.left.b), this, "Left side");
    if (!l.isValid()) return;
    style_.right = {static_cast<unsigned char>(r.red()), static_cast<unsigned char>(r.green()), static_cast<unsigned char>(r.blue())};
    style_.left = {static_cast<unsigned char>(l.red()), static_cast<unsigned char>(l.green()), static_cast<unsigned char>(l.blue())};
    QSettings st;
    st.setValue("colours/right", r);
    st.setValue("colours/left", l);
    apply_style();
  });
  // How the walkers are drawn: the skeleton (what the charts measure), a solid body, or both.
  QMenu* body = view->addMenu("Body");
  auto* looks = new QActionGroup(body);
  const char* texts[] = {"Skeleton", "Solid body", "Body over the skeleton"};
  for (std::size_t i = 0; i < kBodyLookNames.size(); ++i) {
    QAction* a = body->addAction(texts[i]);
    a->setCheckable(true);
    a->setData(QString(kBodyLookNames[i]));
    a->setChecked(style_.body == static_cast<BodyLook>(i));
    looks->addAction(a);
    connect(a, &QAction::triggered, this, [this, i] { set_body_look(static_cast<BodyLook>(i)); });
  }
  body_menu_ = body;
  // Each foot's ground reaction force as an arrow, with the stance's butterfly behind it.
  view->addAction("Lifespan (model cohort)", this, [this] { show_lifespan(); });
  forces_action_ = view->addAction("Ground reaction forces");
  forces_action_->setCheckable(true);
  forces_action_->setChecked(style_.forces);
  forces_action_->setToolTip("Each foot's force on the ground, estimated from the motion: an arrow from the centre of "
                             "pressure, half a metre per body weight, and the stance's earlier vectors behind it");
  connect(forces_action_, &QAction::toggled, this, [this](bool on) { set_forces_shown(on); });
  for (QDockWidget* d : findChildren<QDockWidget*>()) view->addAction(d->toggleViewAction());
}

void MainWindow::set_body_look(BodyLook look) {
  style_.body = look;
  QSettings().setValue("view/body", QString(name(look)));
  if (body_menu_)
    for (QAction* a : body_menu_->actions()) a->setChecked(a->data().toString() == name(look));
  apply_style();
}

void MainWindow::set_forces_shown(bool on) {
  if (style_.forces == on) return;
  style_.forces = on;
  QSettings().setValue("view/forces", on);
  if (forces_action_) forces_action_->setChecked(on);
  apply_style();
}

void MainWindow::apply_style() {
  for (VtkPanel* p : {angles_, kinetics_, diagram_, com_}) p->set_style(style_);
  // The scene's colours are built with its walkers: rebuild it.
  const Layout l = scene_->scene()->layout();
  const Camera c = scene_->scene()->camera();
  scene_->add_scene(style_);
  scene_->scene()->set_layout(l);
  scene_->scene()->set_camera(c);
  scene_->scene()->set_study(doc_.study());
  redraw();
}

void MainWindow::add_recent(const QString& path) {
  QSettings st;
  QStringList recent = st.value("files/recent").toStringList();
  if (!path.isEmpty()) {
    recent.removeAll(path);
    recent.prepend(path);
    while (recent.size() > 8) recent.removeLast();
    st.setValue("files/recent", recent);
    st.setValue("files/last_folder", QFileInfo(path).absolutePath());
  }
  recent_menu_->clear();
  for (const QString& f : recent) recent_menu_->addAction(f, this, [this, f] {
      if (maybe_save()) open_session(f);
    });
}

bool MainWindow::save_session_as() {
  QString f = ask_path(true, "Save session", "Sessions (*.agewalk.json)");
  if (f.isEmpty()) return false;
  if (!f.endsWith(".agewalk.json")) f += ".agewalk.json";
  QString err;
  if (!doc_.save(f, &err)) {
    show_error("Save session", err);
    return false;
  }
  add_recent(f);
  return true;
}

bool MainWindow::maybe_save() {
  if (!doc_.modified()) return true;
  QMessageBox box(QMessageBox::Question, "Save changes?",
                  "The session has changes that are not saved. Save them before going on?",
                  QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, this);
  box.setObjectName("save-changes");
  box.setDefaultButton(QMessageBox::Save);
  switch (box.exec()) {
    case QMessageBox::Save: return save_session_as();
    case QMessageBox::Discard: return true;
    default: return false;
  }
}

bool MainWindow::add_trial(const QString& path, std::optional<int> age) {
  Subject lab;
  lab.label = doc_.free_label(QFileInfo(path).completeBaseName().toStdString());
  lab.trial = path.toStdString();
  lab.age = age ? *age : 0;  // the file's
  lab.height = 0;
  lab.sex_given = false;
  Subject model;
  model.label = doc_.free_label(lab.label + " model");
  model.match = lab.label;
  model.age = 0, model.height = 0, model.sex_given = false;
  const std::size_t room = static_cast<std::size_t>(SubjectLimits::kSubjectsMax) - doc_.session().subjects.size();
  std::vector<Subject> add = {lab};
  if (room >= 2) add.push_back(model);  // and the model of the same person, when there is room
  QString error;
  if (doc_.add_subjects(add, &error)) return true;
  // A file that says no age: ask for it, once.
  if (!age && error.contains("says no age")) {
    bool ok = false;
    const int years = QInputDialog::getInt(this, "Age of the person", QFileInfo(path).fileName() + " says no age. The person's age (years):",
                                           50, static_cast<int>(SubjectLimits::kAgeMin), static_cast<int>(SubjectLimits::kAgeMax), 1, &ok);
    if (ok) return add_trial(path, years);
    return false;
  }
  show_error("Cannot add the trial", error);
  return false;
}

bool MainWindow::open_session(const QString& path) {
  QString err;
  if (!doc_.open(path, &err)) {
    show_error("Cannot open the session", err);
    return false;
  }
  setWindowTitle("AgeWalk - " + QString::fromStdString(doc_.session().title) + "[*]");
  setWindowModified(false);
  chosen_a_ = chosen_b_ = -1;  // a new session compares its own pair first
  refresh_metrics();
  transport_->show_views(doc_.session().video.layout, doc_.session().video.camera);
  add_recent(path);
  return true;
}

void MainWindow::show_error(const QString& title, const QString& message) {
  last_error_ = message;
  auto* box = new QMessageBox(QMessageBox::Warning, title, message, QMessageBox::Ok, this);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();  // not blocking: the current state stays as it was
}

void MainWindow::refresh_after_study() {
  for (VtkPanel* p : panels()) p->set_study(doc_.study());
  subjects_->show_study();
  refresh_metrics();
  profile_editor_->refresh();
  redraw();
}

void MainWindow::refresh_metrics() {
  const auto& s = doc_.study().subjects;
  if (s.size() < 2) {
    // Nothing to compare: said in the table, rather than an empty one (or the last session's numbers).
    metrics_->clear();
    metrics_->setColumnCount(1);
    metrics_->setRowCount(1);
    metrics_->setHorizontalHeaderLabels({"A versus B"});
    auto* item = new QTableWidgetItem("Needs two subjects: \"Add subject\" in the Subjects panel");
    item->setToolTip("The table sets the first two subjects' metrics side by side, with their difference");
    metrics_->setItem(0, 0, item);
    metrics_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
    return;
  }
  const std::pair<int, int> pair = compared();
  const SubjectResult &A = s[static_cast<std::size_t>(pair.first)], &B = s[static_cast<std::size_t>(pair.second)];
  // The choosers, with three or four subjects: the labels as the legends give them.
  compare_bar_->setVisible(s.size() > 2);
  if (s.size() > 2) {
    const QSignalBlocker block_a(pick_a_), block_b(pick_b_);
    for (QComboBox* box : {pick_a_, pick_b_}) {
      box->clear();
      for (const SubjectResult& r : s) box->addItem(QString::fromStdString(short_label(r.subject.subject.label, kLegendLabel)));
    }
    pick_a_->setCurrentIndex(pair.first);
    pick_b_->setCurrentIndex(pair.second);
  }
  const std::vector<MetricDifference> rows = compare(A.metrics, B.metrics);
  metrics_->clear();
  metrics_->setColumnCount(5);
  metrics_->setRowCount(static_cast<int>(rows.size()));
  metrics_->setHorizontalHeaderLabels({"metric", QString::fromStdString(short_label(A.subject.subject.label, kLegendLabel)),
                                       QString::fromStdString(short_label(B.subject.subject.label, kLegendLabel)), "B - A", "%"});
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const MetricDifference& m = rows[r];
    const MetricInfo* info = find_metric(m.name);
    const QString tip = QString::fromStdString(m.name + " (" + m.unit + ")") +
                        (info ? QString(": ") + QString::fromUtf8(info->description) : QString());
    auto set = [&](int c, const QString& text) {
      auto* item = new QTableWidgetItem(text);
      item->setToolTip(tip);
      if (c > 0) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      metrics_->setItem(static_cast<int>(r), c, item);
    };
    auto number = [&](double v, bool sign = false) {
      return info ? QString::fromStdString(format_metric(*info, v, sign)) : QString::number(v, 'f', 1);
    };
    set(0, QString::fromStdString(m.name + " (" + m.unit + ")"));
    set(1, number(m.a));
    set(2, number(m.b));
    set(3, number(m.difference, true));
    set(4, std::isnan(m.percent) ? QString("-") : QString::number(m.percent, 'f', 1));
  }
  QHeaderView* header = metrics_->horizontalHeader();
  header->setMinimumSectionSize(40);
  header->setSectionResizeMode(0, QHeaderView::Stretch);
  for (int c = 1; c < 5; ++c) header->setSectionResizeMode(c, QHeaderView::ResizeToContents);
}

std::pair<int, int> MainWindow::compared() const {
  const int n = static_cast<int>(doc_.study().subjects.size());
  if (chosen_a_ >= 0 && chosen_b_ >= 0 && chosen_a_ < n && chosen_b_ < n && chosen_a_ != chosen_b_) return {chosen_a_, chosen_b_};
  const ComparedPair pair = compared_pair(doc_.study());
  return {static_cast<int>(pair.a), static_cast<int>(pair.b)};
}

void MainWindow::choose_compared(int a, int b) {
  const int n = static_cast<int>(doc_.study().subjects.size());
  if (a < 0 || b < 0 || a >= n || b >= n) return;
  if (a == b) {
    // The same subject twice: B moves to another one, the next after A.
    b = (a + 1) % n;
  }
  chosen_a_ = a;
  chosen_b_ = b;
  refresh_metrics();
}

std::vector<VtkPanel*> MainWindow::panels() const {
  std::vector<VtkPanel*> out = {scene_, angles_, diagram_, com_, kinetics_};
  if (lifespan_) out.push_back(lifespan_);
  return out;
}

void MainWindow::show_lifespan() {
  // Made when first asked for, in a window of its own (its cohort walks then, about a second), so that the
  // default layout stays as it is.
  if (!lifespan_) {
    lifespan_ = new VtkPanel(this);
    lifespan_->add_chart(ChartKind::Lifespan, {}, style_);
    lifespan_->setMinimumSize(480, 300);
    connect(lifespan_, &VtkPanel::frameShown, this, [this] { panel_shown(lifespan_); });
    auto* dock = new QDockWidget("Lifespan (model cohort)", this);
    dock->setObjectName("lifespan");
    dock->setWidget(lifespan_);
    addDockWidget(Qt::RightDockWidgetArea, dock);
    dock->setFloating(true);
    dock->resize(720, 440);
    lifespan_->set_study(doc_.study());
  }
  lifespan_->parentWidget()->show();
  lifespan_->parentWidget()->raise();
  lifespan_->show_time(doc_.time());
}

void MainWindow::redraw() { on_time(doc_.time()); }

void MainWindow::on_time(double t) {
  for (VtkPanel* p : panels()) p->show_time(t);
  transport_->show_time(t);
}

void MainWindow::play(bool on) { transport_->play(on); }
bool MainWindow::playing() const { return transport_->playing(); }
void MainWindow::set_unpaced(bool on) { transport_->set_unpaced(on); }
void MainWindow::set_playback_speed(double x) { transport_->set_playback_speed(x); }
double MainWindow::measured_fps() const { return transport_->measured_fps(); }
int MainWindow::playback_ticks() const { return transport_->ticks(); }

void MainWindow::step_frames(int n) {
  play(false);
  doc_.step_frames(n);
}

void MainWindow::step_stride(int n) {
  play(false);
  doc_.step_strides(n);
}

bool MainWindow::save_screenshot(const QString& path) {
  redraw();
  QApplication::processEvents();
  const QImage img = grab().toImage();
  QSaveFile f(path);  // a temporary file, renamed on commit
  if (!f.open(QIODevice::WriteOnly) || !img.save(&f, "PNG")) return false;
  return f.commit();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* e) {
  if (e->mimeData()->hasUrls()) e->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* e) {
  for (const QUrl& u : e->mimeData()->urls()) {
    const QString f = u.toLocalFile();
    if (f.endsWith(".agewalk.json")) {
      if (maybe_save()) open_session(f);
    } else if (f.endsWith(".c3d", Qt::CaseInsensitive)) {
      add_trial(f);
    } else if (f.endsWith(".gait.json")) {
      const int i = std::max(0, profile_editor_->subject_box()->currentIndex());
      try {
        doc_.set_profile(static_cast<std::size_t>(i), Profile::load(f.toStdString()));
      } catch (const std::exception& ex) {
        show_error("Gait file", ex.what());
      }
    }
  }
}

void MainWindow::resizeEvent(QResizeEvent* e) {
  QMainWindow::resizeEvent(e);
  constexpr int kStackedHeight = 950;  // px: one subject's controls above a usable profile table
  const bool compact = height() < kStackedHeight;
  if (compact == compact_left_) return;
  auto* subjects = findChild<QDockWidget*>("subjects");
  auto* profile = findChild<QDockWidget*>("profile");
  if (!subjects || !profile || subjects->isFloating() || profile->isFloating()) return;
  compact_left_ = compact;
  if (compact) {
    tabifyDockWidget(subjects, profile);
    subjects->raise();
  } else {
    splitDockWidget(subjects, profile, Qt::Vertical);
  }
}

void MainWindow::closeEvent(QCloseEvent* e) {
  if (!maybe_save()) {
    e->ignore();
    return;
  }
  QSettings st;
  st.setValue("window/geometry", saveGeometry());
  st.setValue("window/state", saveState(kDockLayoutVersion));
  exports_->cancel();
  QMainWindow::closeEvent(e);
}

}  // namespace agewalk
