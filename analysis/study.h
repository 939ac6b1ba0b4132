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
};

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

}  // namespace agewalk
