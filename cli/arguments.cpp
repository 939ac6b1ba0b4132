#include "cli/arguments.h"

#include "analysis/export.h"
#include "analysis/export_study.h"
#include "analysis/format.h"
#include "analysis/normative_fit.h"
#include "analysis/session.h"
#include "analysis/study.h"
#include "analysis/validation.h"
#include "engine/atomic_file.h"
#include "engine/error.h"
#include "engine/json_reader.h"
#include "engine/pattern.h"
#include "engine/profile.h"
#include "engine/speed_law.h"
#include "viz/contact_sheet.h"
#include "viz/curve_figure.h"
#include "viz/renderer.h"
#include "viz/video.h"
#include "viz/x_display.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

namespace agewalk::cli {

namespace {

std::string program_dir() {
  char buf[4096];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return ".";
  std::string p(buf, static_cast<std::size_t>(n));
  const auto slash = p.rfind('/');
  return slash == std::string::npos ? "." : p.substr(0, slash);
}

double parse_number(const std::string& spec, const std::string& key, const std::string& text, double lo, double hi) {
  double v = 0;
  const std::string where = "--subject " + spec;
  if (!parse_decimal(text, v))
    throw LoadError(where, key, "must be a number in [" + format_number(lo) + ", " + format_number(hi) + "], got '" + text + "'");
  if (v < lo || v > hi)
    throw LoadError(where, key, "must be in [" + format_number(lo) + ", " + format_number(hi) + "], got " + format_number(v));
  return v;
}

}  // namespace

// A numeric range check whose message names the range as the loaders do ("must be in [0.3, 2.5], got 0.1").
CLI::Validator in_range(double lo, double hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        double v = 0;
        if (!parse_decimal(text, v))
          return "must be a number in [" + format_number(lo) + ", " + format_number(hi) + "], got '" + text + "'";
        if (v < lo || v > hi)
          return "must be in [" + format_number(lo) + ", " + format_number(hi) + "], got " + format_number(v);
        return std::string();
      },
      "[" + format_number(lo) + ", " + format_number(hi) + "]");
}

// A name given, not an empty one (which would leave the default in place without a word).
CLI::Validator names_something(const std::string& what) {
  return CLI::Validator(
      [what](std::string& text) -> std::string {
        return text.empty() ? "is empty: name " + what + " (a built-in name or a file)" : std::string();
      },
      "NAME|FILE");
}

// A whole number in range, written in digits (a seed).
CLI::Validator whole_in_range(double lo, double hi) {
  char range[96];
  std::snprintf(range, sizeof range, "[%.0f, %.0f]", lo, hi);
  const std::string r = range;
  return CLI::Validator(
      [lo, hi, r](std::string& text) -> std::string {
        double v = 0;
        if (text.find_first_not_of("+0123456789") != std::string::npos || !parse_decimal(text, v))
          return "must be a whole number in " + r + ", got '" + text + "'";
        if (v < lo || v > hi) return "must be in " + r + ", got " + text;
        return std::string();
      },
      r);
}

// An even whole number in range (a video's sides: H.264 codes 2x2 blocks of colour).
CLI::Validator even_in_range(int lo, int hi) {
  const CLI::Validator range = in_range(lo, hi);
  return CLI::Validator(
      [range](std::string& text) -> std::string {
        std::string copy = text;
        const std::string out = range(copy);
        if (!out.empty()) return out;
        const double v = std::strtod(text.c_str(), nullptr);
        if (v != std::floor(v) || static_cast<long long>(v) % 2 != 0) return "must be even (H.264 video), got " + text;
        return std::string();
      },
      "even, [" + format_number(lo) + ", " + format_number(hi) + "]");
}

// The folder a file is to be written in must exist and be writable: said up front, with the real cause.
void check_writable_folder(const std::string& path) {
  if (path.empty()) throw WriteError("an empty file name: name the file to write");
  if (path == "-") throw WriteError("-: writing to the standard output is not supported: name a file");
  if (path.back() == '/' || std::filesystem::is_directory(path)) throw WriteError(path + ": is a folder: name a file in it");
  // Where the file goes: through a link, to the folder of the file it names (a device is refused here).
  const std::string target = write_target(path);
  const auto slash = target.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : slash == 0 ? "/" : target.substr(0, slash);
  struct stat st {};
  if (::stat(dir.c_str(), &st) != 0)
    throw WriteError(path + ": cannot create the file: the folder '" + dir + "' does not exist");
  if (!S_ISDIR(st.st_mode)) throw WriteError(path + ": cannot create the file: '" + dir + "' is not a folder");
  if (::access(dir.c_str(), W_OK) != 0)
    throw WriteError(path + ": cannot create the file: the folder '" + dir + "' is not writable");
}



namespace {

bool given_key(const std::vector<std::string>& keys, const char* k) {
  return std::find(keys.begin(), keys.end(), k) != keys.end();
}

}  // namespace

Subject parse_subject(const std::string& spec, int n) {
  using L = SubjectLimits;
  Subject s;
  s.label = "subject " + std::to_string(n);  // as a session names an unlabelled subject
  std::stringstream ss(spec);
  std::string item;
  std::vector<std::string> keys;
  std::string path_spec;
  double turn_radius = PathLimits::kTurnRadiusDefault;
  while (std::getline(ss, item, ',')) {
    const auto eq = item.find('=');
    if (eq == std::string::npos) throw LoadError("--subject " + spec, item, "must be written key=value");
    const std::string k = item.substr(0, eq), v = item.substr(eq + 1);
    if (given_key(keys, k.c_str())) throw LoadError("--subject " + spec, k, "is given twice");
    keys.push_back(k);
    if (k == "label") {
      if (const std::string problem = label_problem(v); !problem.empty()) throw LoadError("--subject " + spec, k, problem);
      s.label = v;
    }
    else if (k == "age") s.age = parse_number(spec, k, v, L::kAgeMin, L::kAgeMax);
    else if (k == "sex") {
      if (v != "female" && v != "male") throw LoadError("--subject " + spec, k, "must be female or male, got '" + v + "'");
      s.sex = v == "male" ? Sex::Male : Sex::Female;
    } else if (k == "height") s.height = parse_number(spec, k, v, L::kHeightMin, L::kHeightMax);
    else if (k == "leg_length") s.leg_length = parse_number(spec, k, v, L::kLegMin, L::kLegMax);
    else if (k == "mass") s.mass = parse_number(spec, k, v, L::kMassMin, L::kMassMax);
    else if (k == "speed") s.speed = parse_speed_spec(v, "--subject " + spec, k);
    else if (k == "gait") {
      check_gait_name("--subject " + spec, k, v);
      s.gait = v;
    }
    else if (k == "trial") s.trial = v;
    else if (k == "match") s.match = v;
    else if (k == "path") path_spec = v;
    else if (k == "turn_radius") turn_radius = parse_number(spec, k, v, PathLimits::kTurnRadiusMin, PathLimits::kTurnRadiusMax);
    else if (k == "steps") {
      try {
        s.steps = parse_steps_text(v);
      } catch (const std::invalid_argument& e) {
        throw LoadError("--subject " + spec, k, e.what());
      }
    } else
      throw LoadError("--subject " + spec, k,
                      "is not a known subject key; allowed: label, age, sex, height, leg_length, mass, speed, gait, trial, "
                      "match, path, turn_radius, steps");
  }
  if (!s.trial.empty())
    for (const char* k : {"path", "turn_radius", "steps"})
      if (given_key(keys, k))
        throw LoadError("--subject " + spec, k, "does not apply to a recorded trial (trial=), which walks as it was measured");
  if (given_key(keys, "turn_radius") && !given_key(keys, "path"))
    throw LoadError("--subject " + spec, "turn_radius", "needs a path (path=X:Z/X:Z/...) to turn on");
  if (given_key(keys, "path")) {
    try {
      s.path = parse_path_text(path_spec, turn_radius);
      if (s.path.points().empty()) throw std::invalid_argument("must be written X:Z/X:Z/... (m, at least two points), got ''");
    } catch (const std::invalid_argument& e) {
      throw LoadError("--subject " + spec, "path", e.what());
    }
  }
  // As in a session: a recorded trial walks as measured, a matched model as the person it is matched to.
  auto given = [&](const char* k) { return std::find(keys.begin(), keys.end(), k) != keys.end(); };
  if (!s.trial.empty() && !s.match.empty())
    throw LoadError("--subject " + spec, "trial", "a subject is either a recorded trial or a model matched to one (match=), not both");
  for (const char* k : {"speed", "gait", "leg_length", "path", "turn_radius", "steps"})
    if (!s.trial.empty() && given(k))
      throw LoadError("--subject " + spec, k, "does not apply to a recorded trial (trial=), which walks as it was measured");
  for (const char* k : {"age", "sex", "height", "speed", "leg_length"})
    if (!s.match.empty() && given(k))
      throw LoadError("--subject " + spec, k, "comes from the matched trial's person (match=" + s.match + ")");
  if (s.match.empty())
    if (const std::string problem = leg_length_problem(s.leg_length, s.height); !problem.empty())
      throw LoadError("--subject " + spec, "leg_length", problem + (given("height") ? "" : " (no height= given: the default)"));
  if (!s.trial.empty() || !s.match.empty()) {
    if (!given("age")) s.age = 0;
    if (!given("height")) s.height = 0;
    s.sex_given = given("sex");
  }
  return s;
}


void add_common(CLI::App* c, CommonArgs& o) {
  c->add_option("SESSION", o.session_file, "A session file (*.agewalk.json); --subject adds subjects to it");
  using L = SubjectLimits;
  c->add_option("--subject", o.subjects,
                "A subject as key=value pairs: label=NAME,age=Y,sex=female|male,height=M,leg_length=M,mass=KG,"
                "speed=M/S|preferred|ramp:FROM:TO:S,gait=FILE|identity|young|stage1|stage2|stage3 (mass: for forces "
                "in newtons; a body mass index of 22 without it); or a recorded walk, label=NAME,trial=FILE.c3d[,age=Y,"
                "sex=..,height=M] (what is not given comes from the file), and the model of the same person, "
                "label=NAME,match=THAT_LABEL. A model may follow a path, path=X:Z/X:Z/...[,turn_radius=M] (2-" +
                std::to_string(PathLimits::kPointsMax) + " floor points in m, within " + format_number(PathLimits::kCoordinateMax) +
                " m of the origin and at least 0.1 m apart, turning at most " + format_number(PathLimits::kTurnMax) +
                " deg at one point; turn radius " + format_number(PathLimits::kTurnRadiusMin) + "-" +
                format_number(PathLimits::kTurnRadiusMax) + " m, " + format_number(PathLimits::kTurnRadiusDefault) +
                " by default; without a path it walks along +x), and take single steps longer or shorter, "
                "steps=INDEX:SCALE/... (step 1 is the first step recorded, with the left foot; scales " +
                format_number(PathLimits::kStepScaleMin) + "-" + format_number(PathLimits::kStepScaleMax) + "). The model is "
                "valid for adults: age " + format_number(L::kAgeMin) + "-" + format_number(L::kAgeMax) + " years, height " +
                    format_number(L::kHeightMin) + "-" + format_number(L::kHeightMax) + " m, leg length " +
                    format_number(L::kLegMin) + "-" + format_number(L::kLegMax) + " m, walking speeds " +
                    format_number(L::kSpeedMin) + "-" + format_number(L::kSpeedMax) + " m/s, mass " +
                    format_number(L::kMassMin) + "-" + format_number(L::kMassMax) + " kg")
      ->take_all();
  // The built-in names as the engine lists them, the session's default first.
  auto choices = [](std::vector<std::string> names, const std::string& first) {
    std::string out = first + " (default)";
    for (const std::string& n : names)
      if (n != first) out += ", " + n;
    return out + ", or a file";
  };
  c->add_option("--pattern", o.pattern, "Walking pattern: " + choices(Pattern::builtin_names(), Session{}.pattern))
      ->check(names_something("a pattern"));
  c->add_option("--speed-law", o.speed_law, "Speed law: " + choices(SpeedLaw::builtin_names(), Session{}.speed_law))
      ->check(names_something("a speed law"));
  c->add_option("--match-speed", o.match_speed, "Speed-matched mode: walk every subject at this speed (m/s)")
      ->check(in_range(SubjectLimits::kSpeedMin, SubjectLimits::kSpeedMax));
  c->add_option("--strides", o.strides, "Strides recorded per subject")->check(in_range(2, 1000))->capture_default_str();
}

Session build_session(const CommonArgs& o) {
  Session s;
  if (!o.session_file.empty()) s = Session::load(o.session_file);
  if (o.session_file.empty() && o.subjects.empty()) {
    Subject d;
    d.label = "subject 1";
    s.subjects.push_back(d);
  }
  const std::size_t first_given = s.subjects.size();
  for (std::size_t i = 0; i < o.subjects.size(); ++i)
    s.subjects.push_back(parse_subject(o.subjects[i], static_cast<int>(s.subjects.size() + 1)));
  if (s.subjects.size() > static_cast<std::size_t>(SubjectLimits::kSubjectsMax))
    throw LoadError("--subject", "",
                    "at most " + std::to_string(SubjectLimits::kSubjectsMax) + " subjects can be compared at once (the session and --subject give " +
                        std::to_string(s.subjects.size()) + ")");
  for (std::size_t i = 0; i < s.subjects.size(); ++i)
    for (std::size_t k = 0; k < i; ++k)
      if (s.subjects[i].label == s.subjects[k].label)
        throw LoadError("--subject", "label", "\"" + s.subjects[i].label + "\" labels two subjects (" + std::to_string(k + 1) + " and " +
                                                  std::to_string(i + 1) + "): give each a label of its own");
  check_matches(s.subjects, "--subject");
  // Without a session, the title says who walks: "young (25 y) and old (85 y)".
  if (o.session_file.empty()) {
    s.title.clear();
    for (std::size_t i = 0; i < s.subjects.size(); ++i) {
      const Subject& q = s.subjects[i];
      if (i > 0) s.title += i + 1 == s.subjects.size() ? " and " : ", ";
      s.title += q.label;
      if (q.trial.empty() && q.match.empty()) s.title += " (" + format_number(q.age) + " y)";
    }
  }
  if (!o.pattern.empty()) {
    check_pattern_name("--pattern", "", o.pattern);
    s.pattern = o.pattern;
  }
  if (!o.speed_law.empty()) {
    check_speed_law_name("--speed-law", "", o.speed_law);
    s.speed_law = o.speed_law;
  }
  if (o.match_speed > 0) s.match_speed = o.match_speed;
  // A gait given on the command line, with the pattern it personifies (the session's or --pattern); and the
  // session's own gaits again when --pattern has changed what they personify.
  for (std::size_t i = 0; i < s.subjects.size(); ++i) {
    const Subject& q = s.subjects[i];
    if (q.gait.empty() || (i < first_given && (o.pattern.empty() || !q.pattern.empty()))) continue;
    const std::string source = i >= first_given ? "--subject " + o.subjects[i - first_given] : "--pattern " + o.pattern;
    const std::string key = i >= first_given ? "gait" : "subjects[" + std::to_string(i) + "].gait";
    check_gait_angles(source, key, q.pattern.empty() ? s.pattern : q.pattern, q.gait);
  }
  // A speed faster than a body walks with its pattern (its RV above the pattern's range: people run there), or
  // a gait that would step faster than people walk, said with the option or key that asked for it.
  const SpeedLaw law = SpeedLaw::named_or_file(s.speed_law);
  for (std::size_t i = 0; i < s.subjects.size(); ++i) {
    const Subject& q = s.subjects[i];
    if (!q.trial.empty() || !q.match.empty()) continue;
    const ResolvedSubject r = resolve(q, law);
    double fastest = fastest_speed(q, r.preferred_speed);
    // At the preferred speed it is the gait that steps too fast; else the speed asked for.
    const std::string field = q.speed.kind == SpeedSpec::Kind::Preferred ? "gait" : "speed";
    std::string source = i >= first_given ? "--subject " + o.subjects[i - first_given] : o.session_file;
    std::string key = i >= first_given ? field : "subjects[" + std::to_string(i) + "]." + field;
    if (s.match_speed) {
      fastest = *s.match_speed;
      source = o.match_speed > 0 ? "--match-speed" : o.session_file;
      key = o.match_speed > 0 ? "" : "match_speed";
    }
    const std::string problem = walking_problem(r, Pattern::named_or_file(q.pattern.empty() ? s.pattern : q.pattern), fastest);
    if (!problem.empty()) throw LoadError(source, key, "subject '" + q.label + "': " + problem);
  }
  return s;
}


// "a,b, c" -> {"a", "b", "c"}
std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::string item;
  for (char ch : text + ",") {
    if (ch == ',') {
      if (!item.empty()) out.push_back(item);
      item.clear();
    } else if (ch != ' ') {
      item += ch;
    }
  }
  return out;
}

void check_extension(const std::string& path, const std::vector<std::string>& allowed, const std::string& what,
                     const std::string& option) {
  const auto dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));  // "x.PNG" too
  for (const std::string& a : allowed)
    if (ext == a) return;
  throw LoadError(option + " " + path, "", what);
}

RenderOptions view_options(const Session& session, const ViewArgs& v, int width, int height) {
  RenderOptions ropt = render_options(session);
  ropt.width = width;
  ropt.height = height;
  // A name the views do not know is said with the option that gave it.
  auto option = [](const char* name, auto parse) {
    try {
      return parse();
    } catch (const std::invalid_argument& e) {
      throw LoadError(name, "", e.what());
    }
  };
  if (!v.layout.empty()) ropt.layout = option("--layout", [&] { return parse_layout(v.layout); });
  if (!v.camera.empty()) ropt.camera = option("--camera", [&] { return parse_camera(v.camera); });
  ropt.style.phases = v.phases;
  if (!v.body.empty()) ropt.style.body = option("--body", [&] { return parse_body_look(v.body); });
  if (v.forces) ropt.style.forces = true;
  if (!v.charts.empty())
    ropt.charts = v.charts == "none" ? std::vector<ChartKind>{} : option("--charts", [&] { return parse_charts(split_list(v.charts)); });
  return ropt;
}

// Rendering needs an X server: said before anything is rendered, so that a bad run writes nothing.
void require_x_display(const char* what) {
  if (x_display()) return;
  throw LoadError(what, "",
                  "needs an X server and none could be opened (DISPLAY='" +
                      std::string(std::getenv("DISPLAY") ? std::getenv("DISPLAY") : "") + "'): run it under xvfb-run -a");
}

void add_views(CLI::App* c, ViewArgs& v) {
  c->add_flag("--phases", v.phases, "Label the gait phases (LR, MSt, TSt, PSw, ISw, MSw, TSw) on the charts");
  c->add_flag("--forces", v.forces,
              "Draw each foot's ground reaction force (estimated from the motion) as an arrow from its centre of "
              "pressure, half a metre per body weight, with the stance's earlier vectors behind it (a butterfly)");
  auto names = [](const auto& list) { return std::vector<std::string>(list.begin(), list.end()); };
  auto joined = [](const auto& list) {
    std::string s;
    for (const char* n : list) s += std::string(s.empty() ? "" : ", ") + n;
    return s;
  };
  c->add_option("--layout", v.layout, joined(kLayoutNames) + " (lanes: one scene; ghost: B over A)")
      ->check(CLI::IsMember(names(kLayoutNames)));
  c->add_option("--camera", v.camera, "Camera preset: " + joined(kCameraNames))->check(CLI::IsMember(names(kCameraNames)));
  c->add_option("--body", v.body, "How the walkers are drawn: " + joined(kBodyLookNames) +
                                      " (both: a translucent body over the skeleton)")
      ->check(CLI::IsMember(names(kBodyLookNames)));
  c->add_option("--charts", v.charts, "Comma-separated charts along the bottom, or none: " + joined(kChartNames));
}

// data/reference/REL from the working folder, the source tree or beside the program (bin/../share/agewalk,
// or the build tree's bin/../..); the working folder's path when none has it, so that the error names it.
std::string reference_file(const std::string& rel) {
  const std::string name = "data/reference/" + rel;
  const std::string dir = program_dir();
  for (const std::string& base : {std::string("."), std::string(AGEWALK_SOURCE_DIR), dir + "/../share/agewalk", dir + "/../.."}) {
    const std::string path = base + "/" + name;
    if (std::FILE* f = std::fopen(path.c_str(), "rb")) {
      std::fclose(f);
      return base == "." ? name : path;
    }
  }
  return name;
}

}  // namespace agewalk::cli
