// What a recorded trial's file holds, before anything is imported: `agewalk-cli trial info FILE`.
#pragma once

#include "analysis/c3d_file.h"
#include "analysis/marker_gait.h"
#include "analysis/marker_set.h"

#include <optional>

#include <string>

namespace agewalk {

// What a force platform recorded: its largest force and how long it carried more than 20 N.
struct PlateSummary {
  int type = 0;
  double peak_force_n = 0;
  double loaded_s = 0, first_loaded_s = -1;  // on the file's clock (its events'); -1 when never loaded
};

struct TrialInfo {
  std::string path;
  C3dFile file;
  MarkerSetMatch marker_set;  // against the built-in sets and any given
  std::vector<PlateSummary> plates;
  std::string plates_problem;  // why the plates could not be read ("" when they could)
  // The walk from the markers of the recognised set (and the plates), or why there is none.
  std::optional<MarkerGait> gait;
  std::string gait_problem;
};

// Reads a C3D file (any of its processor formats); throws LoadError naming the file and what is wrong.
TrialInfo describe_trial(const std::string& path, const std::vector<MarkerSet>& extra_sets = {});
std::string trial_info_json(const TrialInfo& t);
std::string trial_info_table(const TrialInfo& t);

}  // namespace agewalk
