// agewalk-cli: the headless front end. metrics, curves, export, check, fit-normative, validate.
#include "analysis/export.h"
#include "analysis/export_study.h"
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

#include <cmath>
#include <filesystem>
#include <csignal>
#include <chrono>
#include <cstdio>
#include <sys/stat.h>
#include <unistd.h>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

using namespace agewalk;

namespace {

constexpr int kBadInput = 2;

// A numeric range check whose message names the range as the loaders do ("must be in [0.3, 2.5], got 0.1").
CLI::Validator in_range(double lo, double hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (text.empty() || *end != '\0' || !std::isfinite(v))
          return "must be a number in [" + format_number(lo) + ", " + format_number(hi) + "], got '" + text + "'";
        if (v < lo || v > hi)
          return "must be in [" + format_number(lo) + ", " + format_number(hi) + "], got " + format_number(v);
        return std::string();
      },
      "[" + format_number(lo) + ", " + format_number(hi) + "]");
}

// The folder a file is to be written in must exist and be writable: said up front, with the real cause.
void check_writable_folder(const std::string& path) {
  const auto slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
  struct stat st {};
  if (::stat(dir.c_str(), &st) != 0)
    throw WriteError(path + ": cannot create the file: the folder '" + dir + "' does not exist");
  if (!S_ISDIR(st.st_mode)) throw WriteError(path + ": cannot create the file: '" + dir + "' is not a folder");
  if (::access(dir.c_str(), W_OK) != 0)
    throw WriteError(path + ": cannot create the file: the folder '" + dir + "' is not writable");
}

std::string program_dir() {
  char buf[4096];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return ".";
  std::string p(buf, static_cast<std::size_t>(n));
  const auto slash = p.rfind('/');
  return slash == std::string::npos ? "." : p.substr(0, slash);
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

double parse_number(const std::string& spec, const std::string& key, const std::string& text, double lo, double hi) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  const std::string where = "--subject " + spec;
  if (text.empty() || *end != '\0' || !std::isfinite(v))
    throw LoadError(where, key, "must be a number in [" + format_number(lo) + ", " + format_number(hi) + "], got '" + text + "'");
  if (v < lo || v > hi)
    throw LoadError(where, key, "must be in [" + format_number(lo) + ", " + format_number(hi) + "], got " + format_number(v));
  return v;
}

Subject parse_subject(const std::string& spec, int n) {
  using L = SubjectLimits;
  Subject s;
  s.label = "subject" + std::to_string(n);
  std::stringstream ss(spec);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto eq = item.find('=');
    if (eq == std::string::npos) throw LoadError("--subject " + spec, item, "must be written key=value");
    const std::string k = item.substr(0, eq), v = item.substr(eq + 1);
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
    else if (k == "speed") s.speed = parse_speed_spec(v, "--subject " + spec, k);
    else if (k == "gait") s.gait = v;
    else
      throw LoadError("--subject " + spec, k,
                      "is not a known subject key; allowed: label, age, sex, height, leg_length, speed, gait");
  }
  return s;
}

struct Common {
  std::string session_file;
  std::vector<std::string> subjects;
  std::string pattern, speed_law;
  double match_speed = 0;
  int strides = 10;
};

void add_common(CLI::App* c, Common& o) {
  c->add_option("SESSION", o.session_file, "A session file (*.agewalk.json); --subject adds subjects to it");
  using L = SubjectLimits;
  c->add_option("--subject", o.subjects,
                "A subject as key=value pairs: label=NAME,age=Y,sex=female|male,height=M,leg_length=M,"
                "speed=M/S|preferred|ramp:FROM:TO:S,gait=FILE|identity|young|stage1|stage2|stage3. The model is "
                "valid for adults: age " + format_number(L::kAgeMin) + "-" + format_number(L::kAgeMax) + " years, height " +
                    format_number(L::kHeightMin) + "-" + format_number(L::kHeightMax) + " m, leg length " +
                    format_number(L::kLegMin) + "-" + format_number(L::kLegMax) + " m, walking speeds " +
                    format_number(L::kSpeedMin) + "-" + format_number(L::kSpeedMax) + " m/s")
      ->take_all();
  c->add_option("--pattern", o.pattern, "Walking pattern: normative (default), classic, or a pattern file");
  c->add_option("--speed-law", o.speed_law, "Speed law: bohannon-andrews-2011 (default), imms-edholm-1981, or a file");
  c->add_option("--match-speed", o.match_speed, "Speed-matched mode: walk every subject at this speed (m/s)")
      ->check(in_range(SubjectLimits::kSpeedMin, SubjectLimits::kSpeedMax));
  c->add_option("--strides", o.strides, "Strides recorded per subject")->check(in_range(2, 1000))->capture_default_str();
}

Session build_session(const Common& o) {
  Session s;
  if (!o.session_file.empty()) s = Session::load(o.session_file);
  else s.title = "agewalk-cli";
  if (o.session_file.empty() && o.subjects.empty()) {
    Subject d;
    d.label = "subject1";
    s.subjects.push_back(d);
  }
  for (std::size_t i = 0; i < o.subjects.size(); ++i)
    s.subjects.push_back(parse_subject(o.subjects[i], static_cast<int>(s.subjects.size() + 1)));
  if (s.subjects.size() > static_cast<std::size_t>(SubjectLimits::kSubjectsMax))
    throw LoadError("--subject", "",
                    "at most " + std::to_string(SubjectLimits::kSubjectsMax) + " subjects can be compared at once (the session and --subject give " +
                        std::to_string(s.subjects.size()) + ")");
  if (!o.pattern.empty()) s.pattern = o.pattern;
  if (!o.speed_law.empty()) s.speed_law = o.speed_law;
  if (o.match_speed > 0) s.match_speed = o.match_speed;
  return s;
}

StudyResult run(const Common& o, double rate = 100) {
  StudyOptions so;
  so.strides = o.strides;
  so.rate = rate;
  return run_study(build_session(o), so);
}

int check_file(const std::string& file) {
  const std::string text = read_text_file(file);
  const nlohmann::json j = parse_json(text, file);
  const std::string format =
      j.is_object() && j.contains("format") && j["format"].is_string() ? j["format"].get<std::string>() : "";
  if (format.rfind("agewalk-gait/", 0) == 0) {
    const Profile p = Profile::from_json_text(text, file);
    std::printf("%s: valid gait file '%s' with %zu key velocities\n", file.c_str(), p.name().c_str(), p.keys().size());
  } else if (format.rfind("agewalk-pattern/", 0) == 0) {
    const Pattern p = Pattern::from_json_text(text, file);
    std::printf("%s: valid walking pattern '%s'\n", file.c_str(), p.name().c_str());
  } else if (format.rfind("agewalk-speed-law/", 0) == 0) {
    const SpeedLaw l = SpeedLaw::from_json_text(text, file);
    std::printf("%s: valid speed law '%s'\n", file.c_str(), l.name().c_str());
  } else if (format.rfind("agewalk-session/", 0) == 0) {
    const Session s = Session::load(file);
    // Everything the session names must resolve too.
    (void)Pattern::named_or_file(s.pattern);
    const SpeedLaw law = SpeedLaw::named_or_file(s.speed_law);
    for (const Subject& sub : s.subjects) (void)resolve(sub, law);
    std::printf("%s: valid session '%s' with %zu subjects\n", file.c_str(), s.title.c_str(), s.subjects.size());
  } else {
    throw LoadError(file, "format",
                    "must name a known file kind: \"agewalk-session/1\", \"agewalk-gait/1\", \"agewalk-pattern/1\" "
                    "or \"agewalk-speed-law/1\"");
  }
  return 0;
}

// "out.bvh" for one subject, "out-LABEL.bvh" for each of several.
}  // namespace

// Interrupted (Ctrl-C, SIGTERM): remove a half-written temporary file, so that only the previous file or
// none is ever found under the final name, and exit at once.
extern "C" void on_interrupt(int sig) {
  if (const char* tmp = atomic_write_in_progress()) ::unlink(tmp);
  ::_exit(128 + sig);
}

// "a,b, c" -> {"a", "b", "c"}
static std::vector<std::string> split_list(const std::string& text) {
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

int main(int argc, char** argv) {
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
  CLI::App app{"agewalk-cli: virtual humans walking at any age, headless"};
  app.require_subcommand(1);

  Common mo;
  std::string format = "table";
  CLI::App* metrics = app.add_subcommand("metrics", "Walk the subjects and print what a gait lab would measure");
  add_common(metrics, mo);
  metrics->add_option("--format", format, "Output format")->check(CLI::IsMember({"table", "json", "csv"}))
      ->capture_default_str();

  Common co;
  std::string curves_format = "csv";
  CLI::App* curves = app.add_subcommand("curves", "Print the joint angles normalised to the gait cycle (101 rows)");
  add_common(curves, co);
  curves->add_option("--format", curves_format, "Output format")->check(CLI::IsMember({"csv", "json"}))
      ->capture_default_str();

  Common eo;
  std::string to, output;
  double fps = 100;
  CLI::App* exp = app.add_subcommand("export", "Export trials as CSV, JSON, BVH, OpenSim .mot or C3D");
  add_common(exp, eo);
  exp->add_option("--to", to, "Export format")->required()->check(CLI::IsMember(export_formats()));
  exp->add_option("--output", output, "Output file (one per subject, named after it, when there are several)")->required();
  exp->add_option("--fps", fps, "Frames per second of time series")->check(in_range(1.0, 1000.0))->capture_default_str();

  Common cso;
  std::string sheet_out;
  int sheet_frames = 24;
  CLI::App* sheet = app.add_subcommand("contact-sheet", "Draw one stride of each subject's feet frame by frame as PNG (no X server needed)");
  add_common(sheet, cso);
  sheet->add_option("--output", sheet_out, "PNG file")->required();
  sheet->add_option("--frames", sheet_frames, "Pictures per stride")->check(in_range(4, 64))->capture_default_str();

  Common ro;
  std::string video_out;
  int vw = 0, vh = 0;
  double vfps = 0, vdur = 0, vspeed = 0;
  CLI::App* render = app.add_subcommand("render", "Render the session as a side-by-side comparison video (needs an X server)");
  add_common(render, ro);
  render->add_option("--output", video_out, "Video file (.mp4: H.264; MJPG .avi when H.264 is not available)")->required();
  render->add_option("--width", vw, "Frame width (even)")->check(in_range(320, 3840));
  render->add_option("--height", vh, "Frame height (even)")->check(in_range(240, 2160));
  render->add_option("--fps", vfps, "Frames per second")->check(in_range(1.0, 120.0));
  render->add_option("--duration", vdur, "Seconds of the session's clock")->check(in_range(0.1, 3600.0));
  render->add_option("--speed", vspeed, "Playback speed: 0.5 writes slow motion")->check(in_range(0.05, 4.0));
  // Views: the session's video settings unless given here.
  std::string layout, camera, charts;
  bool phases = false;
  auto add_views = [&](CLI::App* c) {
    c->add_flag("--phases", phases, "Label the gait phases (LR, MSt, TSt, PSw, ISw, MSw, TSw) on the charts");
    c->add_option("--layout", layout, "side-by-side, stacked, lanes (one scene) or ghost (B over A)")
        ->check(CLI::IsMember({"side-by-side", "stacked", "lanes", "ghost"}));
    c->add_option("--camera", camera, "Camera preset")->check(CLI::IsMember({"side", "front", "top", "three-quarter", "follow"}));
    c->add_option("--charts", charts,
                  "Comma-separated charts along the bottom, or none: hip, knee, ankle, pelvis-tilt, pelvis-obliquity, "
                  "pelvis-rotation, shoulder, elbow, gait-diagram, com, com-top, metrics");
  };
  add_views(render);

  Common so;
  std::string png_out;
  double snap_t = 1.0;
  int sw = 1280, sh = 720;
  CLI::App* snapshot = app.add_subcommand("snapshot", "Render one frame of the session as PNG (needs an X server)");
  add_common(snapshot, so);
  snapshot->add_option("--time", snap_t, "Time on the session's clock (s)")->check(in_range(0.0, 3600.0))->required();
  snapshot->add_option("--output", png_out, "PNG file")->required();
  snapshot->add_option("--width", sw, "Image width")->check(in_range(320, 3840))->capture_default_str();
  snapshot->add_option("--height", sh, "Image height")->check(in_range(240, 2160))->capture_default_str();
  add_views(snapshot);

  std::string check_path;
  CLI::App* check = app.add_subcommand("check", "Validate a session, gait, pattern or speed-law file");
  check->add_option("FILE", check_path, "The file to validate")->required();

  // The calibration data ship with the source tree (data/reference); found from the working folder, the
  // source tree the program was built from, or beside the program.
  std::string winter = reference_file("winter-table-a1/WinterTableA1.txt");
  std::string fukuchi = reference_file("fukuchi2018/h2a_allspeeds_43subs.csv");
  std::string fit_output = "data/patterns/normative.pattern.json";
  CLI::App* fit = app.add_subcommand("fit-normative", "Recompute the normative pattern from Winter's stride and Fukuchi's table");
  fit->add_option("--winter", winter, "Winter's Table A.1 marker file")->capture_default_str();
  fit->add_option("--fukuchi", fukuchi, "Fukuchi et al. 2018 all-speeds table")->capture_default_str();
  fit->add_option("--output", fit_output, "Pattern file to write")->capture_default_str();

  std::string validation_output = "docs/VALIDATION.md";
  CLI::App* validate = app.add_subcommand("validate", "Compare the model with the calibration data and write the report");
  validate->add_option("--winter", winter, "Winter's Table A.1 marker file")->capture_default_str();
  validate->add_option("--fukuchi", fukuchi, "Fukuchi et al. 2018 all-speeds table")->capture_default_str();
  validate->add_option("--output", validation_output, "Report to write (Markdown)")->capture_default_str();
  std::string figures_folder;
  validate->add_option("--figures", figures_folder,
                       "Folder for the report's figures (PNG; default: 'figures' beside the report, created)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    // One line, as for every other bad input.
    std::fprintf(stderr, "agewalk-cli: %s (see --help)\n", e.what());
    return kBadInput;
  }
  try {
    if (*metrics) {
      const StudyResult r = run(mo);
      std::cout << (format == "json" ? metrics_json(r) : format == "csv" ? metrics_csv(r) : metrics_table(r));
    } else if (*curves) {
      const StudyResult r = run(co);
      std::cout << (curves_format == "json" ? curves_json(r) : curves_csv(r));
    } else if (*exp) {
      check_writable_folder(output);
      const StudyResult r = run(eo, to == "json" ? 100.0 : fps);
      for (const ExportedFile& f : export_study(r, to, output)) {
        if (f.frames > 0) std::printf("wrote %s (%zu frames)\n", f.path.c_str(), f.frames);
        else std::printf("wrote %s\n", f.path.c_str());
      }
    } else if (*sheet) {
      if (sheet_out.size() < 4 || sheet_out.compare(sheet_out.size() - 4, 4, ".png") != 0)
        throw LoadError("--output " + sheet_out, "", "a contact sheet is a PNG file: name it *.png");
      check_writable_folder(sheet_out);
      const StudyResult r = run(cso);
      ContactSheetOptions opt;
      opt.frames = sheet_frames;
      write_contact_sheet(r, sheet_out, opt);
      std::printf("wrote %s\n", sheet_out.c_str());
    } else if (*render || *snapshot) {
      const Common& c = *render ? ro : so;
      if (*render && render->count("--strides") > 0 && render->count("--duration") > 0)
        throw LoadError("--duration, --strides", "", "give one: --duration sets the video's length in seconds, --strides in strides");
      // Everything that can be known before rendering is checked first: the file's name and folder, then
      // the X server, so that a bad output writes nothing.
      const std::string& out_path = *render ? video_out : png_out;
      const std::string ext = out_path.find_last_of('.') == std::string::npos ? "" : out_path.substr(out_path.find_last_of('.'));
      if (*render && ext != ".mp4" && ext != ".avi")
        throw LoadError("--output " + out_path, "", "a video is written as *.mp4 (H.264) or *.avi (Motion-JPEG); name it so");
      if (*snapshot && ext != ".png")
        throw LoadError("--output " + out_path, "", "a snapshot is a PNG file: name it *.png");
      check_writable_folder(out_path);
      const Session session = build_session(c);
      if (!x_display())
        throw LoadError(*render ? "render" : "snapshot", "",
                        "needs an X server and none could be opened (DISPLAY='" +
                            std::string(std::getenv("DISPLAY") ? std::getenv("DISPLAY") : "") +
                            "'): run it under xvfb-run -a");
      StudyOptions opt;
      opt.strides = c.strides;
      // --strides without --duration records that many strides; the video is then as long as the study.
      const bool by_strides = *render && render->count("--strides") > 0 && vdur <= 0;
      const double clock = by_strides ? 0.0 : *render ? (vdur > 0 ? vdur : session.duration) : snap_t + 0.5;
      // The charts and labels show each subject's whole trial, as `metrics` measures it.
      const StudyResult study = run_study_for_clock(session, opt, clock);
      if (*render) prefer_rendering_beside_encoding();
      RenderOptions ropt = render_options(session);
      ropt.width = *render ? (vw > 0 ? vw : session.video.width) : sw;
      ropt.height = *render ? (vh > 0 ? vh : session.video.height) : sh;
      if (!layout.empty()) ropt.layout = parse_layout(layout);
      if (!camera.empty()) ropt.camera = parse_camera(camera);
      ropt.style.phases = phases;
      if (!charts.empty()) ropt.charts = charts == "none" ? std::vector<ChartKind>{} : parse_charts(split_list(charts));
      Renderer renderer(study, ropt);
      if (*snapshot) {
        renderer.draw(snap_t);
        renderer.save_png(png_out);
        std::printf("wrote %s (%dx%d, t = %.2f s)\n", png_out.c_str(), ropt.width, ropt.height, snap_t);
      } else {
        VideoOptions vo;
        vo.fps = vfps > 0 ? vfps : session.video.fps;
        vo.duration = by_strides ? study_duration(study) : clock;
        vo.playback_speed = vspeed > 0 ? vspeed : session.video.playback_speed;
        int shown = -1;
        const auto started = std::chrono::steady_clock::now();
        const VideoReport rep = write_video(renderer, study, video_out, vo, [&](int k, int n) {
          const int pct = 100 * k / n;
          if (pct / 10 != shown / 10 || k == n) {
            const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
            std::fprintf(stderr, "\rrendering: %3d %% (%d/%d frames, %.1f frames/s)", pct, k, n, k / std::max(s, 1e-6));
            shown = pct;
          }
          return true;
        });
        std::fprintf(stderr, "\n");
        std::printf("wrote %s: %s, %dx%d, %d frames at %.0f fps (%.1f s of video), rendered at %.1f frames/s\n",
                    rep.path.c_str(), rep.codec.c_str(), rep.width, rep.height, rep.frames, vo.fps, rep.frames / vo.fps,
                    rep.render_fps);
      }
    } else if (*check) {
      return check_file(check_path);
    } else if (*fit) {
      const NormativeFitReport rep = fit_normative_pattern(winter, fukuchi);
      std::printf("Winter's stride: RV %.3f, stance %.1f %%\n", rep.winter_rv, 100 * rep.winter_stance);
      std::printf("stride law refitted to %d young-adult trials: RLc = %.4f RV^%.4f (RMS %.1f %%)\n", rep.stride_law.n,
                  rep.stride_law.coef, rep.stride_law.exponent, 100 * rep.stride_law.rms_relative);
      std::printf("support law: Ds = 0.752 Dc %+.4f (through Winter's stance)\n", rep.support_intercept);
      write_file_atomic(fit_output, rep.pattern_json);
      std::printf("wrote %s\n", fit_output.c_str());
    } else if (*validate) {
      const WinterComparison comparison = compare_with_winter(winter);
      const std::string report = validation_report(winter, fukuchi, comparison);
      std::string folder = figures_folder;
      if (folder.empty()) {
        const std::filesystem::path beside = std::filesystem::path(validation_output).parent_path();
        folder = (beside.empty() ? std::filesystem::path("figures") : beside / "figures").string();
        std::error_code ec;
        std::filesystem::create_directories(folder, ec);
      }
      if (!std::filesystem::is_directory(folder))
        throw WriteError("--figures " + folder + ": the folder does not exist");
      for (const std::string& p : write_winter_figures(comparison, folder))
        std::printf("wrote %s\n", p.c_str());
      write_file_atomic(validation_output, report);
      std::printf("wrote %s\n", validation_output.c_str());
    }
  } catch (const LoadError& e) {
    std::fprintf(stderr, "agewalk-cli: %s\n", e.what());
    return kBadInput;
  } catch (const WriteError& e) {
    std::fprintf(stderr, "agewalk-cli: %s\n", e.what());
    return kBadInput;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "agewalk-cli: %s\n", e.what());
    return kBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "agewalk-cli: %s\n", e.what());
    return 1;
  }
  return 0;
}
