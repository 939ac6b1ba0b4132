#include "analysis/study.h"

#include "analysis/lab_subject.h"
#include "engine/cpu_state.h"
#include "engine/fast_math.h"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <type_traits>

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

void reuse_large_allocations() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 128 << 20);
#endif
}

double fastest_speed(const Subject& s, double preferred_speed) {
  return s.speed.kind == SpeedSpec::Kind::Ramp    ? std::max(s.speed.from, s.speed.to)
         : s.speed.kind == SpeedSpec::Kind::Value ? s.speed.value
                                                  : preferred_speed;
}

std::string walking_problem(const ResolvedSubject& subject, const Pattern& pattern, double speed) {
  char b[320];
  // Faster than the pattern walks this body (RV above its range): people run there.
  const double leg = subject.body.leg_length(), vmax = pattern.laws().rv_max * leg;
  if (speed > vmax + 1e-9) {
    std::snprintf(b, sizeof b, "%.2f m/s is faster than this body walks (legs of %.2f m walk up to %.2f m/s; above that people run)",
                  speed, leg, vmax);
    return b;
  }
  // The velocity control loop turns short steps into a high cadence: past what people walk at, refused.
  const GaitSolution g = Walker(subject.body, pattern, subject.profile).solve(speed);
  const double cadence = 120.0 * g.frequency;
  if (cadence > SubjectLimits::kCadenceMax) {
    std::snprintf(b, sizeof b, "at %.2f m/s this gait steps %.0f times a minute, and people walk at up to about %.0f (faster, "
                  "they run): a slower speed, or a gait with longer steps (more hip flexion)",
                  speed, cadence, SubjectLimits::kCadenceMax);
    return b;
  }
  return "";
}

SubjectResult run_subject(const Session& session, std::size_t i, const Pattern& pattern, const SpeedLaw& law,
                          const StudyOptions& options, const Profile* profile) {
  clear_upper_vector_state();
  Subject s = session.subjects.at(i);
  const std::string key = "subjects[" + std::to_string(i) + "]";
  if (!s.trial.empty()) return record_lab_subject(s, law, key);
  if (!s.match.empty()) {
    const auto j = std::find_if(session.subjects.begin(), session.subjects.end(), [&](const Subject& o) { return o.label == s.match && !o.trial.empty(); });
    if (j == session.subjects.end()) throw std::invalid_argument("subject '" + s.label + "': \"match\" names no recorded subject '" + s.match + "'");
    s = matched_subject(s, record_lab_subject(*j, law, "subjects[" + std::to_string(j - session.subjects.begin()) + "]"));
  } else if (session.match_speed) {
    s.speed.kind = SpeedSpec::Kind::Value;
    s.speed.value = *session.match_speed;
  }
  SubjectResult r{resolve(s, law), {}, {}, {}, {}, {}, {}};
  const std::optional<Pattern> own_pattern =
      s.pattern.empty() ? std::nullopt : std::optional<Pattern>(Pattern::named_or_file(s.pattern));
  const Pattern& own = own_pattern ? *own_pattern : pattern;
  if (profile) {
    r.subject.profile = *profile;
    r.subject.profile_source = "edited (" + profile->name() + ")";
  }
  if (const std::string problem = walking_problem(r.subject, own, fastest_speed(s, r.subject.preferred_speed)); !problem.empty())
    throw std::invalid_argument("subject '" + s.label + "': " + problem);
  RecordOptions ro;
  ro.strides = options.strides;
  ro.rate = options.rate;
  ro.duration = options.duration > 0 ? options.duration : (s.speed.kind == SpeedSpec::Kind::Ramp ? s.speed.duration : 0);
  ro.seed = session.seed;
  r.trial = record_trial(r.subject, own, ro);
  r.pattern = own.name();
  r.curves = normalise(r.trial);
  r.metrics = compute_metrics(r.trial, r.curves);
  r.kinetics = compute_kinetics(r.trial, r.subject.subject.path, r.subject.body.mass());
  kinetic_metrics(r.trial, r.kinetics, r.metrics);
  r.com = com_path(r.trial, r.metrics.stride_time_s > 0 ? r.metrics.stride_time_s : 1.0);
  return r;
}

SubjectResult walk_at(double age, double speed, const std::string& pattern, double height, double leg_length, int strides) {
  Session s;
  s.pattern = pattern;
  Subject sub;
  sub.age = age;
  sub.height = height;
  sub.leg_length = leg_length;
  sub.speed.kind = SpeedSpec::Kind::Value;
  sub.speed.value = speed;
  s.subjects.push_back(sub);
  StudyOptions o;
  o.strides = strides;
  return run_study(s, o).subjects.front();
}

StudyResult run_study_for_clock(const Session& session, StudyOptions options, double clock_s) {
  options.duration = 0;
  StudyResult study = run_study(session, options);
  // Subject by subject, as the app does (Document::walk): a simulated walk shorter than the clock is walked
  // again to the clock's end. The longer walk's first strides are the same walk (same warm-up, start and
  // seed); its measures stay those of the walk `metrics` measures, so that the app, a video and `metrics`
  // give one set of numbers.
  const double clock = std::max(clock_s, study_duration(study));
  auto is_short = [&](const SubjectResult& s) {
    return !s.trial.recorded && !s.trial.time.empty() && s.trial.time.back() < clock - 1e-9;
  };
  if (std::none_of(study.subjects.begin(), study.subjects.end(), is_short)) return study;
  options.duration = clock;
  StudyResult longer = run_study(session, options);
  for (std::size_t i = 0; i < longer.subjects.size() && i < study.subjects.size(); ++i) {
    SubjectResult& m = study.subjects[i];
    if (!is_short(m)) {
      longer.subjects[i] = std::move(m);
      continue;
    }
    keep_measures_of(longer.subjects[i], m);
  }
  return longer;
}

void keep_measures_of(SubjectResult& longer, const SubjectResult& measured) {
  longer.metrics = measured.metrics;
  longer.curves = measured.curves;
  longer.kinetics.curve = measured.kinetics.curve;
}

double study_duration(const StudyResult& study) {
  double d = 0, recorded = 0;
  for (const SubjectResult& s : study.subjects) {
    if (s.trial.time.empty()) continue;
    d = std::max(d, s.trial.time.back());
    if (s.trial.recorded) recorded = std::max(recorded, s.trial.time.back());
  }
  return recorded > 0 ? recorded : d;
}

std::size_t frame_at(const Trial& trial, double t) {
  if (trial.frames() == 0) return 0;
  const double f = std::max(0.0, t * trial.rate);
  return std::min(static_cast<std::size_t>(std::lround(f)), trial.frames() - 1);
}

ComparedPair compared_pair(const StudyResult& study) {
  const auto& s = study.subjects;
  for (std::size_t m = 0; m < s.size(); ++m) {
    const std::string& person = s[m].subject.subject.match;
    if (person.empty()) continue;
    for (std::size_t l = 0; l < s.size(); ++l)
      if (l != m && s[l].trial.recorded && s[l].subject.subject.label == person) return {m, l};
  }
  return {};
}

std::string speed_description(const SubjectResult& s, const StudyResult& study) {
  char b[128];
  const SpeedSpec& v = s.subject.subject.speed;
  // A recorded trial walks as measured and its model at that speed, speed-matched mode or not.
  if (s.trial.recorded) {
    std::snprintf(b, sizeof b, "recorded (%.2f m/s)", s.metrics.speed_mps);
  } else if (!s.subject.subject.match.empty()) {
    std::snprintf(b, sizeof b, "as %s (%.2f m/s)", s.subject.subject.match.c_str(), v.value);
  } else if (study.speed_matched && !s.trial.speed.empty()) {
    std::snprintf(b, sizeof b, "speed-matched %.2f m/s", s.trial.speed.front());
  } else if (v.kind == SpeedSpec::Kind::Preferred) {
    std::snprintf(b, sizeof b, "preferred (%.2f m/s)", s.subject.preferred_speed);
  } else if (v.kind == SpeedSpec::Kind::Ramp) {
    std::snprintf(b, sizeof b, "ramp %.2f -> %.2f m/s over %g s", v.from, v.to, v.duration);
  } else {
    std::snprintf(b, sizeof b, "%.2f m/s", v.value);
  }
  return b;
}


void resample(SubjectResult& s, double rate) {
  Trial& tr = s.trial;
  const std::size_t n = tr.frames();
  if (n < 2 || !(rate > 0) || std::fabs(rate - tr.rate) < 1e-9) return;
  const double t0 = tr.time.front(), t1 = tr.time.back();
  const std::size_t m = static_cast<std::size_t>(std::floor((t1 - t0) * rate + 1e-9)) + 1;
  // Each new frame: the old frame at or before it and the weight of the next.
  std::vector<std::size_t> at(m);
  std::vector<double> w(m);
  for (std::size_t k = 0, i = 0; k < m; ++k) {
    const double t = t0 + static_cast<double>(k) / rate;
    while (i + 2 < n && tr.time[i + 1] <= t) ++i;
    at[k] = i;
    w[k] = std::clamp((t - tr.time[i]) / (tr.time[i + 1] - tr.time[i]), 0.0, 1.0);
  }
  auto nearest = [&](std::size_t k) { return w[k] < 0.5 ? at[k] : at[k] + 1; };
  auto lerp = [&](auto& v) {
    using V = std::decay_t<decltype(v)>;
    if (v.size() != n) return;
    V out(m);
    for (std::size_t k = 0; k < m; ++k) out[k] = v[at[k]] + (v[at[k] + 1] - v[at[k]]) * w[k];
    v = std::move(out);
  };
  auto lerp_frames = [&](auto& v) {  // arrays of points per frame
    using V = std::decay_t<decltype(v)>;
    if (v.size() != n) return;
    V out(m);
    for (std::size_t k = 0; k < m; ++k) {
      out[k] = v[at[k]];
      for (std::size_t j = 0; j < out[k].size(); ++j) out[k][j] = v[at[k]][j] + (v[at[k] + 1][j] - v[at[k]][j]) * w[k];
    }
    v = std::move(out);
  };
  std::vector<double> time(m);
  for (std::size_t k = 0; k < m; ++k) time[k] = t0 + static_cast<double>(k) / rate;
  if (tr.phase.size() == n) {
    std::vector<double> phase(m);
    for (std::size_t k = 0; k < m; ++k) {
      const double a = tr.phase[at[k]], b = tr.phase[at[k] + 1];
      double d = b - a;
      if (d < -0.5) d += 1.0;
      if (d > 0.5) d -= 1.0;
      phase[k] = a + d * w[k];
      phase[k] -= std::floor(phase[k]);
    }
    tr.phase = std::move(phase);
  }
  lerp(tr.speed);
  for (auto& a : tr.angle) lerp(a);
  lerp(tr.com);
  lerp(tr.heading);
  lerp_frames(tr.joints);
  lerp_frames(tr.sites);
  lerp_frames(tr.markers);
  if (tr.local_rotation.size() == n) {
    std::vector<std::array<glm::dquat, kJointCount>> out(m);
    for (std::size_t k = 0; k < m; ++k)
      for (std::size_t j = 0; j < kJointCount; ++j) out[k][j] = nlerp(tr.local_rotation[at[k]][j], tr.local_rotation[at[k] + 1][j], w[k]);
    tr.local_rotation = std::move(out);
  }
  if (tr.engine_stance.size() == n) {
    std::vector<std::array<bool, 2>> out(m);
    for (std::size_t k = 0; k < m; ++k) out[k] = tr.engine_stance[nearest(k)];
    tr.engine_stance = std::move(out);
  }
  for (auto* events : {&tr.events, &tr.engine_events})
    for (GaitEventRecord& e : *events)
      e.frame = static_cast<int>(std::min<double>(static_cast<double>(m - 1), std::max(0.0, std::round((e.time - t0) * rate))));
  Kinetics& k = s.kinetics;
  for (auto& f : k.frame) lerp(f);
  lerp(k.total_vertical);
  lerp(k.total_ap);
  lerp(k.total_ml);
  // A centre of pressure is the origin while its foot is off the ground: it jumps there, not through.
  for (auto& c : k.cop) {
    if (c.size() != n) continue;
    std::vector<glm::dvec3> out(m);
    for (std::size_t q = 0; q < m; ++q) {
      const glm::dvec3 &a = c[at[q]], &b = c[at[q] + 1];
      out[q] = a == glm::dvec3(0.0) || b == glm::dvec3(0.0) ? c[nearest(q)] : a + (b - a) * w[q];
    }
    c = std::move(out);
  }
  lerp(k.heading);
  lerp(s.com.forward);
  lerp(s.com.lateral);
  lerp(s.com.vertical);
  tr.time = std::move(time);
  tr.rate = rate;
}

}  // namespace agewalk
