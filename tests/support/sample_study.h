// The default sample session (young and elderly women at their preferred speeds) recorded over a given
// time, once per process and duration.
#pragma once

#include "analysis/study.h"

#include <map>
#include <string>

namespace agewalk::test {

inline const StudyResult& sample_study(double duration_s) {
  static std::map<double, StudyResult> studies;
  auto it = studies.find(duration_s);
  if (it == studies.end()) {
    const Session s = Session::load(std::string(AGEWALK_SOURCE_DIR) + "/sample_sessions/young-vs-elderly.agewalk.json");
    StudyOptions o;
    o.duration = duration_s;
    it = studies.emplace(duration_s, run_study(s, o)).first;
  }
  return it->second;
}

}  // namespace agewalk::test
