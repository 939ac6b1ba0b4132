// Runs a session: resolves each subject (speed law, age profile or gait file), records its trial and
// measures it. Speed-matched mode walks every subject at one speed, separating age from speed effects.
#pragma once

#include "analysis/kinetics.h"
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
  Kinetics kinetics;  // ground reaction forces, joint moments and powers from the motion
  ComPath com;  // the centre of mass about its progression, per frame
  std::string pattern;  // the walking pattern this subject walked (its own, or the session's)
};


// The model's normalised velocity RV = V / leg length (1/s) of a subject's measured speed, and the speed
// in m/s that a normalised velocity (a profile's key) means for the subject's body.
inline double relative_velocity(const SubjectResult& s) { return s.metrics.speed_mps / s.subject.body.leg_length(); }
inline double speed_at_relative_velocity(const SubjectResult& s, double rv) { return rv * s.subject.body.leg_length(); }

struct StudyResult {
  std::string title, pattern, speed_law;  // pattern: the session's (each subject says which it walked)
  bool speed_matched = false;
  std::vector<SubjectResult> subjects;
};

// Which two subjects an A-versus-B comparison sets side by side (indices; B's values minus A's): a model
// matched to a recorded person (A) and that person (B), so that the differences read "this person against
// the model of the same person"; else the first two.
struct ComparedPair {
  std::size_t a = 0, b = 1;
};
ComparedPair compared_pair(const StudyResult& study);

// What a subject was asked to walk, in words: "preferred (1.34 m/s)", "1.2 m/s", "ramp 0.6 -> 1.6 m/s
// over 10 s", or "speed-matched 1.20 m/s".
std::string speed_description(const SubjectResult& s, const StudyResult& study);

struct StudyOptions {
  int strides = 10;
  double rate = 100;     // Hz
  double duration = 0;   // s; > 0 records this long instead (ramps)
};

StudyResult run_study(const Session& session, const StudyOptions& options);

// For a program that walks subjects again and again (the app on every edit, the CLI over many subjects):
// the C library keeps buffers of a trial's size (a few megabytes) in its heap for reuse instead of mapping
// them afresh, zeroed page by page, for every trial. Recording a trial then costs about half as much.
// Call once, first thing in main.
void reuse_large_allocations();

// One subject walking at a set speed with a pattern (its age model's profile), measured over `strides`.
SubjectResult walk_at(double age, double speed_mps, const std::string& pattern = "normative", double height = 1.70,
                      double leg_length = 0, int strides = 10);

// A study to be shown on a clock running to `clock_s` (a video, a snapshot): each subject's whole trial of
// options.strides strides, as `metrics` measures it, and longer only if the clock needs more, so that a
// clip shorter than a stride still shows whole cycles and measured speeds. A subject walked longer keeps the
// measures (metrics, cycle curves) of the walk `metrics` measures (options.strides strides, or a ramp's
// whole duration), of which its walk is the continuation. options.duration is ignored.
StudyResult run_study_for_clock(const Session& session, StudyOptions options, double clock_s);

// A walk longer than the one `metrics` measures (its continuation) takes that walk's measures: the metrics
// and the cycle curves, angles' and forces'.
void keep_measures_of(SubjectResult& longer, const SubjectResult& measured);

// The study's clock: it runs to the end of the longest trial (with recorded trials, the longest recorded one:
// a walk of a few steps is not left standing while the models walk on); the frame of a trial nearest to time t,
// clamped to the trial. Every view and every front end reads the time line through these.
double study_duration(const StudyResult& study);
std::size_t frame_at(const Trial& trial, double t);

// A subject's per-frame data at another frame rate (Hz), linearly interpolated (rotations normalised, the
// phase across its wrap, contact states and events to the nearest frame): for a recorded trial, which comes at
// its own rate, exported at the rate asked. The cycle curves and metrics stay as they are.
void resample(SubjectResult& s, double rate);

// Why a resolved subject cannot walk at `speed` with `pattern` ("" when it can): faster than its body walks
// (RV above the pattern's range), or at more steps a minute than people walk (SubjectLimits::kCadenceMax).
std::string walking_problem(const ResolvedSubject& subject, const Pattern& pattern, double speed);
// The fastest a subject is asked to walk: a set speed, a ramp's faster end, or its preferred speed.
double fastest_speed(const Subject& s, double preferred_speed);

// One subject of a session (index i), optionally with a profile that replaces the one its age or gait
// file gives (an edited profile): what a desktop app re-runs when one subject changes.
SubjectResult run_subject(const Session& session, std::size_t i, const Pattern& pattern, const SpeedLaw& law,
                          const StudyOptions& options, const Profile* profile = nullptr);

}  // namespace agewalk
