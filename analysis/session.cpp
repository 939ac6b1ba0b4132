#include "analysis/session.h"

#include "engine/atomic_file.h"
#include "engine/builtin_data.h"
#include "engine/error.h"
#include "engine/json_reader.h"
#include "engine/pattern.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace agewalk {

namespace {

template <std::size_t N>
bool one_of(const std::array<const char*, N>& names, const std::string& v) {
  for (const char* n : names)
    if (v == n) return true;
  return false;
}
template <std::size_t N>
std::string list(const std::array<const char*, N>& names) {
  std::string out;
  for (std::size_t i = 0; i < N; ++i) out += std::string(i ? (i + 1 == N ? " or " : ", ") : "") + "\"" + names[i] + "\"";
  return out;
}

using L = SubjectLimits;

std::string range(double lo, double hi) { return "[" + format_number(lo) + ", " + format_number(hi) + "]"; }

double parse_speed_number(const std::string& t, const std::string& file, const std::string& key) {
  double v = 0;
  if (!parse_decimal(t, v))
    throw LoadError(file, key, "must be \"preferred\", a speed in m/s in " + range(L::kSpeedMin, L::kSpeedMax) +
                                   " or \"ramp:FROM:TO:SECONDS\"; got '" + t + "'");
  if (v < L::kSpeedMin || v > L::kSpeedMax)
    throw LoadError(file, key, "must be a walking speed in " + range(L::kSpeedMin, L::kSpeedMax) + " m/s, got " + format_number(v));
  return v;
}

}  // namespace

void check_matches(const std::vector<Subject>& subjects, const std::string& file) {
  std::string recorded;
  for (const Subject& s : subjects)
    if (!s.trial.empty()) recorded += (recorded.empty() ? "\"" : ", \"") + s.label + "\"";
  for (std::size_t i = 0; i < subjects.size(); ++i) {
    const std::string& m = subjects[i].match;
    if (m.empty()) continue;
    const auto it = std::find_if(subjects.begin(), subjects.end(), [&](const Subject& s) { return s.label == m; });
    if (std::count_if(subjects.begin(), subjects.end(), [&](const Subject& s) { return s.label == m; }) > 1)
      throw LoadError(file, "subjects[" + std::to_string(i) + "].match",
                      "names \"" + m + "\", which labels more than one subject: give the recorded one a label of its own");
    if (it == subjects.end() || it->trial.empty())
      throw LoadError(file, "subjects[" + std::to_string(i) + "].match",
                      "must name a recorded subject (one with a \"trial\") of this session, got \"" + m + "\"" +
                          (recorded.empty() ? std::string(" (it has none)") : " (recorded: " + recorded + ")"));
  }
}

SpeedSpec parse_speed_spec(const std::string& text, const std::string& file, const std::string& key) {
  SpeedSpec s;
  if (text == "preferred") {
    s.kind = SpeedSpec::Kind::Preferred;
  } else if (text.rfind("ramp:", 0) == 0) {
    std::stringstream ss(text.substr(5));
    std::string a, b, c;
    if (!std::getline(ss, a, ':') || !std::getline(ss, b, ':') || !std::getline(ss, c))
      throw LoadError(file, key, "a ramp is written ramp:FROM:TO:SECONDS, got '" + text + "'");
    s.kind = SpeedSpec::Kind::Ramp;
    s.from = parse_speed_number(a, file, key);
    s.to = parse_speed_number(b, file, key);
    if (!parse_decimal(c, s.duration) || !(s.duration > 0 && s.duration <= 3600))
      throw LoadError(file, key, "a ramp's duration must be in (0, 3600] s, got '" + c + "'");
  } else {
    s.kind = SpeedSpec::Kind::Value;
    s.value = parse_speed_number(text, file, key);
  }
  return s;
}

Session Session::from_json_text(std::string_view text, const std::string& file) {
  const nlohmann::json j = parse_json(text, file);
  const JsonReader r(j, file);
  r.expect_object();
  // Another of the project's files opened as a session: say what it is and where it goes.
  if (j.contains("format") && j["format"].is_string()) {
    const std::string f = j["format"].get<std::string>();
    if (f.rfind("agewalk-gait/", 0) == 0)
      throw LoadError(file, "", "this is a gait file, not a session: give it to a subject (\"gait\": \"FILE\" in a "
                                "session, --subject gait=FILE, or the subject's gait file in the app)");
    if (f.rfind("agewalk-pattern/", 0) == 0)
      throw LoadError(file, "", "this is a walking pattern, not a session: use it with --pattern FILE or "
                                "\"pattern\": \"FILE\" in a session");
    if (f.rfind("agewalk-speed-law/", 0) == 0)
      throw LoadError(file, "", "this is a speed law, not a session: use it with --speed-law FILE or "
                                "\"speed_law\": \"FILE\" in a session");
    if (const char* kind = kind_of_format(f); kind && f.rfind("agewalk-session/", 0) != 0)
      throw LoadError(file, "", std::string("this is ") + kind + " (\"format\": \"" + f + "\"), not a session");
  }
  r.allow_only({"format", "title", "pattern", "speed_law", "duration_s", "match_speed_mps", "seed", "subjects",
                "video", "charts"});
  r.expect_format(kFormat);
  Session s;
  s.title = r.string_or("title", s.title);
  s.pattern = r.string_or("pattern", s.pattern);
  s.speed_law = r.string_or("speed_law", s.speed_law);
  s.duration = r.number_or("duration_s", s.duration, 0.5, 3600);
  if (r.has("match_speed_mps")) s.match_speed = r.at("match_speed_mps").number(L::kSpeedMin, L::kSpeedMax);
  if (r.has("seed")) s.seed = static_cast<std::uint32_t>(r.integer("seed", 0, 2147483647));
  const JsonReader subjects = r.at("subjects");
  subjects.expect_array(1, SubjectLimits::kSubjectsMax);
  for (std::size_t i = 0; i < subjects.size(); ++i) {
    const JsonReader q = subjects.at(i);
    q.allow_only({"label", "age", "sex", "height", "leg_length", "mass", "speed", "gait", "pattern", "trial", "match",
                  "path", "turn_radius", "steps"});
    Subject sub;
    sub.label = q.string_or("label", "subject " + std::to_string(i + 1));
    const std::string where = "subjects[" + std::to_string(i) + "]";
    if (const std::string problem = label_problem(sub.label); !problem.empty())
      throw LoadError(file, where + ".label", problem);
    sub.trial = q.string_or("trial", "");
    sub.match = q.string_or("match", "");
    if (!sub.trial.empty() && !sub.match.empty())
      throw LoadError(file, where, "is either a recorded trial (\"trial\") or a model matched to one (\"match\"), not both");
    // A recorded subject walked as the file shows: no simulation keys. A matched model takes the person's.
    for (const char* key : {"speed", "gait", "pattern", "leg_length", "path", "turn_radius", "steps"})
      if (!sub.trial.empty() && q.has(key))
        throw LoadError(file, where + "." + key, "does not apply to a recorded trial (\"trial\"), which walks as it was measured");
    for (const char* key : {"age", "sex", "height", "speed", "leg_length"})
      if (!sub.match.empty() && q.has(key))
        throw LoadError(file, where + "." + key, "comes from the matched trial's person (\"match\": \"" + sub.match + "\")");
    const bool given_by_other = !sub.trial.empty() || !sub.match.empty();
    sub.age = given_by_other ? (q.has("age") ? q.at("age").number(L::kAgeMin, L::kAgeMax) : 0.0)
                             : q.number("age", L::kAgeMin, L::kAgeMax);
    const std::string sex = q.string_or("sex", "female");
    if (sex != "female" && sex != "male") q.at("sex").fail("must be \"female\" or \"male\", got \"" + sex + "\"");
    sub.sex = sex == "male" ? Sex::Male : Sex::Female;
    sub.sex_given = !given_by_other || q.has("sex");
    sub.height = given_by_other ? (q.has("height") ? q.at("height").number(L::kHeightMin, L::kHeightMax) : 0.0)
                                : q.number_or("height", sub.height, L::kHeightMin, L::kHeightMax);
    if (q.has("leg_length")) {
      sub.leg_length = q.at("leg_length").number(L::kLegMin, L::kLegMax);
      if (const std::string problem = leg_length_problem(sub.leg_length, sub.height); !problem.empty())
        q.at("leg_length").fail(problem + (q.has("height") ? "" : " (no \"height\" given: the default)"));
    }
    if (q.has("mass")) sub.mass = q.at("mass").number(L::kMassMin, L::kMassMax);
    if (q.has("speed")) {
      const JsonReader sp = q.at("speed");
      if (sp.json().is_number()) {
        sub.speed.kind = SpeedSpec::Kind::Value;
        sub.speed.value = sp.number(L::kSpeedMin, L::kSpeedMax);
      } else if (sp.json().is_string()) {
        sub.speed = parse_speed_spec(sp.string(), file, sp.path());
      } else {
        sp.expect_object();
        sp.allow_only({"ramp"});
        const JsonReader ramp = sp.at("ramp");
        ramp.allow_only({"from", "to", "duration_s"});
        sub.speed.kind = SpeedSpec::Kind::Ramp;
        sub.speed.from = ramp.number("from", L::kSpeedMin, L::kSpeedMax);
        sub.speed.to = ramp.number("to", L::kSpeedMin, L::kSpeedMax);
        sub.speed.duration = ramp.number("duration_s", 0, 3600, true);
      }
    }
    sub.gait = q.string_or("gait", "");
    sub.pattern = q.string_or("pattern", "");
    if (q.has("turn_radius") && !q.has("path")) q.at("turn_radius").fail("needs a \"path\" to turn on");
    if (q.has("path")) {
      const JsonReader pa = q.at("path");
      pa.expect_array(2, PathLimits::kPointsMax);
      std::vector<glm::dvec2> points;
      for (std::size_t k = 0; k < pa.size(); ++k) {
        const JsonReader pt = pa.at(k);
        pt.expect_array(2, 2);
        points.push_back({pt.at(std::size_t{0}).number(-PathLimits::kCoordinateMax, PathLimits::kCoordinateMax),
                          pt.at(std::size_t{1}).number(-PathLimits::kCoordinateMax, PathLimits::kCoordinateMax)});
      }
      const double radius = q.number_or("turn_radius", PathLimits::kTurnRadiusDefault, PathLimits::kTurnRadiusMin,
                                        PathLimits::kTurnRadiusMax);
      try {
        sub.path = WalkPath::through(points, radius);
      } catch (const std::invalid_argument& e) {
        pa.fail(e.what());
      }
    }
    if (q.has("steps")) {
      const JsonReader st = q.at("steps");
      st.expect_array(0, PathLimits::kStepsMax);
      for (std::size_t k = 0; k < st.size(); ++k) {
        const JsonReader o = st.at(k);
        o.allow_only({"index", "length_scale"});
        sub.steps.push_back({o.integer("index", 1, PathLimits::kStepIndexMax),
                             o.number("length_scale", PathLimits::kStepScaleMin, PathLimits::kStepScaleMax)});
      }
      if (const std::string problem = steps_problem(sub.steps); !problem.empty()) st.fail(problem);
    }
    for (std::size_t k = 0; k < s.subjects.size(); ++k)
      if (s.subjects[k].label == sub.label)
        throw LoadError(file, where + ".label", "\"" + sub.label + "\" already labels subject " + std::to_string(k + 1) +
                                                    " (subjects[" + std::to_string(k) + "]): every subject needs a label of its own");
    s.subjects.push_back(sub);
  }
  check_matches(s.subjects, file);
  if (r.has("video")) {
    const JsonReader v = r.at("video");
    v.allow_only({"width", "height", "fps", "layout", "playback_speed", "camera", "body", "forces"});
    s.video.width = v.has("width") ? v.integer("width", 640, 7680) : s.video.width;
    s.video.height = v.has("height") ? v.integer("height", 360, 4320) : s.video.height;
    // H.264 codes whole 2x2 blocks of colour: the video's sides must be even.
    for (const char* side : {"width", "height"})
      if (v.has(side) && v.integer(side, 0, 1 << 20) % 2 != 0)
        v.at(side).fail("must be even (H.264 video), got " + std::to_string(v.integer(side, 0, 1 << 20)));
    s.video.fps = v.number_or("fps", s.video.fps, 1, 120);  // as render --fps takes it
    s.video.layout = v.string_or("layout", s.video.layout);
    if (!one_of(kLayoutNames, s.video.layout))
      v.at("layout").fail("must be one of " + list(kLayoutNames) + ", got \"" + s.video.layout + "\"");
    s.video.playback_speed = v.number_or("playback_speed", 1.0, 0.05, 4.0);
    s.video.camera = v.string_or("camera", s.video.camera);
    if (!one_of(kCameraNames, s.video.camera))
      v.at("camera").fail("must be one of " + list(kCameraNames) + ", got \"" + s.video.camera + "\"");
    s.video.body = v.string_or("body", s.video.body);
    if (v.has("forces")) s.video.forces = v.at("forces").boolean();
    if (!one_of(kBodyLookNames, s.video.body))
      v.at("body").fail("must be one of " + list(kBodyLookNames) + ", got \"" + s.video.body + "\"");
  }
  if (r.has("charts")) {
    const JsonReader c = r.at("charts");
    c.expect_array(0, 16);
    s.charts.clear();
    for (std::size_t i = 0; i < c.size(); ++i) {
      s.charts.push_back(c.at(i).string());
      if (!one_of(kChartNames, s.charts.back()))
        c.at(i).fail("must be one of " + list(kChartNames) + ", got \"" + s.charts.back() + "\"");
    }
  }
  return s;
}

namespace {

template <class T>
void check_named(const std::string& file, const std::string& key, const std::string& name) {
  try {
    (void)T::named_or_file(name);
  } catch (const LoadError& e) {
    if (e.file().empty() || e.file().rfind("built-in ", 0) == 0) throw LoadError(file, key, e.detail());
    throw LoadError(file, key, "names " + e.file() + (e.key().empty() ? "" : ", whose key '" + e.key() + "'") + ": " + e.detail());
  }
}

}  // namespace

void check_pattern_name(const std::string& source, const std::string& key, const std::string& name) {
  check_named<Pattern>(source, key, name);
}
void check_speed_law_name(const std::string& source, const std::string& key, const std::string& name) {
  check_named<SpeedLaw>(source, key, name);
}
void check_gait_name(const std::string& source, const std::string& key, const std::string& name) {
  check_named<Profile>(source, key, name);
}

void check_gait_angles(const std::string& source, const std::string& key, const std::string& pattern,
                       const std::string& gait) {
  check_gait_angles(source, key, Pattern::named_or_file(pattern), pattern, Profile::named_or_file(gait), gait);
}

void check_gait_angles(const std::string& source, const std::string& key, const Pattern& p,
                       const std::string& pattern, const Profile& profile, const std::string& gait) {
  struct Range {
    Dof dof;
    const char* name;
    double lo, hi;  // deg
  };
  // Generous bounds of the sagittal joints in walking (a knee may hyperextend a few degrees, not bend back).
  static const Range ranges[] = {{Dof::HipFlexion, "hip flexion", -40.0, 90.0},
                                 {Dof::KneeFlexion, "knee flexion", -10.0, 110.0},
                                 {Dof::AnkleFlexion, "ankle dorsiflexion", -50.0, 40.0}};
  for (const ProfileKey& k : profile.keys()) {
    const double rv = std::clamp(k.rv, 0.05, p.laws().rv_max);
    Personification pers;
    profile.at(rv, pers);
    const double rds = p.laws().relative_support(p.laws().cycle_duration(rv));
    for (const Range& r : ranges) {
      for (int i = 0; i < 100; ++i) {
        const double a = pers.apply(r.dof, p.evaluate(r.dof, rv, rds, i / 100.0));
        if (a >= r.lo && a <= r.hi) continue;
        char b[200];
        std::snprintf(b, sizeof b, " makes the %s %.1f deg at %d %% of the cycle at RV %.2f%s with the ", r.name, a, i, k.rv,
                      r.dof == Dof::KneeFlexion && a < r.lo ? " (the knee bent backwards)" : "");
        throw LoadError(source, key, gait + b + pattern + " pattern; it must stay within " + range(r.lo, r.hi) + " deg");
      }
    }
  }
}

Session Session::load(const std::string& path) {
  Session s = from_json_text(read_text_file(path), path);
  const auto slash = path.find_last_of('/');
  s.folder = slash == std::string::npos ? "." : path.substr(0, slash);
  // Gait files and trials are named relative to the session file; held as absolute paths, so that the session
  // saved elsewhere still finds them (save() writes them relative to its new place).
  auto beside = [&](const std::string& name) {
    return std::filesystem::absolute(std::filesystem::path(s.folder) / name).lexically_normal().string();
  };
  for (Subject& sub : s.subjects) {
    if (!sub.gait.empty() && sub.gait[0] != '/' &&
        (sub.gait.find('/') != std::string::npos || sub.gait.find(".json") != std::string::npos))
      sub.gait = beside(sub.gait);
    if (!sub.trial.empty() && sub.trial[0] != '/') sub.trial = beside(sub.trial);
  }
  // The patterns, speed laws and gaits the session names, loaded once here: a wrong name or a file that is not
  // there is said with the session's file and key, and no part of the session is taken.
  check_named<Pattern>(path, "pattern", s.pattern);
  check_named<SpeedLaw>(path, "speed_law", s.speed_law);
  for (std::size_t i = 0; i < s.subjects.size(); ++i) {
    const Subject& sub = s.subjects[i];
    const std::string where = "subjects[" + std::to_string(i) + "].";
    if (!sub.pattern.empty()) check_named<Pattern>(path, where + "pattern", sub.pattern);
    if (!sub.gait.empty()) {
      check_named<Profile>(path, where + "gait", sub.gait);
      check_gait_angles(path, where + "gait", sub.pattern.empty() ? s.pattern : sub.pattern, sub.gait);
    }
  }
  return s;
}

namespace {

// A subject's path and step overrides, when it has them.
void write_walk(nlohmann::ordered_json& q, const Subject& s) {
  if (!s.path.points().empty()) {
    q["path"] = nlohmann::ordered_json::array();
    for (const glm::dvec2& p : s.path.points()) q["path"].push_back({p.x, p.y});
    q["turn_radius"] = s.path.turn_radius();
  }
  if (!s.steps.empty()) {
    q["steps"] = nlohmann::ordered_json::array();
    for (const StepOverride& o : s.steps) q["steps"].push_back({{"index", o.index}, {"length_scale", o.length_scale}});
  }
}

}  // namespace

std::string Session::to_json_text() const {
  nlohmann::ordered_json j;
  j["format"] = kFormat;
  j["title"] = title;
  j["pattern"] = pattern;
  j["speed_law"] = speed_law;
  j["duration_s"] = duration;
  if (match_speed) j["match_speed_mps"] = *match_speed;
  j["seed"] = seed;
  j["subjects"] = nlohmann::ordered_json::array();
  for (const Subject& s : subjects) {
    nlohmann::ordered_json q;
    q["label"] = s.label;
    if (!s.trial.empty()) q["trial"] = s.trial;
    if (!s.match.empty()) {
      q["match"] = s.match;
      if (s.mass > 0) q["mass"] = s.mass;
      if (!s.gait.empty()) q["gait"] = s.gait;
      if (!s.pattern.empty()) q["pattern"] = s.pattern;
      write_walk(q, s);
      j["subjects"].push_back(q);
      continue;
    }
    if (s.age > 0) q["age"] = s.age;
    if (s.sex_given) q["sex"] = std::string(name(s.sex));
    if (s.height > 0) q["height"] = s.height;
    if (!s.trial.empty()) {
      if (s.mass > 0) q["mass"] = s.mass;
      j["subjects"].push_back(q);
      continue;
    }
    if (s.leg_length > 0) q["leg_length"] = s.leg_length;
    if (s.mass > 0) q["mass"] = s.mass;
    switch (s.speed.kind) {
      case SpeedSpec::Kind::Preferred: q["speed"] = "preferred"; break;
      case SpeedSpec::Kind::Value: q["speed"] = s.speed.value; break;
      case SpeedSpec::Kind::Ramp:
        q["speed"] = {{"ramp", {{"from", s.speed.from}, {"to", s.speed.to}, {"duration_s", s.speed.duration}}}};
        break;
    }
    if (!s.gait.empty()) q["gait"] = s.gait;
    if (!s.pattern.empty()) q["pattern"] = s.pattern;
    write_walk(q, s);
    j["subjects"].push_back(q);
  }
  j["video"] = {{"width", video.width}, {"height", video.height}, {"fps", video.fps}, {"layout", video.layout},
                {"playback_speed", video.playback_speed}, {"camera", video.camera}, {"body", video.body},
                {"forces", video.forces}};
  j["charts"] = charts;
  return j.dump(2) + "\n";
}

void Session::save(const std::string& path) const {
  // Files the subjects name, relative to where the session is written (as a user would write them).
  Session out = *this;
  const auto slash = path.find_last_of('/');
  const std::filesystem::path dest = std::filesystem::absolute(slash == std::string::npos ? "." : path.substr(0, slash)).lexically_normal();
  auto relative = [&](std::string& name) {
    if (name.empty() || name[0] != '/') return;
    const std::filesystem::path r = std::filesystem::path(name).lexically_relative(dest);
    if (!r.empty()) name = r.string();
  };
  for (Subject& sub : out.subjects) {
    if (builtin::is_path(sub.gait)) relative(sub.gait);
    relative(sub.trial);
  }
  write_file_atomic(path, out.to_json_text());
}


namespace {

// "a:b/c:d/...": pairs of numbers.
std::vector<std::pair<double, double>> parse_pairs(const std::string& text, const char* form) {
  std::vector<std::pair<double, double>> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, '/')) {
    const auto colon = item.find(':');
    const std::string a = colon == std::string::npos ? item : item.substr(0, colon);
    const std::string b = colon == std::string::npos ? "" : item.substr(colon + 1);
    double x = 0, y = 0;
    if (!parse_decimal(a, x) || !parse_decimal(b, y))
      throw std::invalid_argument(std::string("must be written ") + form + ", got '" + text + "'");
    out.emplace_back(x, y);
  }
  return out;
}

std::string number_text(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

}  // namespace

WalkPath parse_path_text(const std::string& text, double turn_radius) {
  if (text.find_first_not_of(" ") == std::string::npos) return WalkPath();
  std::vector<glm::dvec2> points;
  for (const auto& [x, z] : parse_pairs(text, "X:Z/X:Z/... (m, at least two points)")) points.push_back({x, z});
  return WalkPath::through(points, turn_radius);
}

std::vector<StepOverride> parse_steps_text(const std::string& text) {
  std::vector<StepOverride> steps;
  if (text.find_first_not_of(" ") == std::string::npos) return steps;
  for (const auto& [index, scale] : parse_pairs(text, "INDEX:SCALE/INDEX:SCALE/... (e.g. 7:1.3)")) {
    if (index != std::floor(index) || index < 1 || index > PathLimits::kStepIndexMax)
      throw std::invalid_argument("a step index is a whole number in [1, " + std::to_string(PathLimits::kStepIndexMax) +
                                  "], got " + number_text(index));
    steps.push_back({static_cast<int>(index), scale});
  }
  if (const std::string problem = steps_problem(steps); !problem.empty()) throw std::invalid_argument(problem);
  return steps;
}

std::string path_text(const WalkPath& path) {
  std::string out;
  for (const glm::dvec2& p : path.points()) out += (out.empty() ? "" : "/") + number_text(p.x) + ":" + number_text(p.y);
  return out;
}

std::string steps_text(const std::vector<StepOverride>& steps) {
  std::string out;
  for (const StepOverride& s : steps)
    out += (out.empty() ? "" : "/") + std::to_string(s.index) + ":" + number_text(s.length_scale);
  return out;
}

}  // namespace agewalk
