// agewalk-cli's subcommands as functions: each takes its parsed arguments and the stream it reports on, so
// that it runs (and is tested) without a process. run_cli parses an argument list, runs the subcommand and
// turns every error into one line and an exit code, as the program does.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace agewalk::cli {

constexpr int kOk = 0;
constexpr int kBadInput = 2;  // bad arguments or files: one line on the error stream
constexpr int kFailure = 1;   // anything else

// What every subcommand that walks subjects takes.
struct CommonArgs {
  std::string session_file;
  std::vector<std::string> subjects;  // --subject specs, key=value pairs
  std::string pattern, speed_law;
  double match_speed = 0;
  int strides = 10;
};

// The views of render and snapshot: empty means the session's own.
struct ViewArgs {
  std::string layout, camera, charts, body;
  bool phases = false;
  bool forces = false;  // the ground reaction force arrows (the session's video.forces also turns them on)
};

struct MetricsArgs {
  CommonArgs common;
  std::string format = "table";  // table, json, csv
};
struct CurvesArgs {
  CommonArgs common;
  std::string format = "csv";  // csv, json
};
struct ExportArgs {
  CommonArgs common;
  std::string to, output;
  double fps = 100;
};
struct ContactSheetArgs {
  CommonArgs common;
  std::string output;
  int frames = 24;
};
struct TrialInfoArgs {
  std::string file;
  std::string format = "table";      // table, json
  std::vector<std::string> marker_sets;  // user marker-set files, besides the built-in ones
};
struct TrialCompareArgs {
  std::string file;
  double age = 0, height = 0;  // 0: the file's (the height else from the markers)
  std::string sex;             // "": the file's, else female
  std::string format = "table";  // table, json
  std::string figures;           // folder for the hip, knee and ankle figures; "" for none
  std::vector<std::string> marker_sets;
};
struct PopulationArgs {
  std::string ages = "20:90";     // whole decades FROM:TO
  int per_decade = 1000;
  std::string sex = "both";       // female, male, both
  std::string speed = "preferred";  // or m/s
  unsigned seed = 1;
  int strides = 10;
  int threads = 0;
  std::string format = "table";   // table, json, csv
  std::string plot;               // the lifespan figure (PNG), "" for none
  std::string population = "fukuchi-2018", pattern = "normative", speed_law = "bohannon-andrews-2011";
};
struct StrobeArgs {
  CommonArgs common;
  std::string output;
  double every_pct = 5;
  double spread_m = 0;
};
struct RenderArgs {
  CommonArgs common;
  ViewArgs views;
  std::string output;
  int width = 0, height = 0;  // 0: the session's
  double fps = 0, duration = 0, speed = 0;
  bool strides_given = false;  // --strides given: the video records that many strides
  int crowd = 0;               // > 0: a crowd of this many people instead of the session (viz/crowd.h)
  unsigned seed = 1;           // the crowd's draws
  std::string scene = "corridor";  // where the crowd walks: corridor or plaza
};
struct SnapshotArgs {
  CommonArgs common;
  ViewArgs views;
  std::string output;
  double time = 1.0;
  int width = 0, height = 0;  // 0: the session's video size
};
struct ReferenceArgs {
  std::string winter, fukuchi;  // calibration data files
  std::string output;
  std::string figures;  // validate only: the figures' folder, default 'figures' beside the report
};

// The subcommands. They write their report to `out` (render's progress to `err`) and throw the project's
// LoadError / WriteError on bad input; each returns the exit code.
int metrics_command(const MetricsArgs& a, std::ostream& out);
int curves_command(const CurvesArgs& a, std::ostream& out);
int export_command(const ExportArgs& a, std::ostream& out);
int contact_sheet_command(const ContactSheetArgs& a, std::ostream& out);
int strobe_command(const StrobeArgs& a, std::ostream& out);
int trial_info_command(const TrialInfoArgs& a, std::ostream& out);
int render_command(const RenderArgs& a, std::ostream& out, std::ostream& err);
int snapshot_command(const SnapshotArgs& a, std::ostream& out);
int check_command(const std::string& file, std::ostream& out);
int fit_normative_command(const ReferenceArgs& a, std::ostream& out);
int validate_command(const ReferenceArgs& a, std::ostream& out);

// The calibration file data/reference/REL, found from the working folder, the source tree the program was
// built from, or beside the program; the working folder's path when none has it, so that errors name it.
std::string reference_file(const std::string& rel);

// The whole command line (without the program's name): parse, run, and report an error as one line on
// `err` with kBadInput for bad input.
int run_cli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace agewalk::cli
