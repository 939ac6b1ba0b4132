#include "analysis/marker_set.h"

#include "analysis/c3d_file.h"
#include "engine/json_reader.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <set>

namespace agewalk {

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

MarkerSet MarkerSet::from_json_text(std::string_view text, const std::string& file) {
  const nlohmann::json j = parse_json(text, file);
  const JsonReader r = JsonReader::top(j, file, kFormat, {"format", "name", "description", "source", "required", "roles"});
  MarkerSet m;
  m.name_ = r.string("name");
  m.description_ = r.string_or("description", "");
  m.source_ = r.string_or("source", "");
  // "A|B|C": a marker and its alternatives.
  auto alternatives_of = [](const JsonReader& at) {
    const std::string entry = at.string();
    std::vector<std::string> alternatives;
    std::size_t from = 0;
    while (from <= entry.size()) {
      const std::size_t bar = entry.find('|', from);
      const std::string a = entry.substr(from, bar == std::string::npos ? std::string::npos : bar - from);
      if (a.empty()) at.fail("must name markers separated by '|', got \"" + entry + "\"");
      alternatives.push_back(a);
      if (bar == std::string::npos) break;
      from = bar + 1;
    }
    return alternatives;
  };
  const JsonReader req = r.at("required");
  req.expect_array(1, 512);
  for (std::size_t i = 0; i < req.size(); ++i) m.required_.push_back(alternatives_of(req.at(i)));
  if (r.has("roles")) {
    const JsonReader roles = r.at("roles");
    roles.expect_object();
    roles.allow_only({"pelvis", "heel_left", "heel_right", "toe_left", "toe_right", "hip_left", "hip_right", "knee_left",
                      "knee_right", "ankle_left", "ankle_right", "forefoot_left", "forefoot_right"});
    const JsonReader pelvis = roles.at("pelvis");
    pelvis.expect_array(1, 8);
    for (std::size_t i = 0; i < pelvis.size(); ++i) m.pelvis_.push_back(alternatives_of(pelvis.at(i)));
    m.heel_[0] = alternatives_of(roles.at("heel_right"));
    m.heel_[1] = alternatives_of(roles.at("heel_left"));
    m.toe_[0] = alternatives_of(roles.at("toe_right"));
    m.toe_[1] = alternatives_of(roles.at("toe_left"));
    // The leg's points for the angles: all four on both sides, or none.
    const char* parts[4] = {"hip", "knee", "ankle", "forefoot"};
    const bool any = roles.has("hip_left") || roles.has("hip_right") || roles.has("knee_left") || roles.has("knee_right") ||
                     roles.has("ankle_left") || roles.has("ankle_right") || roles.has("forefoot_left") || roles.has("forefoot_right");
    if (any)
      for (int side = 0; side < 2; ++side) {
        Leg& leg = m.legs_[side];
        std::vector<std::vector<std::string>>* lists[4] = {&leg.hip, &leg.knee, &leg.ankle, &leg.forefoot};
        for (int k = 0; k < 4; ++k) {
          const std::string key = std::string(parts[k]) + (side == 0 ? "_right" : "_left");
          if (!roles.has(key)) roles.fail("names some of the legs' points but not " + key + " (give all eight or none)");
          const JsonReader list = roles.at(key);
          list.expect_array(1, 4);
          for (std::size_t i = 0; i < list.size(); ++i) lists[k]->push_back(alternatives_of(list.at(i)));
        }
      }
  }
  return m;
}

MarkerSetMatch recognise_marker_set(const std::vector<std::string>& labels, const std::vector<MarkerSet>& sets) {
  std::set<std::string> have;
  for (const std::string& l : labels) have.insert(lower(bare_label(l)));
  MarkerSetMatch best;
  for (const MarkerSet& s : sets) {
    MarkerSetMatch m;
    m.set = s.name();
    m.needed = s.required().size();
    for (const auto& alternatives : s.required()) {
      const bool any = std::any_of(alternatives.begin(), alternatives.end(), [&](const std::string& a) { return have.count(lower(a)) > 0; });
      if (any) {
        ++m.found;
      } else {
        std::string name;
        for (const std::string& a : alternatives) name += (name.empty() ? "" : "|") + a;
        m.missing.push_back(name);
      }
    }
    m.recognised = m.found == m.needed;
    const double share = m.needed ? static_cast<double>(m.found) / static_cast<double>(m.needed) : 0.0;
    const double best_share = best.needed ? static_cast<double>(best.found) / static_cast<double>(best.needed) : -1.0;
    if (share > best_share) best = m;
  }
  return best;
}

std::size_t find_marker(const std::vector<std::string>& labels, const std::vector<std::string>& alternatives) {
  for (const std::string& a : alternatives)
    for (std::size_t k = 0; k < labels.size(); ++k)
      if (lower(bare_label(labels[k])) == lower(a)) return k;
  return labels.size();
}

std::vector<MarkerSet> builtin_marker_sets() {
  std::vector<MarkerSet> out;
  for (const std::string& n : MarkerSet::builtin_names()) out.push_back(MarkerSet::builtin(n));
  return out;
}

}  // namespace agewalk
