// OpenSim .mot: writer and reader.
#include "analysis/export.h"

#include "analysis/format.h"
#include "engine/error.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

namespace agewalk {

// ---------------------------------------------------------------------------------------------------
// OpenSim .mot

std::string mot(const SubjectResult& s) {
  const Trial& t = s.trial;
  const std::vector<std::string> cols = {"time", "pelvis_tilt", "pelvis_list", "pelvis_rotation", "pelvis_tx",
                                         "pelvis_ty", "pelvis_tz", "hip_flexion_r", "knee_angle_r", "ankle_angle_r",
                                         "hip_flexion_l", "knee_angle_l", "ankle_angle_l", "lumbar_extension",
                                         "lumbar_rotation", "arm_flex_r", "elbow_flex_r", "arm_flex_l", "elbow_flex_l"};
  auto A = [&](Angle a, std::size_t f) { return t.angle[index(a)][f]; };
  std::vector<std::vector<double>> value(cols.size(), std::vector<double>(t.frames()));
  for (std::size_t f = 0; f < t.frames(); ++f) {
    const glm::dvec3 root = t.joints[f][0];
    // gait2392 signs: pelvis_tilt positive backwards (anterior tilt negative), pelvis_list positive with the
    // right side down, knee flexion negative.
    // On a path the pelvis turns with the walk's heading (about the vertical, left +, as pelvis_rotation).
    const double heading = f < t.heading.size() ? t.heading[f] * 57.29577951308232 : 0.0;
    const double v[] = {t.time[f], -A(Angle::PelvisTilt, f), -A(Angle::PelvisObliquity, f), A(Angle::PelvisRotation, f) + heading,
                        root.x, root.y, root.z, A(Angle::HipFlexionR, f), -A(Angle::KneeFlexionR, f),
                        A(Angle::AnkleFlexionR, f), A(Angle::HipFlexionL, f), -A(Angle::KneeFlexionL, f),
                        A(Angle::AnkleFlexionL, f), -A(Angle::TrunkFlexion, f), A(Angle::TrunkRotation, f),
                        A(Angle::ShoulderFlexionR, f), A(Angle::ElbowFlexionR, f), A(Angle::ShoulderFlexionL, f),
                        A(Angle::ElbowFlexionL, f)};
    for (std::size_t i = 0; i < cols.size(); ++i) value[i][f] = v[i];
  }
  // A recorded trial's coordinates are unknown where its markers were not seen (NaN): a coordinate never
  // seen is left out, and gaps are filled by straight lines between the values either side (the ends by the
  // nearest), as a lab fills its marker gaps, so that every row is whole numbers.
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < cols.size(); ++i) {
    std::vector<double>& x = value[i];
    std::size_t last = x.size();
    for (std::size_t f = 0; f < x.size(); ++f) {
      if (!std::isfinite(x[f])) continue;
      for (std::size_t g = last == x.size() ? 0 : last + 1; g < f; ++g)
        x[g] = last == x.size() ? x[f] : x[last] + (x[f] - x[last]) * static_cast<double>(g - last) / static_cast<double>(f - last);
      last = f;
    }
    if (last == x.size()) continue;  // never seen
    for (std::size_t g = last + 1; g < x.size(); ++g) x[g] = x[last];
    kept.push_back(i);
  }
  std::string out = "agewalk-" + s.subject.subject.label + "\nversion=1\nnRows=" + std::to_string(t.frames()) +
                    "\nnColumns=" + std::to_string(kept.size()) + "\ninDegrees=yes\nendheader\n";
  for (std::size_t k = 0; k < kept.size(); ++k) out += (k ? "\t" : "") + cols[kept[k]];
  out += "\n";
  for (std::size_t f = 0; f < t.frames(); ++f) {
    for (std::size_t k = 0; k < kept.size(); ++k) out += (k ? "\t" : "") + format_number("%.6f", value[kept[k]][f]);
    out += "\n";
  }
  return out;
}

std::string grf_mot(const SubjectResult& s) {
  const Trial& t = s.trial;
  const Kinetics& k = s.kinetics;
  std::vector<std::string> cols = {"time"};
  for (const char* side : {"r", "l"})
    for (const char* what : {"ground_force_v", "ground_force_p", "ground_torque_"})
      for (const char* axis : {"x", "y", "z"}) cols.push_back(std::string(side) + "_" + what + axis);
  std::string out = "agewalk-" + s.subject.subject.label + "-grf\nversion=1\nnRows=" + std::to_string(t.frames()) +
                    "\nnColumns=" + std::to_string(cols.size()) + "\ninDegrees=no\nendheader\n";
  for (std::size_t i = 0; i < cols.size(); ++i) out += (i ? "\t" : "") + cols[i];
  out += "\n";
  const double weight = body_mass(s.subject.subject) * kGravity;  // N per body weight
  const bool has = k.cop[0].size() == t.frames() && k.frame[index(Kinetic::GrfVerticalR)].size() == t.frames();
  for (std::size_t f = 0; f < t.frames(); ++f) {
    out += format_number("%.6f", t.time[f]);
    for (std::size_t side = 0; side < 2; ++side) {
      const glm::dvec3 p = has ? k.cop[side][f] : glm::dvec3(0);
      const glm::dvec3 force = has ? weight * world_force(k, side, f) : glm::dvec3(0);
      const double v[] = {force.x, force.y, force.z, p.x, p.y, p.z, 0.0, 0.0, 0.0};
      for (double x : v) out += "\t" + format_number("%.6f", x);
    }
    out += "\n";
  }
  return out;
}

MotData read_mot(const std::string& text) {
  auto fail = [](const std::string& w) { throw LoadError("mot", "", w); };
  auto integer = [&](const std::string& v, const char* key) {
    char* end = nullptr;
    const long x = std::strtol(v.c_str(), &end, 10);
    if (v.empty() || *end != '\0' || x < 0 || x > 100000000) fail(std::string("has a bad ") + key + " value '" + v + "'");
    return static_cast<int>(x);
  };
  std::istringstream in(text);
  std::string line;
  MotData d;
  bool header = true;
  while (std::getline(in, line)) {
    if (header) {
      if (line.rfind("nRows=", 0) == 0) d.rows = integer(line.substr(6), "nRows");
      else if (line.rfind("nColumns=", 0) == 0) d.columns = integer(line.substr(9), "nColumns");
      else if (line.rfind("inDegrees=", 0) == 0) d.in_degrees = line.substr(10) == "yes";
      else if (line == "endheader") {
        header = false;
        if (!std::getline(in, line)) break;
        std::istringstream ls(line);
        std::string c;
        while (ls >> c) d.labels.push_back(c);
      }
      continue;
    }
    std::istringstream ls(line);
    std::vector<double> row;
    double v;
    while (ls >> v) row.push_back(v);
    if (!row.empty()) d.data.push_back(row);
  }
  if (header) fail("has no endheader line");
  return d;
}

}  // namespace agewalk
