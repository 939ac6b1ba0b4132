// Replays the inputs kept in tests/fuzz_regressions/ (found by `make fuzz`, or written by hand to probe
// the parsers' edges) against the fuzzing contract: load, or be refused with a LoadError.
#include "analysis/c3d_file.h"
#include "analysis/export.h"
#include "analysis/session.h"
#include "engine/error.h"
#include "engine/pattern.h"
#include "engine/profile.h"
#include "engine/speed_law.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>

using namespace agewalk;

TEST(FuzzRegressions, EveryKeptInputLoadsOrIsRefusedWithALoadError) {
  const std::map<std::string, std::function<void(const std::string&)>> parsers = {
      {"session", [](const std::string& t) { (void)Session::from_json_text(t, "regression.agewalk.json"); }},
      {"gait", [](const std::string& t) { (void)Profile::from_json_text(t, "regression.gait.json").at(1.0); }},
      {"pattern", [](const std::string& t) { (void)Pattern::from_json_text(t, "regression.pattern.json"); }},
      {"speed_law", [](const std::string& t) { (void)SpeedLaw::from_json_text(t, "regression.speed-law.json"); }},
      {"bvh", [](const std::string& t) { (void)read_bvh(t); }},
      {"mot", [](const std::string& t) { (void)read_mot(t); }},
      {"c3d", [](const std::string& t) { (void)read_c3d(t); }},
      {"c3d_file", [](const std::string& t) { (void)force_plates(read_c3d_file(t, "regression.c3d"), "regression.c3d"); }},
  };
  const std::filesystem::path root = std::filesystem::path(AGEWALK_SOURCE_DIR) / "tests" / "fuzz_regressions";
  int replayed = 0;
  for (const auto& [name, parse] : parsers) {
    const auto dir = root / name;
    if (!std::filesystem::exists(dir)) continue;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      std::ifstream in(entry.path(), std::ios::binary);
      std::ostringstream ss;
      ss << in.rdbuf();
      try {
        parse(ss.str());
      } catch (const LoadError&) {
      } catch (const std::exception& e) {
        ADD_FAILURE() << entry.path() << ": escaped as " << e.what();
      }
      ++replayed;
    }
  }
  EXPECT_GT(replayed, 5);
}
