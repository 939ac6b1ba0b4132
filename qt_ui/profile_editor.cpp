#include "qt_ui/profile_editor.h"

#include "qt_ui/document.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPainter>
#include <QPushButton>
#include <QSignalBlocker>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace agewalk {

namespace {

QString dof_tip(Dof d) {
  const QString n = QString::fromUtf8(std::string(name(d)).c_str());
  const QString unit = is_translation(d) ? "m" : "deg";
  return n + ": the pattern's curve is multiplied by the scale and shifted by the offset (" + unit +
         ") at this key velocity; between keys both are interpolated linearly.";
}

}  // namespace

// The speed scale of the profile editor: the key velocities marked, and each subject's speed on it.
class SpeedScale : public QWidget {
 public:
  explicit SpeedScale(QWidget* parent) : QWidget(parent) { setMinimumHeight(50); }
  std::vector<double> keys;
  std::vector<std::pair<double, QColor>> subjects;
  int selected = -1;

 protected:
  void paintEvent(QPaintEvent*) override {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    const double lo = 0, hi = 3, w = width() - 20;
    auto x = [&](double rv) { return 10 + (rv - lo) / (hi - lo) * w; };
    const int y = height() / 2;
    p.setPen(QPen(Qt::darkGray, 2));
    p.drawLine(QPointF(10, y), QPointF(10 + w, y));
    for (int k = 0; k <= 3; ++k) p.drawText(QPointF(x(k) - 3, height() - 2), QString::number(k));
    for (std::size_t k = 0; k < keys.size(); ++k) {
      p.setPen(QPen(static_cast<int>(k) == selected ? QColor(200, 40, 40) : Qt::black, 3));
      p.drawLine(QPointF(x(keys[k]), y - 9), QPointF(x(keys[k]), y + 9));
    }
    for (const auto& [rv, c] : subjects) {
      p.setPen(Qt::NoPen);
      p.setBrush(c);
      p.drawEllipse(QPointF(x(rv), y + 1), 5, 5);
    }
    p.setPen(Qt::black);
    p.drawText(QPointF(10, 11), "RV (1/s): | keys, dots subjects");
  }
};

ProfileEditor::ProfileEditor(Document& doc, const Style& style, PanelHooks hooks, QWidget* parent)
    : DocumentPanel(doc, style, std::move(hooks), parent) {
  QWidget* w = this;
  auto* v = new QVBoxLayout(w);
  auto* top = new QFormLayout;
  profile_subject_ = new QComboBox;
  key_box_ = new QComboBox;
  key_box_->setToolTip("The key velocity whose personification the table shows");
  // (The speed scale below: RV is the speed divided by the leg length, the model's normalised velocity.)
  top->addRow("Subject", profile_subject_);
  top->addRow("Key velocity", key_box_);
  key_between_ = new QLabel;
  key_between_->setWordWrap(false);
  top->addRow("", key_between_);
  v->addLayout(top);
  auto* scale = new SpeedScale(w);
  speed_scale_ = scale;
  v->addWidget(scale);
  profile_table_ = new QTableWidget(static_cast<int>(kDofCount), 2, w);
  profile_table_->setHorizontalHeaderLabels({"scale", "offset"});
  for (std::size_t d = 0; d < kDofCount; ++d) {
    auto* h = new QTableWidgetItem(QString::fromUtf8(std::string(name(static_cast<Dof>(d))).c_str()));
    h->setToolTip(dof_tip(static_cast<Dof>(d)));
    profile_table_->setVerticalHeaderItem(row_of(static_cast<Dof>(d)), h);
  }
  profile_table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  v->addWidget(profile_table_);
  auto* temporal = new QFormLayout;
  stance_offset_ = new QDoubleSpinBox;
  stance_offset_->setRange(-ProfileLimits::kStanceOffsetMax, ProfileLimits::kStanceOffsetMax);
  stance_offset_->setSingleStep(0.01);
  stance_offset_->setDecimals(3);
  stance_offset_->setToolTip("Added to the relative stance duration (fraction of the cycle)");
  stride_cv_ = new QDoubleSpinBox;
  stride_cv_->setRange(0, ProfileLimits::kStrideCvMax);
  stride_cv_->setSingleStep(0.005);
  stride_cv_->setDecimals(3);
  stride_cv_->setToolTip("Stride-to-stride variability of the cycle duration (coefficient of variation)");
  temporal->addRow("Stance offset", stance_offset_);
  temporal->addRow("Stride time CV", stride_cv_);
  v->addLayout(temporal);
  auto* buttons = new QHBoxLayout;
  auto* load = new QPushButton("Load...");
  auto* save = new QPushButton("Save...");
  auto* reset = new QPushButton("Reset to age profile");
  buttons->addWidget(load);
  buttons->addWidget(save);
  buttons->addWidget(reset);
  v->addLayout(buttons);
  connect(profile_subject_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] { refresh(); });
  connect(key_box_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] { refresh(); });
  connect(profile_table_, &QTableWidget::cellChanged, this, &ProfileEditor::cell_edited);
  connect(stance_offset_, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this] { cell_edited(-1, -1); });
  connect(stride_cv_, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this] { cell_edited(-1, -1); });
  connect(reset, &QPushButton::clicked, this, [this] {
    const int i = profile_subject_->currentIndex();
    if (i >= 0) doc_.set_profile(static_cast<std::size_t>(i), std::nullopt);
    refresh();
  });
  // The chosen subject's profile to or from a gait file the user names; a failure is shown, nothing changed.
  auto with_gait_file = [this](bool saving, const char* title, auto act) {
    const int i = profile_subject_->currentIndex();
    if (i < 0) return;
    const QString f = hooks_.ask_path(saving, title, "Gait files (*.gait.json)", nullptr);
    if (f.isEmpty()) return;
    try {
      act(static_cast<std::size_t>(i), f.toStdString());
    } catch (const std::exception& e) {
      hooks_.show_error(title, e.what());
    }
  };
  connect(save, &QPushButton::clicked, this, [this, with_gait_file] {
    with_gait_file(true, "Save gait file", [this](std::size_t i, const std::string& path) {
      doc_.study().subjects.at(i).subject.profile.save(path);
    });
  });
  connect(load, &QPushButton::clicked, this, [this, with_gait_file] {
    with_gait_file(false, "Load gait file", [this](std::size_t i, const std::string& path) {
      doc_.set_profile(i, Profile::load(path));
      refresh();
    });
  });
}

void ProfileEditor::refresh() {
  const bool was = updating_;
  updating_ = true;
  const QSignalBlocker b1(profile_subject_), b2(key_box_), b3(profile_table_), b4(stance_offset_), b5(stride_cv_);
  const StudyResult& st = doc_.study();
  const int si = std::max(0, profile_subject_->currentIndex());
  profile_subject_->clear();
  for (const SubjectResult& s : st.subjects) profile_subject_->addItem(QString::fromStdString(s.subject.subject.label));
  profile_subject_->setCurrentIndex(std::min(si, profile_subject_->count() - 1));
  const int i = profile_subject_->currentIndex();
  if (i >= 0 && static_cast<std::size_t>(i) < st.subjects.size()) {
    const ResolvedSubject& r = st.subjects[static_cast<std::size_t>(i)].subject;
    const auto& keys = r.profile.keys();
    const int ki = std::max(0, key_box_->currentIndex());
    key_box_->clear();
    const SubjectResult& sr = st.subjects[static_cast<std::size_t>(i)];
    for (const ProfileKey& k : keys)
      key_box_->addItem(QString("RV %1 (%2 m/s for this body)").arg(k.rv, 0, 'f', 2).arg(speed_at_relative_velocity(sr, k.rv), 0, 'f', 2));
    // A new set of keys (another subject, or its age changed the profile): select the key nearest the
    // subject's normalised speed, which is the one an edit there acts on most. Else keep the choice.
    const double rv = relative_velocity(sr);
    std::vector<double> rvs;
    for (const ProfileKey& kk : keys) rvs.push_back(kk.rv);
    int chosen = std::min(ki, key_box_->count() - 1);
    if (rvs != shown_key_rvs_ || i != shown_key_subject_) {
      chosen = 0;
      for (int j = 1; j < static_cast<int>(rvs.size()); ++j)
        if (std::fabs(rvs[static_cast<std::size_t>(j)] - rv) < std::fabs(rvs[static_cast<std::size_t>(chosen)] - rv)) chosen = j;
    }
    shown_key_rvs_ = rvs;
    shown_key_subject_ = i;
    key_box_->setCurrentIndex(chosen);
    // Which keys the subject's speed lies between.
    QString where = QString("Subject at RV %1").arg(rv, 0, 'f', 2);  // one short line: the dock is narrow
    std::size_t above = 0;
    while (above < rvs.size() && rvs[above] < rv) ++above;
    if (rvs.empty()) where += "";
    else if (above == 0) where += QString(", below key %1").arg(rvs.front(), 0, 'f', 2);
    else if (above == rvs.size()) where += QString(", above key %1").arg(rvs.back(), 0, 'f', 2);
    else where += QString(", between keys %1 and %2").arg(rvs[above - 1], 0, 'f', 2).arg(rvs[above], 0, 'f', 2);
    key_box_->setToolTip(where);
    key_between_->setText(where);
    const int k = key_box_->currentIndex();
    if (k >= 0) {
      const Personification& p = keys[static_cast<std::size_t>(k)].values;
      for (std::size_t d = 0; d < kDofCount; ++d) {
        auto* sc = new QTableWidgetItem(QString::number(p.scale[d], 'f', 3));
        auto* of = new QTableWidgetItem(QString::number(p.offset[d], 'f', is_translation(static_cast<Dof>(d)) ? 4 : 2));
        sc->setToolTip(dof_tip(static_cast<Dof>(d)));
        of->setToolTip(dof_tip(static_cast<Dof>(d)));
        profile_table_->setItem(row_of(static_cast<Dof>(d)), 0, sc);
        profile_table_->setItem(row_of(static_cast<Dof>(d)), 1, of);
      }
      stance_offset_->setValue(p.stance_offset);
      stride_cv_->setValue(p.stride_time_cv);
    }
    auto* scale = static_cast<SpeedScale*>(speed_scale_);
    scale->keys.clear();
    for (const ProfileKey& kk : keys) scale->keys.push_back(kk.rv);
    scale->selected = k;
    scale->subjects.clear();
    for (std::size_t j = 0; j < st.subjects.size(); ++j) {
      const Colour c = style_.subjects[j % style_.subjects.size()];
      scale->subjects.push_back({relative_velocity(st.subjects[j]), QColor(c.r, c.g, c.b)});
    }
    scale->update();
  }
  updating_ = was;
}

void ProfileEditor::cell_edited(int, int) {
  if (updating_) return;
  const int i = profile_subject_->currentIndex(), k = key_box_->currentIndex();
  if (i < 0 || k < 0) return;
  QElapsedTimer edit;
  edit.start();
  Profile p = doc_.study().subjects.at(static_cast<std::size_t>(i)).subject.profile;
  std::vector<ProfileKey> keys = p.keys();
  Personification& v = keys.at(static_cast<std::size_t>(k)).values;
  // What is not a number is refused here; the values' ranges are the profile's to check (set_keys).
  for (std::size_t d = 0; d < kDofCount; ++d) {
    bool ok1 = false, ok2 = false;
    v.scale[d] = profile_table_->item(row_of(static_cast<Dof>(d)), 0)->text().toDouble(&ok1);
    v.offset[d] = profile_table_->item(row_of(static_cast<Dof>(d)), 1)->text().toDouble(&ok2);
    if (!ok1 || !ok2) {
      hooks_.show_error("Profile editor", QString("%1: the scale and the offset must be numbers")
                                       .arg(QString::fromUtf8(std::string(name(static_cast<Dof>(d))).c_str())));
      refresh();
      return;
    }
  }
  v.stance_offset = stance_offset_->value();
  v.stride_time_cv = stride_cv_->value();
  try {
    p.set_keys(keys);
  } catch (const std::invalid_argument& e) {
    hooks_.show_error("Profile editor", e.what());
    refresh();
    return;
  }
  p.set_name(p.name() + (p.name().find("edited") == std::string::npos ? " (edited)" : ""));
  try {
    // Refused when it would bend a joint beyond what a body can: the subject keeps its gait.
    doc_.check_profile(static_cast<std::size_t>(i), p);
  } catch (const std::exception& e) {
    hooks_.show_error("Profile editor", e.what());
    refresh();
    return;
  }
  if (hooks_.edit_started) hooks_.edit_started(edit);  // an edit refused above is not timed: nothing would replot it
  doc_.set_profile(static_cast<std::size_t>(i), p);
}

int ProfileEditor::row_of(Dof d) {
  // Legs, pelvis, trunk, arms, then the body's translations: the joints people edit come first.
  constexpr Dof order[kDofCount] = {Dof::HipFlexion,     Dof::KneeFlexion,     Dof::AnkleFlexion,  Dof::PelvisTilt,
                                    Dof::PelvisObliquity, Dof::PelvisRotation,  Dof::TrunkFlexion,  Dof::TrunkRotation,
                                    Dof::ShoulderFlexion, Dof::ElbowFlexion,    Dof::BodyVertical,  Dof::BodyLateral,
                                    Dof::BodyForward};
  for (std::size_t r = 0; r < kDofCount; ++r)
    if (order[r] == d) return static_cast<int>(r);
  return -1;
}

QString ProfileEditor::key_note() const { return key_between_ ? key_between_->text() : QString(); }

}  // namespace agewalk
