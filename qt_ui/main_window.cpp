#include "qt_ui/main_window.h"

#include "analysis/export.h"
#include "analysis/export_study.h"
#include "analysis/metric_table.h"
#include "engine/atomic_file.h"
#include "engine/error.h"
#include "qt_ui/vtk_panel.h"
#include "viz/renderer.h"
#include "viz/video.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QCloseEvent>
#include <QColorDialog>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QDragEnterEvent>
#include <QElapsedTimer>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QPainter>
#include <QProgressDialog>
#include <QPushButton>
#include <QSaveFile>
#include <QScrollArea>
#include <QSettings>
#include <QSignalBlocker>
#include <QSlider>
#include <QSpinBox>
#include <QStatusBar>
#include <QTableWidget>
#include <QTextBrowser>
#include <QThread>
#include <QScreen>
#include <QTimer>
#include <QToolBar>
#include <QToolButton>
#include <QVBoxLayout>

#include <cmath>

// The library's resources (the teaching text): a static library's resources are registered by hand.
static void init_qt_ui_resources() { Q_INIT_RESOURCE(qt_ui); }

namespace agewalk {

namespace {




}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle("AgeWalk[*]");
  setAcceptDrops(true);
  setDockNestingEnabled(true);
  exports_ = new ExportController(
      this, doc_, [this](bool save, const QString& title, const QString& filter, QString* selected) {
        return ask_path(save, title, filter, selected);
      },
      [this](const QString& title, const QString& message) { show_error(title, message); });
  QSettings settings;
  style_.font_px = 12;
  if (settings.contains("colours/right")) {
    const QColor r = settings.value("colours/right").value<QColor>(), l = settings.value("colours/left").value<QColor>();
    style_.right = {static_cast<unsigned char>(r.red()), static_cast<unsigned char>(r.green()), static_cast<unsigned char>(r.blue())};
    style_.left = {static_cast<unsigned char>(l.red()), static_cast<unsigned char>(l.green()), static_cast<unsigned char>(l.blue())};
  }
  style_.phases = settings.value("view/phases", false).toBool();
  build_views();
  build_subjects_panel();
  profile_editor_ = new ProfileEditor(
      doc_, style_,
      {[this](bool save, const QString& title, const QString& filter, QString* selected) {
         return ask_path(save, title, filter, selected);
       },
       [this](const QString& title, const QString& message) { show_error(title, message); },
       [this](const QElapsedTimer& since) { start_replot_timing(since); }},
      this);
  add_dock("Profile editor", profile_editor_, Qt::LeftDockWidgetArea, "profile");
  build_teaching();
  build_transport();
  build_menus();
  // Made now: a status bar that appeared with the first message would shrink every view under it then.
  statusBar()->showMessage("Drag an age slider: the walker and every plot follow", 8000);
  timer_ = new QTimer(this);
  timer_->setTimerType(Qt::PreciseTimer);
  timer_->setInterval(0);
  connect(timer_, &QTimer::timeout, this, &MainWindow::tick);
  connect(&doc_, &Document::studyChanged, this, &MainWindow::refresh_after_study);
  connect(&doc_, &Document::sessionReplaced, this, &MainWindow::rebuild_subject_rows);
  connect(&doc_, &Document::timeChanged, this, &MainWindow::on_time);
  // The title shows '*' while the session has unsaved changes.
  connect(&doc_, &Document::modifiedChanged, this, [this](bool m) { setWindowModified(m); });
  resize(1600, 1000);
  // Room for every column of the A-versus-B table (metric, A, B, B - A, %) beside the 3D view.
  if (auto* m = findChild<QDockWidget*>("metrics")) resizeDocks({m}, {410}, Qt::Horizontal);
  restoreGeometry(settings.value("window/geometry").toByteArray());
  restoreState(settings.value("window/state").toByteArray());
}

MainWindow::~MainWindow() { exports_->cancel(); }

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
  com_ = new VtkPanel(this);
  com_->add_chart(ChartKind::ComVertical, {0, 0, 0.5, 1}, style_);
  com_->add_chart(ChartKind::ComTop, {0.5, 0, 1, 1}, style_);
  metrics_ = new QTableWidget(this);
  metrics_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  metrics_->verticalHeader()->setVisible(false);
  auto* a = add_dock("Joint angles over the gait cycle", angles_, Qt::BottomDockWidgetArea, "angles");
  auto* g = add_dock("Gait diagram", diagram_, Qt::BottomDockWidgetArea, "diagram");
  auto* c = add_dock("Centre of mass", com_, Qt::BottomDockWidgetArea, "com");
  splitDockWidget(a, g, Qt::Horizontal);
  splitDockWidget(g, c, Qt::Horizontal);
  resizeDocks({a, g, c}, {5, 3, 3}, Qt::Horizontal);  // three gait-cycle charts side by side need the room
  add_dock("A versus B", metrics_, Qt::RightDockWidgetArea, "metrics");
  for (VtkPanel* p : panels()) connect(p, &VtkPanel::frameShown, this, [this, p] { panel_shown(p); });
  for (VtkPanel* p : {angles_, diagram_, com_})
    connect(p, &VtkPanel::scrubbed, this, [this](double t) {
      play(false);
      doc_.set_time(t);
    });
}

void MainWindow::build_subjects_panel() {
  subjects_widget_ = new QWidget(this);
  auto* v = new QVBoxLayout(subjects_widget_);
  auto* form = new QFormLayout;
  pattern_box_ = new QComboBox;
  pattern_box_->addItems({"normative", "classic"});
  pattern_box_->setToolTip("Walking pattern: normative (fitted to Winter's and Fukuchi's data) or classic (Boulic 1990)");
  law_box_ = new QComboBox;
  law_box_->addItems({"bohannon-andrews-2011", "imms-edholm-1981"});
  law_box_->setToolTip("Speed law giving each subject's preferred speed from age and sex");
  auto* matched_row = new QHBoxLayout;
  matched_ = new QCheckBox("speed-matched at");
  matched_->setToolTip("Walk every subject at one speed, separating the effect of age from that of speed");
  matched_speed_ = new QDoubleSpinBox;
  matched_speed_->setRange(SubjectLimits::kSpeedMin, SubjectLimits::kSpeedMax);
  matched_speed_->setSingleStep(0.05);
  matched_speed_->setValue(1.2);
  matched_speed_->setSuffix(" m/s");
  matched_row->addWidget(matched_);
  matched_row->addWidget(matched_speed_);
  form->addRow("Pattern", pattern_box_);
  form->addRow("Speed law", law_box_);
  form->addRow(matched_row);
  v->addLayout(form);
  subject_rows_ = new QVBoxLayout;
  v->addLayout(subject_rows_);
  auto* buttons = new QHBoxLayout;
  auto* add = new QPushButton("Add subject");
  auto* remove = new QPushButton("Remove last");
  buttons->addWidget(add);
  buttons->addWidget(remove);
  v->addLayout(buttons);
  v->addStretch();
  connect(add, &QPushButton::clicked, this, [this] { doc_.add_subject(); });
  connect(remove, &QPushButton::clicked, this, [this] { doc_.remove_subject(doc_.session().subjects.size() - 1); });
  auto session_edit = [this] {
    if (updating_) return;
    Session& s = doc_.edit_session();
    s.pattern = pattern_box_->currentText().toStdString();
    s.speed_law = law_box_->currentText().toStdString();
    s.match_speed = matched_->isChecked() ? std::optional<double>(matched_speed_->value()) : std::nullopt;
    doc_.session_changed();
  };
  connect(pattern_box_, &QComboBox::currentTextChanged, this, session_edit);
  connect(law_box_, &QComboBox::currentTextChanged, this, session_edit);
  connect(matched_, &QCheckBox::toggled, this, session_edit);
  connect(matched_speed_, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this, session_edit] {
    if (matched_->isChecked()) session_edit();
  });
  auto* scroll = new QScrollArea;
  scroll->setWidget(subjects_widget_);
  scroll->setWidgetResizable(true);
  add_dock("Subjects", scroll, Qt::LeftDockWidgetArea, "subjects");
}

void MainWindow::rebuild_subject_rows() {
  updating_ = true;
  while (QLayoutItem* item = subject_rows_->takeAt(0)) {
    delete item->widget();
    delete item;
  }
  age_boxes_.clear();
  speed_boxes_.clear();
  const Session& s = doc_.session();
  pattern_box_->setCurrentText(QString::fromStdString(s.pattern));
  law_box_->setCurrentText(QString::fromStdString(s.speed_law));
  matched_->setChecked(s.match_speed.has_value());
  if (s.match_speed) matched_speed_->setValue(*s.match_speed);
  for (std::size_t i = 0; i < s.subjects.size(); ++i) {
    const Subject& sub = s.subjects[i];
    const Colour c = style_.subjects[i % style_.subjects.size()];
    auto* box = new QGroupBox;
    box->setStyleSheet(QString("QGroupBox { border: 2px solid rgb(%1,%2,%3); margin-top: 4px; }").arg(c.r).arg(c.g).arg(c.b));
    auto* f = new QFormLayout(box);
    auto* label = new QLineEdit(QString::fromStdString(sub.label));
    auto* age_row = new QHBoxLayout;
    auto* slider = new QSlider(Qt::Horizontal);
    using L = SubjectLimits;
    slider->setRange(static_cast<int>(L::kAgeMin), static_cast<int>(L::kAgeMax));
    auto* age = new QSpinBox;
    age->setRange(static_cast<int>(L::kAgeMin), static_cast<int>(L::kAgeMax));
    age->setSuffix(" years");
    age->setToolTip(QString("Age (%1-%2 years, adults): the age model interpolates the stage profiles; the speed law gives "
                            "the preferred speed").arg(L::kAgeMin).arg(L::kAgeMax));
    slider->setValue(static_cast<int>(std::lround(sub.age)));
    age->setValue(static_cast<int>(std::lround(sub.age)));
    age_row->addWidget(slider);
    age_row->addWidget(age);
    auto* sex = new QComboBox;
    sex->addItems({"female", "male"});
    sex->setCurrentIndex(sub.sex == Sex::Male ? 1 : 0);
    auto* height = new QDoubleSpinBox;
    height->setRange(L::kHeightMin, L::kHeightMax);
    height->setSingleStep(0.01);
    height->setSuffix(" m");
    height->setValue(sub.height);
    height->setToolTip("Body height (m): segment lengths follow Winter's proportions");
    auto* speed_row = new QHBoxLayout;
    auto* preferred = new QCheckBox("preferred");
    preferred->setToolTip("Walk at the speed law's preferred speed for this age and sex");
    auto* speed = new QDoubleSpinBox;
    speed->setRange(L::kSpeedMin, L::kSpeedMax);
    speed->setSingleStep(0.05);
    speed->setSuffix(" m/s");
    preferred->setChecked(sub.speed.kind == SpeedSpec::Kind::Preferred);
    speed->setValue(sub.speed.kind == SpeedSpec::Kind::Value ? sub.speed.value : doc_.study().subjects.size() > i
                                                                                       ? doc_.study().subjects[i].subject.preferred_speed
                                                                                       : 1.2);
    speed->setEnabled(!preferred->isChecked());
    speed_row->addWidget(preferred);
    speed_row->addWidget(speed);
    auto* gait_row = new QHBoxLayout;
    auto* gait = new QLineEdit(QString::fromStdString(sub.gait));
    gait->setPlaceholderText("age profile");
    gait->setToolTip("A gait file or built-in profile replacing the age profile; empty for the age model");
    auto* browse = new QToolButton;
    browse->setText("...");
    gait_row->addWidget(gait);
    gait_row->addWidget(browse);
    f->addRow("Label", label);
    f->addRow("Age", age_row);
    f->addRow("Sex", sex);
    f->addRow("Height", height);
    f->addRow("Speed", speed_row);
    f->addRow("Gait file", gait_row);
    subject_rows_->addWidget(box);
    age_boxes_.push_back(age);
    speed_boxes_.push_back(speed);
    auto edited = [this, i] {
      if (!updating_) {
        QElapsedTimer edit;
        edit.start();
        start_replot_timing(edit);
        doc_.subject_changed(i);
      }
    };
    connect(slider, &QSlider::valueChanged, age, &QSpinBox::setValue);
    connect(age, qOverload<int>(&QSpinBox::valueChanged), slider, &QSlider::setValue);
    connect(age, qOverload<int>(&QSpinBox::valueChanged), this, [this, i, edited](int v) {
      doc_.subject(i).age = v;
      edited();  // the gait morphs while the slider moves
    });
    connect(label, &QLineEdit::editingFinished, this, [this, i, label, edited] {
      doc_.subject(i).label = label->text().toStdString();
      edited();
    });
    connect(sex, qOverload<int>(&QComboBox::currentIndexChanged), this, [this, i, edited](int k) {
      doc_.subject(i).sex = k == 1 ? Sex::Male : Sex::Female;
      edited();
    });
    connect(height, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this, i, edited](double h) {
      doc_.subject(i).height = h;
      edited();
    });
    auto speed_edit = [this, i, preferred, speed, edited] {
      speed->setEnabled(!preferred->isChecked());
      SpeedSpec& sp = doc_.subject(i).speed;
      sp.kind = preferred->isChecked() ? SpeedSpec::Kind::Preferred : SpeedSpec::Kind::Value;
      sp.value = speed->value();
      edited();
    };
    connect(preferred, &QCheckBox::toggled, this, speed_edit);
    connect(speed, qOverload<double>(&QDoubleSpinBox::valueChanged), this, speed_edit);
    auto gait_edit = [this, i, gait, edited] {
      const std::string old = doc_.subject(i).gait;
      doc_.subject(i).gait = gait->text().toStdString();
      try {
        edited();
      } catch (const std::exception& e) {
        doc_.subject(i).gait = old;
        gait->setText(QString::fromStdString(old));
        show_error("Gait file", e.what());
      }
    };
    connect(gait, &QLineEdit::editingFinished, this, gait_edit);
    connect(browse, &QToolButton::clicked, this, [this, gait, gait_edit] {
      const QString file = ask_path(false, "Gait file", "Gait files (*.gait.json);;All files (*)");
      if (file.isEmpty()) return;
      QSettings().setValue("files/last_folder", QFileInfo(file).absolutePath());
      gait->setText(file);
      gait_edit();
    });
  }
  updating_ = false;
  profile_editor_->refresh();
}

void MainWindow::start_replot_timing(const QElapsedTimer& since) {
  replot_clock_ = since;
  replot_waiting_.clear();
  for (VtkPanel* p : panels())
    if (p->isVisible()) replot_waiting_.insert(p);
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
  auto* bar = addToolBar("Transport");
  bar->setObjectName("transport");
  auto* play_action = bar->addAction("Play/Pause");
  play_action->setShortcut(Qt::Key_Space);
  play_action->setToolTip("Play or pause (space)");
  play_action->setShortcutContext(Qt::ApplicationShortcut);  // text fields still claim their keys
  connect(play_action, &QAction::triggered, this, [this] { play(!playing()); });
  auto* back = bar->addAction("<");
  back->setShortcut(Qt::Key_Left);
  back->setToolTip("Step back one frame (left arrow)");
  back->setShortcutContext(Qt::ApplicationShortcut);  // text fields still claim their keys
  connect(back, &QAction::triggered, this, [this] { step_frames(-1); });
  auto* fwd = bar->addAction(">");
  fwd->setShortcut(Qt::Key_Right);
  fwd->setToolTip("Step forward one frame (right arrow)");
  fwd->setShortcutContext(Qt::ApplicationShortcut);  // text fields still claim their keys
  connect(fwd, &QAction::triggered, this, [this] { step_frames(1); });
  auto* sback = bar->addAction("<< stride");
  sback->setShortcut(Qt::SHIFT | Qt::Key_Left);
  sback->setShortcutContext(Qt::ApplicationShortcut);  // text fields still claim their keys
  connect(sback, &QAction::triggered, this, [this] { step_stride(-1); });
  auto* sfwd = bar->addAction("stride >>");
  sfwd->setShortcut(Qt::SHIFT | Qt::Key_Right);
  sfwd->setShortcutContext(Qt::ApplicationShortcut);  // text fields still claim their keys
  connect(sfwd, &QAction::triggered, this, [this] { step_stride(1); });
  loop_ = new QCheckBox("loop");
  loop_->setChecked(true);
  bar->addWidget(loop_);
  speed_box_ = new QComboBox;
  for (double x : {0.1, 0.25, 0.5, 1.0, 1.5, 2.0}) speed_box_->addItem(QString("%1x").arg(x), x);
  speed_box_->setCurrentIndex(3);
  speed_box_->setToolTip("Playback speed (slow motion below 1x)");
  connect(speed_box_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] { playback_speed_ = speed_box_->currentData().toDouble(); });
  bar->addWidget(speed_box_);
  time_slider_ = new QSlider(Qt::Horizontal);
  time_slider_->setRange(0, 10000);
  time_slider_->setMinimumWidth(300);
  connect(time_slider_, &QSlider::sliderMoved, this, [this](int v) { doc_.set_time(v / 10000.0 * doc_.duration()); });
  bar->addWidget(time_slider_);
  time_label_ = new QLabel("0.00 s");
  time_label_->setMinimumWidth(120);
  bar->addWidget(time_label_);
  bar->addSeparator();
  camera_box_ = new QComboBox;
  for (const char* n : kCameraNames) camera_box_->addItem(n);
  camera_box_->setToolTip("Camera preset");
  connect(camera_box_, &QComboBox::currentTextChanged, this, [this](const QString& n) {
    scene_->scene()->set_camera(parse_camera(n.toStdString()));
    redraw();
  });
  layout_box_ = new QComboBox;
  for (const char* n : kLayoutNames) layout_box_->addItem(n);
  layout_box_->setToolTip("How the subjects share the 3D view");
  connect(layout_box_, &QComboBox::currentTextChanged, this, [this](const QString& n) {
    scene_->scene()->set_layout(parse_layout(n.toStdString()));
    redraw();
  });
  bar->addWidget(camera_box_);
  bar->addWidget(layout_box_);
  auto* phases = bar->addAction("Gait phases");
  phases->setCheckable(true);
  phases->setChecked(style_.phases);
  phases->setToolTip("Label the gait phases (loading response ... terminal swing) behind the gait-cycle charts");
  connect(phases, &QAction::toggled, this, [this](bool on) {
    style_.phases = on;
    QSettings().setValue("view/phases", on);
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
  recent_menu_ = file->addMenu("Recent sessions");
  add_recent({});
  file->addSeparator();
  file->addAction("Export &video...", this, [this] { exports_->video_dialog(parse_layout(layout_box_->currentText().toStdString())); });
  file->addAction("Export screens&hot...", this, [this] {
    const QString f = ask_path(true, "Screenshot", "PNG (*.png)");
    if (!f.isEmpty() && !save_screenshot(f)) show_error("Screenshot", "Could not write " + f);
  });
  file->addAction("Export &data...", this, [this] { exports_->data_dialog(); });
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
  for (QDockWidget* d : findChildren<QDockWidget*>()) view->addAction(d->toggleViewAction());
}

void MainWindow::apply_style() {
  for (VtkPanel* p : {angles_, diagram_, com_}) p->set_style(style_);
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

bool MainWindow::open_session(const QString& path) {
  QString err;
  if (!doc_.open(path, &err)) {
    show_error("Cannot open the session", err);
    return false;
  }
  setWindowTitle("AgeWalk - " + QString::fromStdString(doc_.session().title) + "[*]");
  setWindowModified(false);
  layout_box_->setCurrentText(QString::fromStdString(doc_.session().video.layout));
  camera_box_->setCurrentText(QString::fromStdString(doc_.session().video.camera));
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
  for (VtkPanel* p : {scene_, angles_, diagram_, com_}) p->set_study(doc_.study());
  // A subject at its preferred speed shows that speed (the speed law's, for its age and sex now).
  const bool was = updating_;
  updating_ = true;
  const auto& st = doc_.study().subjects;
  for (std::size_t i = 0; i < speed_boxes_.size() && i < st.size(); ++i)
    if (!speed_boxes_[i]->isEnabled() && st[i].subject.preferred_speed > 0) {
      const QSignalBlocker quiet(speed_boxes_[i]);
      speed_boxes_[i]->setValue(st[i].subject.preferred_speed);
    }
  updating_ = was;
  refresh_metrics();
  profile_editor_->refresh();
  redraw();
}

void MainWindow::refresh_metrics() {
  const auto& s = doc_.study().subjects;
  if (s.size() < 2) return;
  const std::vector<MetricDifference> rows = compare(s[0].metrics, s[1].metrics);
  metrics_->clear();
  metrics_->setColumnCount(5);
  metrics_->setRowCount(static_cast<int>(rows.size()));
  metrics_->setHorizontalHeaderLabels({"metric", QString::fromStdString(s[0].subject.subject.label),
                                       QString::fromStdString(s[1].subject.subject.label), "B - A", "%"});
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const MetricDifference& m = rows[r];
    const MetricInfo* info = find_metric(m.name);
    const QString tip = info ? QString::fromUtf8(info->description) : QString();
    auto set = [&](int c, const QString& text) {
      auto* item = new QTableWidgetItem(text);
      item->setToolTip(tip);
      if (c > 0) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      metrics_->setItem(static_cast<int>(r), c, item);
    };
    const int dp = info ? info->decimals : 1;
    set(0, QString::fromStdString(m.name + " (" + m.unit + ")"));
    set(1, QString::number(m.a, 'f', dp));
    set(2, QString::number(m.b, 'f', dp));
    set(3, QString::number(m.difference, 'f', dp));
    set(4, std::isnan(m.percent) ? QString("-") : QString::number(m.percent, 'f', 1));
  }
  metrics_->resizeColumnsToContents();
}

std::vector<VtkPanel*> MainWindow::panels() const { return {scene_, angles_, diagram_, com_}; }

QSpinBox* MainWindow::age_box(std::size_t i) const { return i < age_boxes_.size() ? age_boxes_[i] : nullptr; }
QDoubleSpinBox* MainWindow::speed_box(std::size_t i) const { return i < speed_boxes_.size() ? speed_boxes_[i] : nullptr; }

void MainWindow::redraw() { on_time(doc_.time()); }

void MainWindow::on_time(double t) {
  for (VtkPanel* p : {scene_, angles_, diagram_, com_}) p->show_time(t);
  const double d = doc_.duration();
  // While playing, the slider and the label follow at 10 Hz.
  if (playing() && slider_clock_.isValid() && slider_clock_.elapsed() < 100) return;
  slider_clock_.start();
  time_slider_->blockSignals(true);
  time_slider_->setValue(d > 0 ? static_cast<int>(std::lround(t / d * 10000)) : 0);
  time_slider_->blockSignals(false);
  time_label_->setText(QString("%1 / %2 s").arg(t, 0, 'f', 2).arg(d, 0, 'f', 1));
}

void MainWindow::play(bool on) {
  if (on == playing()) return;
  if (on) {
    last_tick_ns_ = 0;
    fps_frames_ = scene_->frames_rendered();
    fps_ticks_ = 0;
    fps_since_ns_ = 0;
    // A frame per refresh of the screen (drawing more would not be seen), or as fast as it goes.
    const double hz = screen() && screen()->refreshRate() > 1 ? screen()->refreshRate() : 60.0;
    timer_->setInterval(unpaced_ ? 0 : static_cast<int>(1000.0 / hz));
    timer_->start();
  } else {
    timer_->stop();
    // The playback rate is no longer true once paused.
    if (statusBar()->currentMessage().startsWith("playback")) statusBar()->showMessage("paused", 3000);
  }
}

bool MainWindow::playing() const { return timer_->isActive(); }

void MainWindow::tick() {
  if (!tick_clock_.isValid()) tick_clock_.start();
  const qint64 now = tick_clock_.nsecsElapsed();
  if (last_tick_ns_ == 0) {
    last_tick_ns_ = now;
    fps_since_ns_ = now;
    fps_shown_ns_ = now;
  }
  const double dt = static_cast<double>(now - last_tick_ns_) / 1e9;
  last_tick_ns_ = now;
  double t = doc_.time() + dt * playback_speed_;
  if (t > doc_.duration()) {
    if (loop_->isChecked()) {
      t = 0;
    } else {
      t = doc_.duration();
      play(false);
    }
  }
  doc_.set_time(t);
  // Frames per second since playback started: pictures of the 3D view shown, not ticks.
  const int shown = scene_->frames_rendered() - fps_frames_;
  if (now > fps_since_ns_) fps_ = shown / (static_cast<double>(now - fps_since_ns_) / 1e9);
  ++fps_ticks_;
  // Said twice a second of wall time, however slowly the frames come.
  if (now - fps_shown_ns_ >= 500000000) {
    fps_shown_ns_ = now;
    statusBar()->showMessage(QString("playback %1 frames/s").arg(fps_, 0, 'f', 1));
  }
}

void MainWindow::set_playback_speed(double x) {
  playback_speed_ = x;
  for (int i = 0; i < speed_box_->count(); ++i)
    if (std::fabs(speed_box_->itemData(i).toDouble() - x) < 1e-9) speed_box_->setCurrentIndex(i);
}

void MainWindow::step_frames(int n) {
  play(false);
  const auto& s = doc_.study().subjects;
  doc_.set_time(doc_.time() + n / (s.empty() ? 100.0 : s[0].trial.rate));  // a frame of the trials
}

void MainWindow::step_stride(int n) {
  play(false);
  const auto& s = doc_.study().subjects;
  const double stride = s.empty() ? 1.0 : s[0].metrics.stride_time_s;
  doc_.set_time(doc_.time() + n * stride);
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

void MainWindow::closeEvent(QCloseEvent* e) {
  if (!maybe_save()) {
    e->ignore();
    return;
  }
  QSettings st;
  st.setValue("window/geometry", saveGeometry());
  st.setValue("window/state", saveState());
  exports_->cancel();
  QMainWindow::closeEvent(e);
}

}  // namespace agewalk
