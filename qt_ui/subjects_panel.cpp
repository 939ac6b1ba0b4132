#include "qt_ui/subjects_panel.h"

#include "analysis/session.h"
#include "engine/pattern.h"
#include "engine/speed_law.h"
#include "qt_ui/document.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTimer>
#include <QSettings>
#include <QSignalBlocker>
#include <QSlider>
#include <QSpinBox>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace agewalk {

SubjectsPanel::SubjectsPanel(Document& doc, const Style& style, PanelHooks hooks, QWidget* parent)
    : DocumentPanel(doc, style, std::move(hooks), parent) {
  auto* v = new QVBoxLayout(this);
  auto* form = new QFormLayout;
  pattern_box_ = new QComboBox;
  for (const std::string& n : Pattern::builtin_names()) pattern_box_->addItem(QString::fromStdString(n));
  pattern_box_->setToolTip("Walking pattern: normative (fitted to Winter's and Fukuchi's data) or classic (Boulic 1990)");
  law_box_ = new QComboBox;
  for (const std::string& n : SpeedLaw::builtin_names()) law_box_->addItem(QString::fromStdString(n));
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
  rows_ = new QVBoxLayout;
  v->addLayout(rows_);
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
    const std::string old_pattern = s.pattern, old_law = s.speed_law;
    const std::optional<double> old_match = s.match_speed;
    s.pattern = pattern_box_->currentText().toStdString();
    s.speed_law = law_box_->currentText().toStdString();
    s.match_speed = matched_->isChecked() ? std::optional<double>(matched_speed_->value()) : std::nullopt;
    try {
      doc_.session_changed();
    } catch (const std::exception& e) {
      // (A subject's gait that the new pattern would bend beyond a body's range, or a matched speed a subject
      // cannot walk at, say.) The session keeps what it had, and the boxes show it.
      s.pattern = old_pattern, s.speed_law = old_law, s.match_speed = old_match;
      try {
        doc_.session_changed();
      } catch (const std::exception&) {
        // What it had walked before; nothing else to go back to.
      }
      const QSignalBlocker b1(pattern_box_), b2(law_box_), b3(matched_), b4(matched_speed_);
      pattern_box_->setCurrentText(QString::fromStdString(old_pattern));
      law_box_->setCurrentText(QString::fromStdString(old_law));
      matched_->setChecked(old_match.has_value());
      if (old_match) matched_speed_->setValue(*old_match);
      if (hooks_.show_error) hooks_.show_error("Session", e.what());
    }
  };
  connect(pattern_box_, &QComboBox::currentTextChanged, this, session_edit);
  connect(law_box_, &QComboBox::currentTextChanged, this, session_edit);
  connect(matched_, &QCheckBox::toggled, this, session_edit);
  connect(matched_speed_, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this, session_edit] {
    if (matched_->isChecked()) session_edit();
  });
}

void SubjectsPanel::rebuild() {
  updating_ = true;
  while (QLayoutItem* item = rows_->takeAt(0)) {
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
  for (std::size_t i = 0; i < s.subjects.size(); ++i) add_row(i);
  updating_ = false;
}

void SubjectsPanel::add_row(std::size_t i) {
  const Session& s = doc_.session();
  // A recorded trial, or a model matched to one, shows the person as the study resolved it (the file's or the
  // session's values), not to be edited here: they are the trial's.
  const bool from_trial = !s.subjects[i].trial.empty() || !s.subjects[i].match.empty();
  const SubjectResult* result = doc_.study().subjects.size() > i ? &doc_.study().subjects[i] : nullptr;
  const Subject& sub = from_trial && result ? result->subject.subject : s.subjects[i];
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
  if (sub.speed.kind == SpeedSpec::Kind::Ramp) {
    // A ramp (set in the session file) is shown as such, not as one speed; the box stays off so that no edit
    // replaces it by accident (ticking "preferred" does, on purpose).
    char text[64];
    // Short, so that the subject card keeps its width (the tooltip and the 3D label say it is a ramp).
    std::snprintf(text, sizeof text, "%.1f-%.1f m/s", sub.speed.from, sub.speed.to);
    speed->setRange(0.0, L::kSpeedMax);
    speed->setSpecialValueText(text);
    speed->setValue(0.0);
    speed->setEnabled(false);
    speed->setToolTip(QString("The speed ramps from %1 to %2 m/s over %3 s (the session file's); tick \"preferred\" to walk "
                              "at the preferred speed instead")
                          .arg(sub.speed.from, 0, 'f', 2).arg(sub.speed.to, 0, 'f', 2).arg(sub.speed.duration, 0, 'f', 0));
  }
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
  // Where the walk goes and single steps changed, written as on the command line.
  auto* path = new QLineEdit(QString::fromStdString(path_text(sub.path)));
  path->setPlaceholderText("straight along +x");
  path->setToolTip(QString("A path across the floor: points X:Z/X:Z/... in metres (e.g. 0:0/6:0/9:4/15:4), 2-%1 of them "
                           "at least 0.1 m apart; corners are rounded with the turn radius beside (less where the points are "
                           "closer), at most %2 deg at one point. Empty: straight along +x.")
                       .arg(PathLimits::kPointsMax)
                       .arg(PathLimits::kTurnMax));
  auto* path_row = new QHBoxLayout;
  auto* radius = new QDoubleSpinBox;
  radius->setRange(PathLimits::kTurnRadiusMin, PathLimits::kTurnRadiusMax);
  radius->setSingleStep(0.1);
  radius->setDecimals(1);
  radius->setSuffix(" m");
  radius->setValue(sub.path.turn_radius());
  radius->setToolTip(QString("Turn radius of the path's corners (%1-%2 m)").arg(PathLimits::kTurnRadiusMin).arg(PathLimits::kTurnRadiusMax));
  path_row->addWidget(path, 1);
  path_row->addWidget(radius);
  auto* steps = new QLineEdit(QString::fromStdString(steps_text(sub.steps)));
  steps->setPlaceholderText("the gait's own");
  steps->setToolTip(QString("Single steps made longer or shorter: INDEX:SCALE/... (e.g. 9:1.35 to step over a kerb). Step "
                            "1 is the first, with the left foot; scales %1-%2.")
                        .arg(PathLimits::kStepScaleMin)
                        .arg(PathLimits::kStepScaleMax));
  f->addRow("Label", label);
  if (from_trial) {
    const Subject& own = s.subjects[i];
    auto* source = new QLabel(QString::fromStdString(own.trial.empty() ? "the model of " + own.match : own.trial));
    source->setWordWrap(true);
    source->setToolTip(own.trial.empty() ? "Walks with the recorded person's age, sex, height and measured speed"
                                         : "A recorded walk, drawn as its markers; its age, sex and height are the file's or the session's");
    f->addRow(own.trial.empty() ? "Matched" : "Trial", source);
    if (!own.trial.empty()) {
      auto* add_model = new QPushButton("Add the model of this person");
      add_model->setToolTip("A simulated walker of the same age, sex, height and measured speed, compared with this trial");
      f->addRow("", add_model);
      // After the click: adding a subject rebuilds these rows, this button among them.
      connect(add_model, &QPushButton::clicked, this, [this, i] {
        QTimer::singleShot(0, this, [this, i] {
          if (i >= doc_.session().subjects.size()) return;
          Subject model;
          model.label = doc_.free_label(doc_.session().subjects[i].label + " model");
          model.match = doc_.session().subjects[i].label;
          model.age = 0, model.height = 0, model.sex_given = false;
          QString error;
          if (!doc_.add_subjects({model}, &error) && hooks_.show_error) hooks_.show_error("Cannot add the model", error);
        });
      });
    }
    for (QWidget* w : std::initializer_list<QWidget*>{slider, age, sex, height, preferred, speed, gait, browse}) w->setEnabled(false);
    if (!own.trial.empty()) path->setEnabled(false), steps->setEnabled(false), radius->setEnabled(false);
    preferred->setChecked(false);
    if (result) speed->setValue(result->metrics.speed_mps);
  }
  f->addRow("Age", age_row);
  f->addRow("Sex", sex);
  f->addRow("Height", height);
  f->addRow("Speed", speed_row);
  f->addRow("Gait file", gait_row);
  f->addRow("Path", path_row);
  f->addRow("Steps", steps);
  rows_->addWidget(box);
  age_boxes_.push_back(age);
  speed_boxes_.push_back(speed);
  // Re-walks the subject after an edit. One it cannot walk as edited (a speed its body or gait cannot walk at,
  // say) goes back to `before`, the reason is shown, and the card shows the subject again: whether it stood.
  auto edited = [this, i](const Subject& before, const char* what) {
    if (updating_) return true;
    QElapsedTimer edit;
    edit.start();
    hooks_.edit_started(edit);
    try {
      doc_.subject_changed(i);
      return true;
    } catch (const std::exception& e) {
      doc_.subject(i) = before;
      if (hooks_.show_error) hooks_.show_error(what, e.what());
      QTimer::singleShot(0, this, [this] { rebuild(); });  // not from within the edited widget's own signal
      return false;
    }
  };
  connect(slider, &QSlider::valueChanged, age, &QSpinBox::setValue);
  connect(age, qOverload<int>(&QSpinBox::valueChanged), slider, &QSlider::setValue);
  connect(age, qOverload<int>(&QSpinBox::valueChanged), this, [this, i, edited](int v) {
    const Subject before = doc_.subject(i);
    doc_.subject(i).age = v;
    edited(before, "Age");  // the gait morphs while the slider moves
  });
  connect(label, &QLineEdit::editingFinished, this, [this, i, label] {
    if (updating_ || label->text().toStdString() == doc_.session().subjects[i].label) return;
    doc_.rename_subject(i, label->text().toStdString());  // the models matched to it follow the new name
  });
  connect(sex, qOverload<int>(&QComboBox::currentIndexChanged), this, [this, i, edited](int k) {
    const Subject before = doc_.subject(i);
    doc_.subject(i).sex = k == 1 ? Sex::Male : Sex::Female;
    edited(before, "Sex");
  });
  connect(height, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this, i, edited](double h) {
    const Subject before = doc_.subject(i);
    doc_.subject(i).height = h;
    edited(before, "Height");
  });
  auto speed_edit = [this, i, preferred, speed, edited] {
    if (speed->minimum() < L::kSpeedMin) {  // leaving a ramp: the box takes a speed again
      const QSignalBlocker quiet(speed);
      speed->setSpecialValueText(QString());
      speed->setRange(L::kSpeedMin, L::kSpeedMax);
      speed->setValue(std::clamp(doc_.subject(i).speed.from, L::kSpeedMin, L::kSpeedMax));
      speed->setToolTip(QString());
    }
    speed->setEnabled(!preferred->isChecked());
    const Subject before = doc_.subject(i);
    SpeedSpec& sp = doc_.subject(i).speed;
    sp.kind = preferred->isChecked() ? SpeedSpec::Kind::Preferred : SpeedSpec::Kind::Value;
    sp.value = speed->value();
    edited(before, "Speed");
  };
  connect(preferred, &QCheckBox::toggled, this, speed_edit);
  connect(speed, qOverload<double>(&QDoubleSpinBox::valueChanged), this, speed_edit);
  auto gait_edit = [this, i, gait, edited] {
    const Subject before = doc_.subject(i);
    const std::string old = before.gait;
    doc_.subject(i).gait = gait->text().toStdString();
    try {
      doc_.check_gait(i);  // a gait that would bend a joint beyond a body's range is refused
      edited(before, "Gait file");
    } catch (const std::exception& e) {
      doc_.subject(i).gait = old;
      gait->setText(QString::fromStdString(old));
      hooks_.show_error("Gait file", e.what());
    }
  };
  connect(gait, &QLineEdit::editingFinished, this, gait_edit);
  // A change to where the subject walks is kept only if it parses and the walk runs: else the subject keeps its
  // walk, the reason is shown, and the field shows the subject's value again.
  auto walk_edit = [this, i, edited](const char* what, auto&& change) {
    Subject& walker = doc_.subject(i);
    const Subject before = walker;
    try {
      change(walker);
    } catch (const std::exception& e) {
      walker = before;
      hooks_.show_error(what, e.what());
      return false;
    }
    return edited(before, what);
  };
  connect(path, &QLineEdit::editingFinished, this, [this, i, path, radius, walk_edit] {
    const std::string text = path->text().toStdString();
    if (updating_ || text == path_text(doc_.subject(i).path)) return;
    if (!walk_edit("Path", [&](Subject& w) { w.path = parse_path_text(text, radius->value()); }))
      path->setText(QString::fromStdString(path_text(doc_.subject(i).path)));
  });
  connect(radius, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this, i, walk_edit](double r) {
    const WalkPath& now = doc_.subject(i).path;
    if (updating_ || now.points().empty() || r == now.turn_radius()) return;
    walk_edit("Turn radius", [&](Subject& w) { w.path = WalkPath::through(w.path.points(), r); });
  });
  connect(steps, &QLineEdit::editingFinished, this, [this, i, steps, walk_edit] {
    const std::string text = steps->text().toStdString();
    if (updating_ || text == steps_text(doc_.subject(i).steps)) return;
    if (!walk_edit("Steps", [&](Subject& w) { w.steps = parse_steps_text(text); }))
      steps->setText(QString::fromStdString(steps_text(doc_.subject(i).steps)));
  });
  connect(browse, &QToolButton::clicked, this, [this, gait, gait_edit] {
    const QString file = hooks_.ask_path(false, "Gait file", "Gait files (*.gait.json);;All files (*)", nullptr);
    if (file.isEmpty()) return;
    QSettings().setValue("files/last_folder", QFileInfo(file).absolutePath());
    gait->setText(file);
    gait_edit();
  });

}

void SubjectsPanel::show_study() {
  const bool was = updating_;
  updating_ = true;
  const auto& st = doc_.study().subjects;
  for (std::size_t i = 0; i < speed_boxes_.size() && i < st.size(); ++i)
    if (!speed_boxes_[i]->isEnabled() && st[i].subject.preferred_speed > 0 && doc_.session().subjects[i].trial.empty() &&
        doc_.session().subjects[i].match.empty() && doc_.session().subjects[i].speed.kind != SpeedSpec::Kind::Ramp) {
      const QSignalBlocker quiet(speed_boxes_[i]);
      speed_boxes_[i]->setValue(st[i].subject.preferred_speed);
    }
  updating_ = was;
}

QSpinBox* SubjectsPanel::age_box(std::size_t i) const { return i < age_boxes_.size() ? age_boxes_[i] : nullptr; }
QDoubleSpinBox* SubjectsPanel::speed_box(std::size_t i) const {
  return i < speed_boxes_.size() ? speed_boxes_[i] : nullptr;
}

}  // namespace agewalk
