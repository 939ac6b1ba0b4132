#include "analysis/trial_info.h"

#include "analysis/format.h"
#include "engine/error.h"
#include "engine/json_reader.h"
#include "engine/subject.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace agewalk {

namespace {

// The file's bytes, up to 1 GiB (labs' files run to hundreds of MB).
std::string read_binary_file(const std::string& path) {
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(st)) throw LoadError(path, "", "cannot open the file: it does not exist");
  if (std::filesystem::is_directory(st)) throw LoadError(path, "", "is a directory, not a file");
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > (std::uintmax_t{1} << 30)) throw LoadError(path, "", "is larger than 1 GiB");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw LoadError(path, "", "cannot open the file for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

namespace {

std::string upper(std::string s) {
  for (char& ch : s) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  return s;
}

}  // namespace

FilePerson person_in_file(const C3dFile& file) {
  using L = SubjectLimits;
  FilePerson p;
  // The first parameter found of `names` (GROUP:NAME, any case), as the file spells it.
  auto find = [&](std::initializer_list<const char*> names) -> std::pair<std::string, const C3dParameter*> {
    for (const char* n : names)
      for (const auto& [key, param] : file.parameters)
        if (upper(key) == n) return {key, &param};
    return {"", nullptr};
  };
  auto found = [&](const std::string& key, std::string& from) { from = key, p.sources.push_back(key); };
  auto refused = [&](const std::string& why, std::string& problem) { problem = why, p.problems.push_back(why); };
  // A number of one of `names`, read by `value` (NaN when it is none) and kept when within [lo, hi] `unit`.
  auto number = [&](std::initializer_list<const char*> names, auto value, double lo, double hi, const char* unit,
                    std::optional<double>& out, std::string& from, std::string& problem) {
    const auto [key, param] = find(names);
    if (!param) return;
    if (param->numbers.empty() || !std::isfinite(param->numbers.front())) return refused(key + ": not a number", problem);
    const double raw = param->numbers.front(), v = value(raw);
    if (!(v >= lo && v <= hi))
      return refused(key + " " + format_number("%g", raw) + ": outside the model's " + format_number("%g", lo) + "-" +
                         format_number("%g", hi) + " " + unit, problem);
    out = v;
    found(key, from);
  };
  auto as_is = [](double v) { return v; };
  number({"SUBJECTS:AGE", "SUBJECT:AGE", "PROCESSING:AGE"}, as_is, L::kAgeMin, L::kAgeMax, "years", p.age, p.age_from,
         p.age_problem);
  // In m, cm or mm.
  number({"SUBJECTS:HEIGHT", "SUBJECT:HEIGHT", "PROCESSING:HEIGHT"},
         [](double v) { return v <= 3 ? v : v >= 100 && v <= 300 ? v / 100 : v >= 1000 ? v / 1000 : -1; }, L::kHeightMin,
         L::kHeightMax, "m (in m, cm or mm)", p.height_m, p.height_from, p.height_problem);
  number({"SUBJECTS:MASS", "SUBJECTS:WEIGHT", "SUBJECT:MASS", "SUBJECT:WEIGHT", "PROCESSING:BODYMASS", "PROCESSING:MASS"}, as_is,
         L::kMassMin, L::kMassMax, "kg", p.mass_kg, p.mass_from, p.mass_problem);
  const auto [key, param] = find({"SUBJECTS:SEX", "SUBJECTS:GENDER", "SUBJECT:SEX", "SUBJECT:GENDER", "PROCESSING:SEX", "PROCESSING:GENDER"});
  if (param) {
    const std::string v = param->strings.empty() ? "" : upper(param->strings.front());
    if (v == "F" || v == "FEMALE" || v == "W" || v == "WOMAN") p.sex = Sex::Female, found(key, p.sex_from);
    else if (v == "M" || v == "MALE" || v == "MAN") p.sex = Sex::Male, found(key, p.sex_from);
    else refused(key + " '" + (param->strings.empty() ? "" : param->strings.front()) + "': not female or male", p.sex_problem);
  }
  return p;
}

TrialInfo describe_trial(const std::string& path, const std::vector<MarkerSet>& extra_sets) {
  const auto dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot);
  for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (ext != ".c3d")
    throw LoadError(path, "", "is not a C3D file (.c3d): trial info and trial compare read C3D; an OpenSim .mot/.sto or the project's CSV is read as a session's subject (\"trial\": FILE, or --subject trial=FILE)");
  TrialInfo t;
  t.path = path;
  t.file = read_c3d_file(read_binary_file(path), path);
  std::vector<MarkerSet> sets = builtin_marker_sets();
  sets.insert(sets.end(), extra_sets.begin(), extra_sets.end());
  t.marker_set = recognise_marker_set(t.file.labels, sets);
  t.person = person_in_file(t.file);
  try {
    const double rate = t.file.analog_rate > 0 ? t.file.analog_rate : 1.0;
    // On the file's clock, as its events: frame 1 at time 0.
    const double start = t.file.point_rate > 0 ? (t.file.first_frame - 1) / t.file.point_rate : 0.0;
    for (const ForcePlate& p : force_plates(t.file, path)) {
      PlateSummary s;
      s.type = p.type;
      for (std::size_t i = 0; i < p.force.size(); ++i) {
        const double f = std::sqrt(p.force[i][0] * p.force[i][0] + p.force[i][1] * p.force[i][1] + p.force[i][2] * p.force[i][2]);
        s.peak_force_n = std::max(s.peak_force_n, f);
        if (f > 20) {
          s.loaded_s += 1.0 / rate;
          if (s.first_loaded_s < 0) s.first_loaded_s = start + static_cast<double>(i) / rate;
        }
      }
      t.plates.push_back(s);
    }
  } catch (const LoadError& e) {
    t.plates_problem = e.what();  // the rest of the file is still described
  }
  if (!t.marker_set.recognised) {
    t.gait_problem = "no marker set recognised";
  } else {
    for (const MarkerSet& s : sets)
      if (s.name() == t.marker_set.set) try {
          t.gait = gait_from_markers(t.file, s, path);
        } catch (const LoadError& e) {
          t.gait_problem = e.what();
        }
  }
  return t;
}

namespace {

std::string marker_set_words(const MarkerSetMatch& m) {
  if (m.recognised) return m.set + " (all " + std::to_string(m.needed) + " markers it needs)";
  // No set's marker at all: no nearest to name (the labels are someone else's, e.g. an object's).
  if (m.found == 0) return "none recognised: no marker of a known set is here (see the labels; a marker-set file of your own "
                           "can name them)";
  std::string missing;
  for (std::size_t i = 0; i < m.missing.size() && i < 8; ++i) missing += (i ? ", " : "") + m.missing[i];
  if (m.missing.size() > 8) missing += ", ...";
  return "none recognised: the nearest, " + m.set + ", has " + std::to_string(m.found) + " of its " +
         std::to_string(m.needed) + " markers here (missing " + missing + ")";
}

}  // namespace

std::string trial_info_json(const TrialInfo& t) {
  const C3dFile& c = t.file;
  nlohmann::ordered_json j;
  j["file"] = t.path;
  j["processor"] = c.processor;
  j["manufacturer"] = c.manufacturer();
  j["points"] = c.points;
  j["frames"] = c.frames;
  j["frames_announced"] = c.frames_announced;
  j["first_frame"] = c.first_frame;
  j["point_rate_hz"] = c.point_rate;
  j["duration_s"] = c.point_rate > 0 ? static_cast<double>(c.frames) / c.point_rate : 0.0;
  j["float_data"] = c.float_data;
  j["units"] = c.units;
  j["analog_channels"] = c.analog_channels;
  j["analog_rate_hz"] = c.analog_rate;
  j["force_platforms"] = {{"count", c.force_platforms()}, {"types", c.force_platform_types()}};
  j["force_platforms"]["plates"] = nlohmann::ordered_json::array();
  for (const PlateSummary& p : t.plates)
    j["force_platforms"]["plates"].push_back(
        {{"type", p.type}, {"peak_force_n", p.peak_force_n}, {"loaded_s", p.loaded_s}, {"first_loaded_s", p.first_loaded_s}});
  if (!t.plates_problem.empty()) j["force_platforms"]["problem"] = t.plates_problem;
  j["events"] = nlohmann::ordered_json::array();
  for (const C3dEvent& e : c.events) j["events"].push_back({{"context", e.context}, {"label", e.label}, {"time_s", e.time}});
  if (t.gait) {
    const MarkerGait& g = *t.gait;
    nlohmann::ordered_json q;
    q["up_axis"] = std::string(g.up_sign > 0 ? "+" : "-") + "XYZ"[g.up_axis];
    q["direction"] = g.direction;
    q["speed_mps"] = g.speed_mps;
    q["steps"] = g.steps;
    q["cadence_spm"] = g.cadence_spm;
    q["step_length_m"] = g.step_length_m;
    q["step_width_m"] = g.step_width_m;
    q["strides"] = g.strides;
    q["stride_time_s"] = g.stride_time_s;
    q["stance_pct"] = g.stance_pct;
    nlohmann::ordered_json angles;
    for (int s = 0; s < 2; ++s) {
      const auto k = static_cast<std::size_t>(s);
      if (g.hip[k].strides == 0) continue;
      nlohmann::ordered_json a;
      a["strides"] = g.hip[k].strides;
      a["toe_off_pct"] = g.toe_off_pct[k];
      a["hip_flexion"] = g.hip[k].mean;
      a["knee_flexion"] = g.knee[k].mean;
      a["ankle_dorsiflexion"] = g.ankle[k].mean;
      angles[s == 0 ? "right" : "left"] = a;
    }
    if (!g.angles_problem.empty()) angles["problem"] = g.angles_problem;
    q["angles_deg"] = angles;
    q["events"] = nlohmann::ordered_json::array();
    for (const MarkerGaitEvent& e : g.events)
      q["events"].push_back({{"side", e.side == 0 ? "right" : "left"}, {"event", e.heel_strike ? "heel strike" : "toe off"},
                             {"time_s", e.time}, {"from", e.source}});
    j["gait"] = q;
  } else {
    j["gait"] = {{"problem", t.gait_problem}};
  }
  {
    const FilePerson& p = t.person;
    nlohmann::ordered_json q = nlohmann::ordered_json::object();
    if (p.age) q["age"] = *p.age;
    if (p.sex) q["sex"] = *p.sex == Sex::Male ? "male" : "female";
    if (p.height_m) q["height_m"] = *p.height_m;
    if (p.mass_kg) q["mass_kg"] = *p.mass_kg;
    q["from"] = p.sources;
    if (!p.problems.empty()) q["problems"] = p.problems;
    j["person"] = q;
  }
  j["labels"] = c.labels;
  j["marker_set"] = {{"name", t.marker_set.recognised ? t.marker_set.set : ""},
                     {"recognised", t.marker_set.recognised},
                     {"nearest", t.marker_set.set},
                     {"found", t.marker_set.found},
                     {"needed", t.marker_set.needed},
                     {"missing", t.marker_set.missing},
                     {"says", marker_set_words(t.marker_set)}};
  return j.dump(2) + "\n";
}

std::string trial_info_table(const TrialInfo& t) {
  const C3dFile& c = t.file;
  std::string out = t.path + "\n";
  auto row = [&](const char* k, const std::string& v) { out += std::string("  ") + k + std::string(18 - std::min<std::size_t>(17, std::string(k).size()), ' ') + v + "\n"; };
  row("processor", c.processor + (c.float_data ? ", float data" : ", integer data (scale " + format_number("%g", c.point_scale) + ")"));
  row("manufacturer", c.manufacturer().empty() ? "(not said)" : c.manufacturer());
  row("points", std::to_string(c.points) + (c.units.empty() ? "" : " (" + c.units + ")"));
  row("frames", std::to_string(c.frames) + " at " + format_number("%g", c.point_rate) + " Hz (" +
                    format_number("%.2f", c.point_rate > 0 ? static_cast<double>(c.frames) / c.point_rate : 0.0) + " s), from frame " +
                    std::to_string(c.first_frame) +
                    (c.frames_announced > c.frames ? "; the header announces " + std::to_string(c.frames_announced) + ": the file ends early" : ""));
  row("analog", std::to_string(c.analog_channels) + " channels" + (c.analog_channels ? " at " + format_number("%g", c.analog_rate) + " Hz" : ""));
  std::string types;
  for (int ty : c.force_platform_types()) types += (types.empty() ? " (type " : ", ") + std::to_string(ty);
  row("force platforms", std::to_string(c.force_platforms()) + (types.empty() ? "" : types + ")"));
  for (std::size_t k = 0; k < t.plates.size(); ++k) {
    const PlateSummary& p = t.plates[k];
    out += "    plate " + std::to_string(k + 1) + ": peak " + format_number("%.0f N", p.peak_force_n) +
           (p.first_loaded_s < 0 ? ", never loaded" : ", loaded " + format_number("%.2f s", p.loaded_s) + " from " + format_number("%.2f s", p.first_loaded_s)) + "\n";
  }
  if (!t.plates_problem.empty()) out += "    (not read: " + t.plates_problem + ")\n";
  row("events", std::to_string(c.events.size()));
  for (const C3dEvent& e : c.events) out += "    " + format_number("%7.3f s", e.time) + "  " + e.context + " " + e.label + "\n";
  {
    const FilePerson& p = t.person;
    std::string says;
    auto add = [&](const std::string& w) { says += (says.empty() ? "" : ", ") + w; };
    if (p.age) add(format_number("%g years", *p.age));
    if (p.sex) add(*p.sex == Sex::Male ? "male" : "female");
    if (p.height_m) add(format_number("%.2f m", *p.height_m));
    if (p.mass_kg) add(format_number("%.1f kg", *p.mass_kg));
    std::string from;
    for (const std::string& f : p.sources) from += (from.empty() ? "" : ", ") + f;
    row("person", p.empty() ? "not said (no SUBJECTS or PROCESSING age, sex, height or mass)" : says + " (" + from + ")");
    for (const std::string& q : p.problems) out += "    (not used: " + q + ")\n";
  }
  row("marker set", marker_set_words(t.marker_set));
  if (t.gait) {
    const MarkerGait& g = *t.gait;
    row("walk", "along " + format_number("%+.2f", g.direction[0]) + " " + format_number("%+.2f", g.direction[1]) + " " +
                    format_number("%+.2f", g.direction[2]) + " (up " + std::string(g.up_sign > 0 ? "+" : "-") + "XYZ"[g.up_axis] +
                    ") at " + format_number("%.2f m/s", g.speed_mps));
    if (g.steps > 0)
      row("steps", std::to_string(g.steps) + ": cadence " + format_number("%.1f steps/min", g.cadence_spm) + ", step length " +
                       format_number("%.3f m", g.step_length_m) + ", step width " + format_number("%.3f m", g.step_width_m));
    if (g.strides > 0)
      row("strides", std::to_string(g.strides) + ": " + format_number("%.3f s", g.stride_time_s) + ", stance " +
                         format_number("%.1f %%", g.stance_pct));
    for (int s = 0; s < 2; ++s) {
      const auto k = static_cast<std::size_t>(s);
      if (g.hip[k].strides == 0) continue;
      auto range = [](const CycleCurve& curve) {
        return *std::max_element(curve.mean.begin(), curve.mean.end()) - *std::min_element(curve.mean.begin(), curve.mean.end());
      };
      row(s == 0 ? "right angles" : "left angles",
          "hip ROM " + format_number("%.1f", range(g.hip[k])) + ", knee " + format_number("%.1f", g.knee[k].mean[0]) +
              " at heel strike and " + format_number("%.1f", *std::max_element(g.knee[k].mean.begin(), g.knee[k].mean.end())) +
              " at most, ankle ROM " + format_number("%.1f", range(g.ankle[k])) + " deg (" + std::to_string(g.hip[k].strides) +
              (g.hip[k].strides == 1 ? " stride)" : " strides)"));
    }
    if (!g.angles_problem.empty()) row("angles", "not measured: " + g.angles_problem);
    row("gait events", std::to_string(g.events.size()) + " (from the markers after Zeni et al. 2008, and the plates)");
    for (const MarkerGaitEvent& e : g.events)
      out += "    " + format_number("%7.3f s", e.time) + "  " + (e.side == 0 ? "right " : "left ") +
             (e.heel_strike ? "heel strike" : "toe off") + " (" + e.source + ")\n";
  } else {
    row("walk", "not measured: " + t.gait_problem);
  }
  return out;
}

}  // namespace agewalk
