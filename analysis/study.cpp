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
  for (std::size_t i = 0; i < session.subjects.size(); ++i)
    out.subjects.push_back(run_subject(session, i, pattern, law, options));
  return out;
}

SubjectResult run_subject(const Session& session, std::size_t i, const Pattern& pattern, const SpeedLaw& law,
                          const StudyOptions& options, const Profile* profile) {
  Subject s = session.subjects.at(i);
  if (session.match_speed) {
    s.speed.kind = SpeedSpec::Kind::Value;
    s.speed.value = *session.match_speed;
  }
  SubjectResult r{resolve(s, law), {}, {}, {}, {}};
  if (profile) {
    r.subject.profile = *profile;
    r.subject.profile_source = "edited (" + profile->name() + ")";
  }
  RecordOptions ro;
  ro.strides = options.strides;
  ro.rate = options.rate;
  ro.duration = options.duration > 0 ? options.duration : (s.speed.kind == SpeedSpec::Kind::Ramp ? s.speed.duration : 0);
  ro.seed = session.seed;
  r.trial = s.pattern.empty() ? record_trial(r.subject, pattern, ro)
                              : record_trial(r.subject, Pattern::named_or_file(s.pattern), ro);
  r.curves = normalise(r.trial);
  r.metrics = compute_metrics(r.trial, r.curves);
  r.com = com_path(r.trial, r.metrics.stride_time_s > 0 ? r.metrics.stride_time_s : 1.0);
  return r;
}

}  // namespace agewalk
