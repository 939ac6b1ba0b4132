// Runs a session: resolves each subject (speed law, age profile or gait file), records its trial and
// measures it. Speed-matched mode walks every subject at one speed, separating age from speed effects.
#pragma once

#include "analysis/metrics.h"
#include "analysis/session.h"
#include "engine/pattern.h"
#include "engine/speed_law.h"

#include <string>
#include <vector>

namespace agewalk {

struct SubjectResult {
  ResolvedSubject subject;
  Trial trial;
  CycleCurves curves;
  GaitMetrics metrics;
  ComPath com;  // the centre of mass about its progression, per frame
};

// The model's normalised velocity RV = V / leg length (1/s) of a subject's measured speed, and the speed
// in m/s that a normalised velocity (a profile's key) means for the subject's body.
inline double relative_velocity(const SubjectResult& s) { return s.metrics.speed_mps / s.subject.body.leg_length(); }
inline double speed_at_relative_velocity(const SubjectResult& s, double rv) { return rv * s.subject.body.leg_length(); }

struct StudyResult {
  std::string title, pattern, speed_law;
  bool speed_matched = false;
  std::vector<SubjectResult> subjects;
};

struct StudyOptions {
  int strides = 10;
  double rate = 100;     // Hz
  double duration = 0;   // s; > 0 records this long instead (ramps)
};

StudyResult run_study(const Session& session, const StudyOptions& options);

// One subject of a session (index i), optionally with a profile that replaces the one its age or gait
// file gives (an edited profile): what a desktop app re-runs when one subject changes.
SubjectResult run_subject(const Session& session, std::size_t i, const Pattern& pattern, const SpeedLaw& law,
                          const StudyOptions& options, const Profile* profile = nullptr);

}  // namespace agewalk
