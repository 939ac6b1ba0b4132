// The open session and what the app shows of it: the study (trials, curves, metrics), edited profiles and
// the one clock. Widgets change it through these calls and redraw on its signals; the work is done by
// analysis (run_subject), none here.
#pragma once

#include "analysis/study.h"
#include "engine/pattern.h"
#include "engine/profile.h"
#include "engine/speed_law.h"

#include <QObject>
#include <QString>

#include <optional>
#include <vector>

namespace agewalk {

class Document : public QObject {
  Q_OBJECT
 public:
  explicit Document(QObject* parent = nullptr);

  // Loads a session file; on any error returns false with the loader's message and keeps the current state.
  bool open(const QString& path, QString* error);
  bool save(const QString& path, QString* error);
  // Changed since it was opened or saved.
  bool modified() const { return modified_; }
  void set_session(Session s);  // throws LoadError for a pattern or speed law that does not load
  const Session& session() const { return session_; }
  const QString& path() const { return path_; }
  const StudyResult& study() const { return study_; }

  // Edits of one subject or of the session; each re-runs what it changes and emits studyChanged.
  Subject& subject(std::size_t i) { return session_.subjects.at(i); }
  Session& edit_session() { return session_; }  // then session_changed()
  void subject_changed(std::size_t i);
  void session_changed();  // pattern, speed law, speed-matched, subjects added or removed
  void add_subject();
  // Adds subjects as given (a recorded trial, the model matched to one); on any error (the trial holds no
  // walk, too many subjects) returns false with the message and keeps the current state.
  bool add_subjects(const std::vector<Subject>& subjects, QString* error);
  // Removing a recorded subject leaves the models matched to it walking as they did, no longer matched.
  void remove_subject(std::size_t i);
  // A new label for subject i; the models matched to it follow (in the session and in their results).
  void rename_subject(std::size_t i, const std::string& label);
  // A label for a new subject, unlike every other: `wanted`, else `wanted 2`, `wanted 3` ...
  std::string free_label(const std::string& wanted) const;
  // An edited profile for subject i (replaces its age profile or gait file), or back to it (nullopt).
  // Throws LoadError when the gait would bend one of subject i's joints beyond what a body can.
  void check_profile(std::size_t i, const Profile& p) const;
  void check_subject(std::size_t i, const Pattern& session_pattern) const;
  // The same for subject i's gait file as it stands, with the session's pattern (throws LoadError).
  void check_gait(std::size_t i) const;
  void set_profile(std::size_t i, std::optional<Profile> p);
  const std::optional<Profile>& edited_profile(std::size_t i) const { return overrides_.at(i); }

  // The one clock.
  double time() const { return t_; }
  double duration() const;
  void set_time(double t);
  // Playback on the clock: `wall_s` seconds of wall time at the playback speed; past the end the clock loops
  // to 0 or stops at the end. Returns false when it stopped there.
  bool advance(double wall_s);
  double playback_speed() const { return playback_speed_; }
  void set_playback_speed(double x) { playback_speed_ = x; }
  bool loops() const { return loop_; }
  void set_loops(bool on) { loop_ = on; }
  // Steps by frames of the first subject's trial, or by its strides (one frame: 0.01 s, one stride: 1 s
  // without subjects).
  void step_frames(int n);
  void step_strides(int n);

  double last_recompute_ms() const { return recompute_ms_; }

 signals:
  void studyChanged();
  void sessionReplaced();
  void modifiedChanged(bool modified);
  void timeChanged(double t);

 private:
  void recompute(std::optional<std::size_t> only);
  SubjectResult walk(std::size_t i, StudyOptions options) const;
  Session session_;
  QString path_;
  std::vector<std::optional<Profile>> overrides_;
  std::optional<Pattern> pattern_;
  std::optional<SpeedLaw> law_;
  StudyResult study_;
  double t_ = 0, recompute_ms_ = 0;
  double playback_speed_ = 1;
  bool loop_ = true;
  bool modified_ = false;
  void set_modified(bool m);
};

}  // namespace agewalk
