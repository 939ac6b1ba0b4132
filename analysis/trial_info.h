// What a recorded trial's file holds, before anything is imported: `agewalk-cli trial info FILE`.
#pragma once

#include "analysis/c3d_file.h"
#include "analysis/marker_gait.h"
#include "analysis/marker_set.h"
#include "engine/speed_law.h"

#include <optional>
#include <string>
#include <vector>

namespace agewalk {

// What a force platform recorded: its largest force and how long it carried more than 20 N.
struct PlateSummary {
  int type = 0;
  double peak_force_n = 0;
  double loaded_s = 0, first_loaded_s = -1;  // on the file's clock (its events'); -1 when never loaded
};

// What the file says about the person, as labs write it: the SUBJECTS or SUBJECT group (AGE, SEX or GENDER,
// HEIGHT, MASS or WEIGHT) and Vicon's PROCESSING group (Height in mm, Bodymass in kg, Age). A height is read
// as metres up to 3, centimetres from 100 to 300 and millimetres from 1000; the first subject's values
// where the group holds several.
struct FilePerson {
  std::optional<double> age, height_m, mass_kg;
  std::optional<Sex> sex;
  std::vector<std::string> sources;   // the parameters the values came from, e.g. "PROCESSING:Height"
  std::vector<std::string> problems;  // values found but not usable, each naming its parameter
  // Per value: the parameter it came from, or (empty when it did) why the file's was not used.
  std::string age_from, sex_from, height_from, mass_from;
  std::string age_problem, sex_problem, height_problem, mass_problem;
  bool empty() const { return !age && !height_m && !mass_kg && !sex; }
};
FilePerson person_in_file(const C3dFile& file);

struct TrialInfo {
  std::string path;
  C3dFile file;
  MarkerSetMatch marker_set;  // against the built-in sets and any given
  std::vector<PlateSummary> plates;
  std::string plates_problem;  // why the plates could not be read ("" when they could)
  // The walk from the markers of the recognised set (and the plates), or why there is none.
  std::optional<MarkerGait> gait;
  std::string gait_problem;
  FilePerson person;  // from the file's parameters
};

// Reads a C3D file (any of its processor formats); throws LoadError naming the file and what is wrong.
TrialInfo describe_trial(const std::string& path, const std::vector<MarkerSet>& extra_sets = {});
std::string trial_info_json(const TrialInfo& t);
std::string trial_info_table(const TrialInfo& t);

}  // namespace agewalk
