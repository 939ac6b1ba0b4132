// Metrics (JSON, CSV, text table), curves (CSV, JSON) and time series (CSV). The motion formats are in
// export_bvh.cpp, export_mot.cpp and export_c3d.cpp.
#include "analysis/export.h"

#include "analysis/format.h"
#include "analysis/metric_table.h"

#include <nlohmann/json.hpp>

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
// Metrics and curves

std::string metrics_json(const StudyResult& r) {
  nlohmann::ordered_json j;
  j["subjects"] = nlohmann::ordered_json::array();
  for (const SubjectResult& s : r.subjects) {
    const GaitMetrics& m = s.metrics;
    nlohmann::ordered_json q;
    q["label"] = s.subject.subject.label;
    q["age"] = s.subject.subject.age;
    q["sex"] = std::string(name(s.subject.subject.sex));
    q["height_m"] = s.subject.subject.height;
    q["leg_length_m"] = s.subject.body.leg_length();
    q["mass_kg"] = body_mass(s.subject.subject);
    q["speed_law"] = r.speed_law;
    q["pattern"] = s.pattern;
    q["speed"] = speed_description(s, r);
    for (const MetricInfo& info : metric_table()) {
      if (*info.json_group) q[nlohmann::ordered_json::json_pointer("/" + std::string(info.json_group) + "/" + info.json_key)] = info.value(m);
      else q[info.json_key] = info.value(m);
    }
    j["subjects"].push_back(q);
  }
  return j.dump(2) + "\n";
}

std::string metrics_csv(const StudyResult& r) {
  std::string out = "label,age,sex,height_m,leg_length_m,mass_kg,speed_law,pattern,speed";
  for (const MetricInfo& info : metric_table()) out += std::string(",") + info.csv;
  out += "\n";
  for (const SubjectResult& s : r.subjects) {
    const GaitMetrics& m = s.metrics;
    const double v[] = {s.subject.subject.age, s.subject.subject.height, s.subject.body.leg_length(),
                        body_mass(s.subject.subject)};
    out += csv_text(s.subject.subject.label) + "," + format_number("%g", v[0]) + "," + std::string(name(s.subject.subject.sex)) + "," +
           format_number("%.3f", v[1]) + "," + format_number("%.4f", v[2]) + "," + format_number("%.1f", v[3]) + "," +
           r.speed_law + "," + s.pattern + "," + csv_text(speed_description(s, r));
    for (const MetricInfo& info : metric_table()) {
      const double x = info.value(m);
      out += "," + csv_number("%.6g", x);
    }
    out += "\n";
  }
  return out;
}

namespace {

// A text-table column: as wide as its header or its unit, at least 6.
int column_width(const MetricInfo& info) {
  return static_cast<int>(std::max({std::strlen(info.column), std::strlen(info.unit), std::size_t{6}}));
}

}  // namespace

std::string metrics_table(const StudyResult& r) {
  // What each subject walked: one pattern for all or each its own; each subject's speed.
  std::string patterns, speeds;
  bool one_pattern = true;
  for (const SubjectResult& s : r.subjects) one_pattern = one_pattern && s.pattern == r.subjects.front().pattern;
  for (std::size_t i = 0; i < r.subjects.size(); ++i) {
    const SubjectResult& s = r.subjects[i];
    const std::string sep = i ? ", " : "";
    patterns += sep + s.subject.subject.label + " = " + s.pattern;
    speeds += sep + s.subject.subject.label + " = " + speed_description(s, r);
  }
  if (one_pattern && !r.subjects.empty()) patterns = r.subjects.front().pattern;
  std::string out = r.title + "\npattern" + (one_pattern ? ": " : "s: ") + patterns + "; speed law: " + r.speed_law +
                    "\nspeeds: " + speeds + "\nmeasured from gait events detected in the kinematics\n\n";
  char line[512];
  // One column per metric the table shows, as wide as its header or unit.
  std::string head, units, rows;
  std::snprintf(line, sizeof line, "%-14s %4s %-6s", "subject", "age", "sex");
  head = line;
  std::snprintf(line, sizeof line, "%-14s %4s %-6s", "", "y", "");
  units = line;
  for (const MetricInfo& info : metric_table()) {
    if (!(info.show & MetricInfo::kTable)) continue;
    const int w = column_width(info);
    std::snprintf(line, sizeof line, " %*s", w, info.column);
    head += line;
    std::snprintf(line, sizeof line, " %*s", w, info.unit);
    units += line;
  }
  out += head + "\n" + units + "\n";
  for (const SubjectResult& s : r.subjects) {
    const GaitMetrics& m = s.metrics;
    std::snprintf(line, sizeof line, "%s %4.0f %-6s", text_column(s.subject.subject.label, 14).c_str(),
                  s.subject.subject.age, std::string(name(s.subject.subject.sex)).c_str());
    out += line;
    for (const MetricInfo& info : metric_table()) {
      if (!(info.show & MetricInfo::kTable)) continue;
      const int w = column_width(info);
      std::snprintf(line, sizeof line, " %*s", w, format_metric(info, info.value(m)).c_str());
      out += line;
    }
    out += "\n";
  }
  out += "\nprofiles: ";
  for (std::size_t i = 0; i < r.subjects.size(); ++i)
    out += (i ? "; " : "") + r.subjects[i].subject.subject.label + " = " + r.subjects[i].subject.profile_source;
  out += "\n";
  const std::size_t a = compared_pair(r).a;
  for (std::size_t b = 0; b < r.subjects.size(); ++b) {
    if (b == a) continue;
    const auto& A = r.subjects[a];
    const auto& B = r.subjects[b];
    out += "\n" + B.subject.subject.label + " vs " + A.subject.subject.label + ":\n";
    for (const MetricDifference& d : compare(A.metrics, B.metrics)) {
      const MetricInfo& info = *find_metric(d.name);
      const std::string pct = std::isnan(d.percent) ? "       -  " : format_number("%+8.1f %%", d.percent);
      std::snprintf(line, sizeof line, "  %-24s %10s %10s %10s %s  %s\n", d.name.c_str(),
                    format_metric(info, d.a).c_str(), format_metric(info, d.b).c_str(),
                    format_metric(info, d.difference, true).c_str(), pct.c_str(), d.unit.c_str());
      out += line;
    }
  }
  return out;
}

std::string curves_csv(const StudyResult& r) {
  const bool prefix = r.subjects.size() > 1;
  std::string out = "cycle_pct";
  for (const SubjectResult& s : r.subjects)
    for (const char* n : kAngleNames) out += "," + csv_text((prefix ? s.subject.subject.label + ":" : std::string()) + n);
  for (const SubjectResult& s : r.subjects)
    for (const char* n : kKineticNames) out += "," + csv_text((prefix ? s.subject.subject.label + ":" : std::string()) + n);
  out += "\n";
  for (int i = 0; i <= 100; ++i) {
    const auto at = static_cast<std::size_t>(i);
    out += std::to_string(i);
    for (const SubjectResult& s : r.subjects)
      for (std::size_t a = 0; a < kAngleCount; ++a) out += "," + csv_number("%.4f", s.curves.mean[a][at]);
    for (const SubjectResult& s : r.subjects)
      for (std::size_t q = 0; q < kKineticCount; ++q) out += "," + csv_number("%.4f", s.kinetics.curve[q].mean[at]);
    out += "\n";
  }
  return out;
}

std::string curves_json(const StudyResult& r) {
  nlohmann::ordered_json j;
  j["cycle_pct"] = nlohmann::ordered_json::array();
  for (int i = 0; i <= 100; ++i) j["cycle_pct"].push_back(i);
  j["subjects"] = nlohmann::ordered_json::array();
  for (const SubjectResult& s : r.subjects) {
    nlohmann::ordered_json q;
    q["label"] = s.subject.subject.label;
    q["toe_off_pct"] = {{"right", s.curves.toe_off_pct[0]}, {"left", s.curves.toe_off_pct[1]}};
    for (std::size_t a = 0; a < kAngleCount; ++a)
      q["curves"][kAngleNames[a]] = {{"mean", s.curves.mean[a]}, {"sd", s.curves.sd[a]}, {"strides", s.curves.strides[a]}};
    // Kinetics: forces in body weights, the centre of pressure in m along the foot, moments N m/kg, powers W/kg.
    for (std::size_t k = 0; k < kKineticCount; ++k) {
      const CycleCurve& c = s.kinetics.curve[k];
      q["curves"][kKineticNames[k]] = {{"mean", c.mean}, {"sd", c.sd}, {"strides", c.strides}};
    }
    j["subjects"].push_back(q);
  }
  return j.dump(1) + "\n";
}

std::string timeseries_csv(const SubjectResult& s) {
  const Trial& t = s.trial;
  std::string out = "time_s,phase,speed_mps";
  for (const char* n : kAngleNames) out += std::string(",") + n;
  out += ",com_x_m,com_y_m,com_z_m,stance_r,stance_l\n";
  for (std::size_t f = 0; f < t.frames(); ++f) {
    out += format_number("%.4f", t.time[f]) + "," + format_number("%.5f", t.phase[f]) + "," + csv_number("%.4f", t.speed[f]);
    for (std::size_t a = 0; a < kAngleCount; ++a) out += "," + csv_number("%.4f", t.angle[a][f]);
    out += "," + csv_number("%.5f", t.com[f].x) + "," + csv_number("%.5f", t.com[f].y) + "," + csv_number("%.5f", t.com[f].z);
    out += std::string(",") + (t.engine_stance[f][0] ? "1" : "0") + "," + (t.engine_stance[f][1] ? "1" : "0") + "\n";
  }
  return out;
}

}  // namespace agewalk
