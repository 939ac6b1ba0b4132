// agewalk-cli: the headless front end. Subcommands: metrics, check.
#include "analysis/normative_fit.h"
#include "analysis/spatiotemporal.h"
#include "engine/atomic_file.h"
#include "engine/error.h"
#include "engine/json_reader.h"
#include "engine/pattern.h"
#include "engine/profile.h"
#include "engine/walker.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

using namespace agewalk;

namespace {

constexpr int kBadInput = 2;

struct SubjectSpec {
  std::string label = "subject";
  double height = 1.70;
  double leg_length = 0;
  double speed = 1.2;
  std::string gait = "identity";
};

double parse_number(const std::string& spec, const std::string& key, const std::string& text, double lo,
                    double hi) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v))
    throw LoadError("--subject " + spec, key, "must be a number in [" + format_number(lo) + ", " +
                                                  format_number(hi) + "], got '" + text + "'");
  if (v < lo || v > hi)
    throw LoadError("--subject " + spec, key, "must be in [" + format_number(lo) + ", " + format_number(hi) +
                                                  "], got " + format_number(v));
  return v;
}

SubjectSpec parse_subject(const std::string& spec, int n) {
  SubjectSpec s;
  s.label = "subject" + std::to_string(n);
  std::stringstream ss(spec);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto eq = item.find('=');
    if (eq == std::string::npos)
      throw LoadError("--subject " + spec, item, "must be written key=value");
    const std::string k = item.substr(0, eq), v = item.substr(eq + 1);
    if (k == "label") s.label = v;
    else if (k == "height") s.height = parse_number(spec, k, v, 0.5, 2.5);
    else if (k == "leg_length") s.leg_length = parse_number(spec, k, v, 0.25, 1.4);
    else if (k == "speed") s.speed = parse_number(spec, k, v, 0.05, 3.0);
    else if (k == "gait") s.gait = v;
    else
      throw LoadError("--subject " + spec, k, "is not a known subject key; allowed: label, height, leg_length, speed, gait");
  }
  return s;
}

Profile profile_for(const std::string& gait) {
  if (gait == "identity") return Profile::identity();
  return Profile::load(gait);
}

int run_metrics(const std::vector<std::string>& subject_specs, const std::string& pattern_name, int strides,
                const std::string& format) {
  const Pattern pattern = Pattern::named_or_file(pattern_name);
  std::vector<SubjectSpec> subjects;
  for (std::size_t i = 0; i < subject_specs.size(); ++i) subjects.push_back(parse_subject(subject_specs[i], int(i) + 1));
  if (subjects.empty()) subjects.push_back(SubjectSpec{});

  struct Row { SubjectSpec s; GaitSolution g; SpatioTemporal m; };
  std::vector<Row> rows;
  for (const SubjectSpec& s : subjects) {
    const Body body = Body::from_height(s.height, s.leg_length);
    Walker walker(body, pattern, profile_for(s.gait));
    Row r{s, walker.solve(s.speed), {}};
    r.m = measure_spatiotemporal(walker, s.speed, strides);
    rows.push_back(r);
  }

  if (format == "json") {
    nlohmann::ordered_json j;
    j["pattern"] = pattern.name();
    j["subjects"] = nlohmann::ordered_json::array();
    for (const Row& r : rows) {
      j["subjects"].push_back({{"label", r.s.label},
                               {"height_m", r.s.height},
                               {"gait", r.s.gait},
                               {"requested_speed_mps", r.s.speed},
                               {"speed_mps", r.m.speed_mps},
                               {"cadence_spm", r.m.cadence_spm},
                               {"stride_length_m", r.m.stride_length_m},
                               {"step_length_m", r.m.step_length_m},
                               {"stride_time_s", r.m.stride_time_s},
                               {"stance_pct", r.m.stance_pct},
                               {"double_support_pct", r.m.double_support_pct},
                               {"foot_slip_m", r.m.foot_slip_m},
                               {"rv", r.g.rv},
                               {"rv_theory", r.g.rv_theory}});
    }
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  if (format == "csv") {
    std::printf("label,height_m,requested_speed_mps,speed_mps,cadence_spm,stride_length_m,step_length_m,stance_pct,double_support_pct,foot_slip_m\n");
    for (const Row& r : rows)
      std::printf("%s,%.3f,%.4f,%.4f,%.3f,%.4f,%.4f,%.3f,%.3f,%.5f\n", r.s.label.c_str(), r.s.height, r.s.speed,
                  r.m.speed_mps, r.m.cadence_spm, r.m.stride_length_m, r.m.step_length_m, r.m.stance_pct,
                  r.m.double_support_pct, r.m.foot_slip_m);
    return 0;
  }
  std::printf("pattern: %s; %d strides per subject, measured from footprints and gait events at 100 Hz\n\n",
              pattern.name().c_str(), strides);
  std::printf("%-16s %7s %9s %10s %9s %9s %8s %9s %9s\n", "subject", "height", "speed", "cadence", "stride",
              "step", "stance", "dbl supp", "foot slip");
  std::printf("%-16s %7s %9s %10s %9s %9s %8s %9s %9s\n", "", "m", "m/s", "steps/min", "m", "m", "%", "%", "mm");
  for (const Row& r : rows)
    std::printf("%-16s %7.2f %9.3f %10.1f %9.3f %9.3f %8.1f %9.1f %9.2f\n", r.s.label.c_str(), r.s.height,
                r.m.speed_mps, r.m.cadence_spm, r.m.stride_length_m, r.m.step_length_m, r.m.stance_pct,
                r.m.double_support_pct, 1000.0 * r.m.foot_slip_m);
  return 0;
}

int run_check(const std::string& file) {
  const std::string text = read_text_file(file);
  const nlohmann::json j = parse_json(text, file);
  const std::string format = j.is_object() && j.contains("format") && j["format"].is_string()
                                 ? j["format"].get<std::string>() : std::string();
  if (format.rfind("agewalk-gait/", 0) == 0) {
    const Profile p = Profile::from_json_text(text, file);
    std::printf("%s: valid gait file '%s' with %zu key velocities\n", file.c_str(), p.name().c_str(), p.keys().size());
  } else if (format.rfind("agewalk-pattern/", 0) == 0) {
    const Pattern p = Pattern::from_json_text(text, file);
    std::printf("%s: valid walking pattern '%s'\n", file.c_str(), p.name().c_str());
  } else {
    throw LoadError(file, "format", "must name a known file kind: \"agewalk-gait/1\" or \"agewalk-pattern/1\"");
  }
  return 0;
}

int run_fit_normative(const std::string& winter, const std::string& fukuchi, const std::string& output) {
  const NormativeFitReport r = fit_normative_pattern(winter, fukuchi);
  std::printf("Winter's stride: RV %.3f, stance %.1f %%\n", r.winter_rv, 100 * r.winter_stance);
  std::printf("stride law refitted to %d young-adult trials: RLc = %.4f RV^%.4f (RMS %.1f %%)\n", r.stride_law.n,
              r.stride_law.coef, r.stride_law.exponent, 100 * r.stride_law.rms_relative);
  std::printf("support law: Ds = 0.752 Dc %+.4f (through Winter's stance)\n", r.support_intercept);
  write_file_atomic(output, r.pattern_json);
  std::printf("wrote %s\n", output.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"agewalk-cli: procedural walking at any age, headless"};
  app.require_subcommand(1);

  std::vector<std::string> subjects;
  std::string pattern = "normative";
  int strides = 10;
  std::string format = "table";
  CLI::App* metrics = app.add_subcommand("metrics", "Walk subjects and print their spatio-temporal measures");
  metrics->add_option("--subject", subjects,
                      "A subject as key=value pairs: label=NAME,height=M,leg_length=M,speed=M/S,gait=identity|FILE")
      ->take_all();
  metrics->add_option("--pattern", pattern, "Walking pattern: a built-in name or a pattern file")
      ->capture_default_str();
  metrics->add_option("--strides", strides, "Strides measured per subject")->check(CLI::Range(2, 1000))
      ->capture_default_str();
  metrics->add_option("--format", format, "Output format")->check(CLI::IsMember({"table", "json", "csv"}))
      ->capture_default_str();

  std::string check_file;
  CLI::App* check = app.add_subcommand("check", "Validate a gait file or pattern file and say what is wrong");
  check->add_option("FILE", check_file, "The file to validate")->required();

  std::string winter = "../shared/data/winter-anthropometry-and-table-a1/WinterTableA1.txt";
  std::string fukuchi = "../shared/data/fukuchi2018-young-older-speeds/h2a_allspeeds_43subs.csv";
  std::string fit_output = "data/patterns/normative.pattern.json";
  CLI::App* fit = app.add_subcommand("fit-normative",
                                     "Recompute the normative pattern from Winter's stride and the Fukuchi table");
  fit->add_option("--winter", winter, "Winter's Table A.1 marker file")->capture_default_str();
  fit->add_option("--fukuchi", fukuchi, "Fukuchi et al. 2018 all-speeds table")->capture_default_str();
  fit->add_option("--output", fit_output, "Pattern file to write")->capture_default_str();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kBadInput;
  }
  try {
    if (*metrics) return run_metrics(subjects, pattern, strides, format);
    if (*check) return run_check(check_file);
    if (*fit) return run_fit_normative(winter, fukuchi, fit_output);
  } catch (const LoadError& e) {
    std::fprintf(stderr, "agewalk-cli: %s\n", e.what());
    return kBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "agewalk-cli: %s\n", e.what());
    return 1;
  }
  return 0;
}
