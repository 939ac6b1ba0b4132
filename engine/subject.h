// A subject: who walks (age, sex, body) and how fast; resolved against a speed law and the age model
// into a body, a profile and a speed over time.
#pragma once

#include "engine/body.h"
#include "engine/path.h"
#include "engine/profile.h"
#include "engine/speed_law.h"

#include <string>
#include <vector>

namespace agewalk {

struct SpeedSpec {
  enum class Kind { Value, Preferred, Ramp } kind = Kind::Preferred;
  double value = 1.2;                           // m/s, for Value
  double from = 0.6, to = 1.6, duration = 10;   // m/s, m/s, s, for Ramp
};

struct Subject {
  std::string label = "subject";
  double age = 30;
  Sex sex = Sex::Female;
  double height = 1.70;    // m
  double leg_length = 0;   // m, 0 = 0.530 height
  double mass = 0;         // kg, 0 = a body mass index of 22 at the height (body_mass); only forces in newtons use it
  SpeedSpec speed;
  std::string gait;        // empty: the age profile; else a built-in profile name or a gait file path
  std::string pattern;     // empty: the session's pattern
  // A recorded walk (a C3D file): the subject is that person's trial as measured, not a simulation. Its age
  // and height 0 and sex_given false take the file's (see analysis/lab_subject.h).
  std::string trial;
  bool sex_given = true;
  // The label of a recorded subject of the same session: this model walks with that person's age, sex,
  // height and measured speed (the age-matched model).
  std::string match;
  // Where the walk goes (no points: straight along +x) and the steps made longer or shorter on it.
  WalkPath path;
  std::vector<StepOverride> steps;
};

// The ranges the model is valid for (used by every loader, the CLI and the app, and shown in their
// messages). Adults: the walking pattern, the stage profiles and the speed laws are fitted to adults of
// 20-99 years; there is no child model. Heights and leg lengths of adults (the leg, hip joint height,
// 0.45-0.58 of the height in real cohorts). Walking speeds: below 0.3 m/s there is no gait data to
// calibrate against (people shuffle), above 2.5 m/s people run (the walk-run transition is near 2 m/s).
struct SubjectLimits {
  static constexpr double kAgeMin = 18, kAgeMax = 100;
  static constexpr double kHeightMin = 1.2, kHeightMax = 2.2;
  static constexpr double kLegMin = 0.55, kLegMax = 1.25;
  static constexpr double kLegRatioMin = 0.45, kLegRatioMax = 0.58;  // leg length / height
  static constexpr double kSpeedMin = 0.3, kSpeedMax = 2.5;
  // Steps a minute above which people do not walk (race walkers reach about 200 at world-record speed;
  // ordinary fast walking, about 140-150): a gait that needs more at its speed is refused.
  static constexpr double kCadenceMax = 180;
  static constexpr double kMassMin = 30, kMassMax = 250;  // kg
  static constexpr double kDefaultBmi = 22;               // kg/m^2, the middle of the normal range (WHO: 18.5-25)
  // Subjects compared at once, in a session file, on the command line and in the app.
  static constexpr int kSubjectsMax = 4;
};

struct ResolvedSubject {
  Subject subject;
  Body body;
  Profile profile;
  std::string profile_source;  // "age model (stage 2 (72-86))", a built-in name or a file path
  double preferred_speed = 0;  // from the speed law, m/s
  std::string speed_law;
  double speed_at(double t) const;  // requested speed at time t, m/s
};

// The subject's body mass (kg): its own, or a body mass index of 22 at its height.
double body_mass(const Subject& s);

// What is wrong with a subject's label, or "" if nothing: it must name the subject (not only spaces) and
// hold no control characters (a line break would break every table it is shown in).
std::string label_problem(const std::string& label);

// What is wrong with a leg length for a height (as a sentence, naming both and the adult range), or "".
std::string leg_length_problem(double leg_length, double height);

// Throws LoadError (from the gait file) or std::invalid_argument for impossible bodies.
ResolvedSubject resolve(const Subject& s, const SpeedLaw& law);

}  // namespace agewalk
