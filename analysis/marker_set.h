// Marker sets as data files (data/marker_sets/*.marker-set.json, or a user's own): the markers a set
// needs, so that a trial's set is recognised from the labels it holds, and a file that holds none of them
// says which markers were missing.
#pragma once

#include "engine/data_file.h"

#include <string>
#include <string_view>
#include <vector>

namespace agewalk {

class MarkerSet : public DataFile<MarkerSet> {
 public:
  static constexpr const char* kFormat = "agewalk-marker-set/1";
  static constexpr FileKind kFile{".marker-set.json", "marker_set", "marker set"};
  static MarkerSet from_json_text(std::string_view text, const std::string& file);

  const std::string& name() const { return name_; }
  const std::string& description() const { return description_; }
  // Each required marker, with its alternatives ("SACR|VSAC|LPSI" -> {"SACR", "VSAC", "LPSI"}).
  const std::vector<std::vector<std::string>>& required() const { return required_; }
  // What the gait analysis of a trial takes from the set ("roles"; empty without): the pelvis markers whose
  // mean is the pelvis centre (each with its alternatives), and per side (0 right, 1 left) the heel and
  // toe markers (each with its alternatives).
  const std::vector<std::vector<std::string>>& pelvis() const { return pelvis_; }
  const std::vector<std::string>& heel(int side) const { return heel_[side]; }
  const std::vector<std::string>& toe(int side) const { return toe_[side]; }
  bool has_roles() const { return !pelvis_.empty(); }
  // For the sagittal angles (optional roles): per side, the markers whose mean is the thigh's top (the
  // greater trochanter, as Winter's), the knee, the ankle and the forefoot (each with alternatives); empty
  // when the set names none.
  struct Leg {
    std::vector<std::vector<std::string>> hip, knee, ankle, forefoot;
  };
  const Leg& leg(int side) const { return legs_[side]; }
  bool has_leg_roles() const { return !legs_[0].hip.empty(); }

 private:
  std::string name_, description_, source_;
  std::vector<std::vector<std::string>> required_;
  std::vector<std::vector<std::string>> pelvis_;
  std::vector<std::string> heel_[2], toe_[2];
  Leg legs_[2];
};

struct MarkerSetMatch {
  std::string set;                   // the best-matching set's name ("" when there are no sets)
  bool recognised = false;           // every marker it needs is there
  std::size_t found = 0, needed = 0;
  std::vector<std::string> missing;  // as the set names them ("LTIB|LSHA")
};

// The set that matches the labels best (subject prefixes and case ignored): recognised when all its markers
// are there.
MarkerSetMatch recognise_marker_set(const std::vector<std::string>& labels, const std::vector<MarkerSet>& sets);
// Where the labels hold a marker: the index of the first of its alternatives found (subject prefixes and
// case ignored, as recognise_marker_set), or labels.size() when none is there.
std::size_t find_marker(const std::vector<std::string>& labels, const std::vector<std::string>& alternatives);
// The built-in sets.
std::vector<MarkerSet> builtin_marker_sets();

}  // namespace agewalk
