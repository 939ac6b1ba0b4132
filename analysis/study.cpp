#include "analysis/study.h"

namespace agewalk {

StudyResult run_study(const Session& session, const StudyOptions& options) {
  const Pattern pattern = Pattern::named_or_file(session.pattern);
  const SpeedLaw law = SpeedLaw::named_or_file(session.speed_law);
  StudyResult out;
  out.title = session.title;
  out.pattern = pattern.name();
  out.speed_law = law.name();
  out.speed_matched = session.match_speed.has_value();
  for (const Subject& s0 : session.subjects) {
    Subject s = s0;
    if (session.match_speed) {
      s.speed.kind = SpeedSpec::Kind::Value;
      s.speed.value = *session.match_speed;
    }
    SubjectResult r{resolve(s, law), {}, {}, {}};
    RecordOptions ro;
    ro.strides = options.strides;
    ro.rate = options.rate;
    ro.duration = options.duration > 0 ? options.duration : (s.speed.kind == SpeedSpec::Kind::Ramp ? s.speed.duration : 0);
    ro.seed = session.seed;
    r.trial = s.pattern.empty() ? record_trial(r.subject, pattern, ro)
                                : record_trial(r.subject, Pattern::named_or_file(s.pattern), ro);
    r.curves = normalise(r.trial);
    r.metrics = compute_metrics(r.trial, r.curves);
    out.subjects.push_back(std::move(r));
  }
  return out;
}

}  // namespace agewalk
