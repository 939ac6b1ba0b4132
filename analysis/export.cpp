#include "analysis/export.h"

#include "analysis/metric_table.h"

#include "engine/error.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <sstream>

namespace agewalk {

namespace {

constexpr double kRadToDeg = 57.29577951308232;

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

}  // namespace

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
    q["speed_law"] = r.speed_law;
    q["pattern"] = s.pattern;
    q["speed"] = speed_description(s, r);
    for (const MetricInfo& info : metric_table()) {
      if (*info.json_group) q[info.json_group][info.json_key] = m.*info.field;
      else q[info.json_key] = m.*info.field;
    }
    j["subjects"].push_back(q);
  }
  return j.dump(2) + "\n";
}

std::string metrics_csv(const StudyResult& r) {
  std::string out = "label,age,sex,height_m,leg_length_m,speed_law,pattern";
  for (const MetricInfo& info : metric_table()) out += std::string(",") + info.csv;
  out += "\n";
  for (const SubjectResult& s : r.subjects) {
    const GaitMetrics& m = s.metrics;
    const double v[] = {s.subject.subject.age, s.subject.subject.height, s.subject.body.leg_length()};
    out += s.subject.subject.label + "," + fmt("%g", v[0]) + "," + std::string(name(s.subject.subject.sex)) + "," +
           fmt("%.3f", v[1]) + "," + fmt("%.4f", v[2]) + "," + r.speed_law + "," + s.pattern;
    for (const MetricInfo& info : metric_table()) {
      const double x = m.*info.field;
      out += "," + fmt("%.6g", x);
    }
    out += "\n";
  }
  return out;
}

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
    const int w = static_cast<int>(std::max({std::strlen(info.column), std::strlen(info.unit), std::size_t{6}}));
    std::snprintf(line, sizeof line, " %*s", w, info.column);
    head += line;
    std::snprintf(line, sizeof line, " %*s", w, info.unit);
    units += line;
  }
  out += head + "\n" + units + "\n";
  for (const SubjectResult& s : r.subjects) {
    const GaitMetrics& m = s.metrics;
    std::snprintf(line, sizeof line, "%-14s %4.0f %-6s", s.subject.subject.label.substr(0, 14).c_str(),
                  s.subject.subject.age, std::string(name(s.subject.subject.sex)).c_str());
    out += line;
    for (const MetricInfo& info : metric_table()) {
      if (!(info.show & MetricInfo::kTable)) continue;
      const int w = static_cast<int>(std::max({std::strlen(info.column), std::strlen(info.unit), std::size_t{6}}));
      std::snprintf(line, sizeof line, " %*s", w, format_metric(info, m.*info.field).c_str());
      out += line;
    }
    out += "\n";
  }
  out += "\nprofiles: ";
  for (std::size_t i = 0; i < r.subjects.size(); ++i)
    out += (i ? "; " : "") + r.subjects[i].subject.subject.label + " = " + r.subjects[i].subject.profile_source;
  out += "\n";
  for (std::size_t b = 1; b < r.subjects.size(); ++b) {
    const auto& A = r.subjects[0];
    const auto& B = r.subjects[b];
    out += "\n" + B.subject.subject.label + " vs " + A.subject.subject.label + ":\n";
    for (const MetricDifference& d : compare(A.metrics, B.metrics)) {
      const MetricInfo& info = *find_metric(d.name);
      std::snprintf(line, sizeof line, "  %-24s %10s %10s %10s %+8.1f %%  %s\n", d.name.c_str(),
                    format_metric(info, d.a).c_str(), format_metric(info, d.b).c_str(),
                    format_metric(info, d.difference, true).c_str(), d.percent, d.unit.c_str());
      out += line;
    }
  }
  return out;
}

std::string curves_csv(const StudyResult& r) {
  const bool prefix = r.subjects.size() > 1;
  std::string out = "cycle_pct";
  for (const SubjectResult& s : r.subjects)
    for (const char* n : kAngleNames) out += "," + (prefix ? s.subject.subject.label + ":" : std::string()) + n;
  out += "\n";
  for (int i = 0; i <= 100; ++i) {
    out += std::to_string(i);
    for (const SubjectResult& s : r.subjects)
      for (std::size_t a = 0; a < kAngleCount; ++a) out += "," + fmt("%.4f", s.curves.mean[a][static_cast<std::size_t>(i)]);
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
    out += fmt("%.4f", t.time[f]) + "," + fmt("%.5f", t.phase[f]) + "," + fmt("%.4f", t.speed[f]);
    for (std::size_t a = 0; a < kAngleCount; ++a) out += "," + fmt("%.4f", t.angle[a][f]);
    out += "," + fmt("%.5f", t.com[f].x) + "," + fmt("%.5f", t.com[f].y) + "," + fmt("%.5f", t.com[f].z);
    out += std::string(",") + (t.engine_stance[f][0] ? "1" : "0") + "," + (t.engine_stance[f][1] ? "1" : "0") + "\n";
  }
  return out;
}

// ---------------------------------------------------------------------------------------------------
// BVH

namespace {

// Euler angles (deg) for BVH channels "Zrotation Xrotation Yrotation": R = Rz(a) Rx(b) Ry(c).
std::array<double, 3> euler_zxy(const glm::dquat& q) {
  const glm::dmat3 m = glm::mat3_cast(q);  // column-major: m[col][row]
  auto M = [&](int r, int c) { return m[c][r]; };
  const double b = std::asin(std::clamp(M(2, 1), -1.0, 1.0));
  const double c = std::atan2(-M(2, 0), M(2, 2));
  const double a = std::atan2(-M(0, 1), M(1, 1));
  return {a * kRadToDeg, b * kRadToDeg, c * kRadToDeg};
}

std::vector<int> children_of(int j) {
  std::vector<int> c;
  for (std::size_t k = 0; k < kJointCount; ++k)
    if (kJointParent[k] == j) c.push_back(static_cast<int>(k));
  return c;
}

// End site of a leaf joint, in its frame (metres).
glm::dvec3 end_site(const Body& b, int j) {
  switch (static_cast<Joint>(j)) {
    case Joint::LMidtarsal: return b.site_offset(Site::LToe);
    case Joint::RMidtarsal: return b.site_offset(Site::RToe);
    case Joint::Skullbase: return b.site_offset(Site::HeadTop);
    case Joint::LWrist: return b.site_offset(Site::LHand);
    case Joint::RWrist: return b.site_offset(Site::RHand);
    default: return {0, 0.05, 0};
  }
}

}  // namespace

std::string bvh(const SubjectResult& s) {
  const Body& body = s.subject.body;
  std::string out = "HIERARCHY\n";
  std::vector<int> order;
  std::function<void(int, int)> write = [&](int j, int depth) {
    const std::string ind(static_cast<std::size_t>(depth) * 2, ' ');
    const glm::dvec3 o = body.offset(static_cast<Joint>(j)) * 100.0;
    out += ind + (j == 0 ? "ROOT " : "JOINT ") + std::string(kJointNames[static_cast<std::size_t>(j)]) + "\n" + ind + "{\n";
    out += ind + "  OFFSET " + fmt("%.4f", o.x) + " " + fmt("%.4f", o.y) + " " + fmt("%.4f", o.z) + "\n";
    out += ind + (j == 0 ? "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
                         : "  CHANNELS 3 Zrotation Xrotation Yrotation\n");
    order.push_back(j);
    const std::vector<int> c = children_of(j);
    if (c.empty()) {
      const glm::dvec3 e = end_site(body, j) * 100.0;
      out += ind + "  End Site\n" + ind + "  {\n" + ind + "    OFFSET " + fmt("%.4f", e.x) + " " + fmt("%.4f", e.y) +
             " " + fmt("%.4f", e.z) + "\n" + ind + "  }\n";
    }
    for (int k : c) write(k, depth + 1);
    out += ind + "}\n";
  };
  write(0, 0);
  const Trial& t = s.trial;
  out += "MOTION\nFrames: " + std::to_string(t.frames()) + "\nFrame Time: " + fmt("%.6f", 1.0 / t.rate) + "\n";
  for (std::size_t f = 0; f < t.frames(); ++f) {
    const glm::dvec3 p = t.joints[f][0] * 100.0;
    std::string line = fmt("%.4f", p.x) + " " + fmt("%.4f", p.y) + " " + fmt("%.4f", p.z);
    for (int j : order) {
      const auto e = euler_zxy(t.local_rotation[f][static_cast<std::size_t>(j)]);
      line += " " + fmt("%.4f", e[0]) + " " + fmt("%.4f", e[1]) + " " + fmt("%.4f", e[2]);
    }
    out += line + "\n";
  }
  return out;
}

BvhData read_bvh(const std::string& text) {
  std::istringstream in(text);
  std::string tok;
  BvhData d;
  auto fail = [](const std::string& w) { throw LoadError("bvh", "", w); };
  in >> tok;
  if (tok != "HIERARCHY") fail("does not start with HIERARCHY");
  bool end_site = false;
  while (in >> tok && tok != "MOTION") {
    if (tok == "ROOT" || tok == "JOINT") {
      in >> tok;
      d.joints.push_back(tok);
      d.channels.emplace_back();
      d.offsets.push_back({0, 0, 0});
      end_site = false;
    } else if (tok == "End") {
      in >> tok;
      end_site = true;
    } else if (tok == "OFFSET") {
      std::array<double, 3> o{};
      in >> o[0] >> o[1] >> o[2];
      if (!end_site && !d.offsets.empty()) d.offsets.back() = o;
    } else if (tok == "CHANNELS") {
      int n = 0;
      if (!(in >> n) || n < 0 || n > 6 || d.channels.empty()) fail("has a CHANNELS line with other than 0 to 6 channels");
      for (int i = 0; i < n; ++i) {
        if (!(in >> tok)) fail("ends inside a CHANNELS line");
        d.channels.back().push_back(tok);
      }
    } else if (tok == "}") {
      end_site = false;
    }
  }
  if (tok != "MOTION") fail("has no MOTION section");
  if (!(in >> tok >> d.frames) || tok != "Frames:" || d.frames < 0 || d.frames > 10000000)
    fail("has no valid 'Frames:' line");
  if (!(in >> tok >> tok >> d.frame_time) || !(d.frame_time > 0)) fail("has no valid 'Frame Time:' line");
  if (d.joints.size() > 1000) fail("has more than 1000 joints");
  std::size_t nch = 0;
  for (const auto& c : d.channels) nch += c.size();
  if (nch == 0 && d.frames > 0) fail("has motion but no channels");
  for (int f = 0; f < d.frames; ++f) {
    std::vector<double> row(nch);
    for (double& v : row)
      if (!(in >> v)) fail("motion data ends early");
    d.motion.push_back(row);
  }
  return d;
}

// ---------------------------------------------------------------------------------------------------
// OpenSim .mot

std::string mot(const SubjectResult& s) {
  const Trial& t = s.trial;
  const std::vector<std::string> cols = {"time", "pelvis_tilt", "pelvis_list", "pelvis_rotation", "pelvis_tx",
                                         "pelvis_ty", "pelvis_tz", "hip_flexion_r", "knee_angle_r", "ankle_angle_r",
                                         "hip_flexion_l", "knee_angle_l", "ankle_angle_l", "lumbar_extension",
                                         "lumbar_rotation", "arm_flex_r", "elbow_flex_r", "arm_flex_l", "elbow_flex_l"};
  std::string out = "agewalk-" + s.subject.subject.label + "\nversion=1\nnRows=" + std::to_string(t.frames()) +
                    "\nnColumns=" + std::to_string(cols.size()) + "\ninDegrees=yes\nendheader\n";
  for (std::size_t i = 0; i < cols.size(); ++i) out += (i ? "\t" : "") + cols[i];
  out += "\n";
  auto A = [&](Angle a, std::size_t f) { return t.angle[index(a)][f]; };
  for (std::size_t f = 0; f < t.frames(); ++f) {
    const glm::dvec3 root = t.joints[f][0];
    // gait2392 signs: pelvis_tilt positive backwards (anterior tilt negative), knee flexion negative.
    const double v[] = {t.time[f], -A(Angle::PelvisTilt, f), A(Angle::PelvisObliquity, f), -A(Angle::PelvisRotation, f),
                        root.x, root.y, root.z, A(Angle::HipFlexionR, f), -A(Angle::KneeFlexionR, f),
                        A(Angle::AnkleFlexionR, f), A(Angle::HipFlexionL, f), -A(Angle::KneeFlexionL, f),
                        A(Angle::AnkleFlexionL, f), -A(Angle::TrunkFlexion, f), -A(Angle::TrunkRotation, f),
                        A(Angle::ShoulderFlexionR, f), A(Angle::ElbowFlexionR, f), A(Angle::ShoulderFlexionL, f),
                        A(Angle::ElbowFlexionL, f)};
    for (std::size_t i = 0; i < cols.size(); ++i) out += (i ? "\t" : "") + fmt("%.6f", v[i]);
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

// ---------------------------------------------------------------------------------------------------
// C3D

namespace {

// Little-endian byte writer with C3D parameter records.
struct Bytes {
  std::string b;
  void u8(int v) { b.push_back(static_cast<char>(static_cast<unsigned char>(v & 0xff))); }
  void i16(int v) { u8(v & 0xff); u8((v >> 8) & 0xff); }
  void f32(float v) {
    unsigned char c[4];
    std::memcpy(c, &v, 4);
    for (unsigned char x : c) b.push_back(static_cast<char>(x));
  }
  void str(const std::string& s, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) b.push_back(i < s.size() ? s[i] : ' ');
  }
  void pad_to_block() {
    while (b.size() % 512) b.push_back('\0');
  }
};

struct ParamWriter {
  Bytes& out;
  void group(int id, const std::string& name, const std::string& desc) {
    out.u8(static_cast<int>(name.size()));
    out.u8(-id);
    out.str(name, name.size());
    out.i16(static_cast<int>(3 + desc.size()));  // offset: 2 bytes itself + desc length byte + desc
    out.u8(static_cast<int>(desc.size()));
    out.str(desc, desc.size());
  }
  // type: -1 char, 2 int16, 4 float
  void param(int id, const std::string& name, int type, const std::vector<int>& dims, const std::string& data,
             const std::string& desc = "") {
    out.u8(static_cast<int>(name.size()));
    out.u8(id);
    out.str(name, name.size());
    const int body = 2 + 1 + 1 + static_cast<int>(dims.size()) + static_cast<int>(data.size()) + 1 + static_cast<int>(desc.size());
    out.i16(body);
    out.u8(type);
    out.u8(static_cast<int>(dims.size()));
    for (int d : dims) out.u8(d);
    out.b += data;
    out.u8(static_cast<int>(desc.size()));
    out.str(desc, desc.size());
  }
  void i16s(int id, const std::string& name, const std::vector<int>& v, bool scalar = false) {
    Bytes d;
    for (int x : v) d.i16(x);
    param(id, name, 2, scalar ? std::vector<int>{} : std::vector<int>{static_cast<int>(v.size())}, d.b);
  }
  void f32s(int id, const std::string& name, const std::vector<float>& v, bool scalar = false,
            std::vector<int> dims = {}) {
    Bytes d;
    for (float x : v) d.f32(x);
    if (dims.empty() && !scalar) dims = {static_cast<int>(v.size())};
    param(id, name, 4, dims, d.b);
  }
  void strings(int id, const std::string& name, const std::vector<std::string>& v, int len) {
    Bytes d;
    for (const auto& s : v) d.str(s, static_cast<std::size_t>(len));
    param(id, name, -1, {len, static_cast<int>(v.size())}, d.b);
  }
};

}  // namespace

std::string c3d(const SubjectResult& s) {
  const Trial& t = s.trial;
  // Points: the 18 joint centres and the sites (mm), then angle points (deg).
  std::vector<std::string> labels;
  for (auto n : kJointNames) labels.emplace_back(n);
  for (auto n : kSiteNames) labels.emplace_back(n);
  const std::vector<std::string> angle_labels = {"LHipAngles", "RHipAngles", "LKneeAngles", "RKneeAngles",
                                                 "LAnkleAngles", "RAnkleAngles", "LPelvisAngles", "RPelvisAngles"};
  for (const auto& a : angle_labels) labels.push_back(a);
  const int npoints = static_cast<int>(labels.size());
  const int frames = static_cast<int>(t.frames());

  // Events: from the kinematics, with Plug-in-Gait contexts and labels.
  std::vector<std::string> ev_ctx, ev_lab;
  std::vector<float> ev_times;
  for (const GaitEventRecord& e : t.events) {
    ev_ctx.push_back(e.side == Side::Left ? "Left" : "Right");
    ev_lab.push_back(e.heel_strike ? "Foot Strike" : "Foot Off");
    ev_times.push_back(0.0f);  // minutes
    ev_times.push_back(static_cast<float>(e.time + 1.0 / t.rate));  // seconds from frame 1 at time 1/rate
  }

  Bytes params;
  params.u8(1);
  params.u8(0x50);
  params.u8(0);   // number of parameter blocks: patched below
  params.u8(84);  // Intel processor
  ParamWriter p{params};
  p.group(1, "POINT", "3-D point parameters");
  p.i16s(1, "USED", {npoints}, true);
  p.f32s(1, "SCALE", {-1.0f}, true);
  p.f32s(1, "RATE", {static_cast<float>(t.rate)}, true);
  const std::size_t data_start_at = params.b.size();
  p.i16s(1, "DATA_START", {0}, true);  // patched below
  p.i16s(1, "FRAMES", {std::min(frames, 32767)}, true);
  p.strings(1, "LABELS", labels, 32);
  p.strings(1, "DESCRIPTIONS", std::vector<std::string>(labels.size(), ""), 16);
  p.strings(1, "UNITS", {"mm"}, 2);
  p.strings(1, "ANGLES", angle_labels, 32);
  p.strings(1, "ANGLE_UNITS", {"deg"}, 3);
  p.strings(1, "X_SCREEN", {"+X"}, 2);
  p.strings(1, "Y_SCREEN", {"+Y"}, 2);
  p.group(2, "ANALOG", "analog data parameters");
  p.i16s(2, "USED", {0}, true);
  p.f32s(2, "RATE", {static_cast<float>(t.rate)}, true);
  p.group(3, "EVENT", "gait events, detected from the kinematics");
  p.i16s(3, "USED", {static_cast<int>(ev_ctx.size())}, true);
  p.strings(3, "CONTEXTS", ev_ctx, 16);
  p.strings(3, "LABELS", ev_lab, 32);
  p.strings(3, "DESCRIPTIONS", std::vector<std::string>(ev_ctx.size(), ""), 32);
  p.strings(3, "SUBJECTS", std::vector<std::string>(ev_ctx.size(), s.subject.subject.label), 32);
  p.f32s(3, "TIMES", ev_times, false, {2, static_cast<int>(ev_ctx.size())});
  p.i16s(3, "ICON_IDS", std::vector<int>(ev_ctx.size(), 0));
  p.i16s(3, "GENERIC_FLAGS", std::vector<int>(ev_ctx.size(), 0));
  p.group(4, "TRIAL", "trial parameters");
  p.i16s(4, "ACTUAL_START_FIELD", {1, 0});
  p.i16s(4, "ACTUAL_END_FIELD", {frames & 0xffff, frames >> 16});
  p.f32s(4, "CAMERA_RATE", {static_cast<float>(t.rate)}, true);
  p.group(5, "SUBJECTS", "subjects");
  p.i16s(5, "USED", {1}, true);
  p.strings(5, "NAMES", {s.subject.subject.label}, 32);
  // End of the parameter section: a zero-length name.
  params.u8(0);
  params.u8(0);
  params.i16(0);
  params.pad_to_block();
  const int param_blocks = static_cast<int>(params.b.size() / 512);
  params.b[2] = static_cast<char>(param_blocks);
  const int data_start = 2 + param_blocks;
  // Patch DATA_START: the int16 value sits after name length, id, 4 name bytes, offset, type, dims count.
  const std::size_t v = data_start_at + 1 + 1 + 10 + 2 + 1 + 1;
  params.b[v] = static_cast<char>(data_start & 0xff);
  params.b[v + 1] = static_cast<char>((data_start >> 8) & 0xff);

  Bytes h;
  h.u8(2);
  h.u8(0x50);
  h.i16(npoints);
  h.i16(0);                      // analog measurements per frame
  h.i16(1);                      // first frame
  h.i16(std::min(frames, 32767));  // last frame
  h.i16(10);                     // maximum interpolation gap
  h.f32(-1.0f);                  // scale: negative, the data are floats
  h.i16(data_start);
  h.i16(0);                      // analog samples per frame
  h.f32(static_cast<float>(t.rate));
  h.pad_to_block();

  Bytes d;
  for (std::size_t f = 0; f < t.frames(); ++f) {
    auto point = [&](const glm::dvec3& x, double scale) {
      d.f32(static_cast<float>(x.x * scale));
      d.f32(static_cast<float>(x.y * scale));
      d.f32(static_cast<float>(x.z * scale));
      d.f32(0.0f);
    };
    for (std::size_t j = 0; j < kJointCount; ++j) point(t.joints[f][j], 1000.0);
    for (std::size_t k = 0; k < kSiteCount; ++k) point(t.sites[f][k], 1000.0);
    auto A = [&](Angle a) { return t.angle[index(a)][f]; };
    point({A(Angle::HipFlexionL), 0, 0}, 1.0);
    point({A(Angle::HipFlexionR), 0, 0}, 1.0);
    point({A(Angle::KneeFlexionL), 0, 0}, 1.0);
    point({A(Angle::KneeFlexionR), 0, 0}, 1.0);
    point({A(Angle::AnkleFlexionL), 0, 0}, 1.0);
    point({A(Angle::AnkleFlexionR), 0, 0}, 1.0);
    const glm::dvec3 pelvis(A(Angle::PelvisTilt), A(Angle::PelvisObliquity), A(Angle::PelvisRotation));
    point({pelvis.x, -pelvis.y, -pelvis.z}, 1.0);
    point(pelvis, 1.0);
  }
  d.pad_to_block();
  return h.b + params.b + d.b;
}

C3dData read_c3d(const std::string& bytes) {
  auto fail = [](const std::string& w) { throw LoadError("c3d", "", w); };
  if (bytes.size() < 1024) fail("is shorter than a header and a parameter block");
  auto need = [&](std::size_t at, std::size_t n) {
    if (at > bytes.size() || n > bytes.size() - at) fail("ends inside a record (byte " + std::to_string(at) + ")");
  };
  auto u8 = [&](std::size_t at) { need(at, 1); return static_cast<unsigned char>(bytes[at]); };
  auto s8 = [&](std::size_t at) { need(at, 1); return static_cast<signed char>(bytes[at]); };
  auto i16 = [&](std::size_t at) { need(at, 2); return static_cast<int16_t>(u8(at) | (u8(at + 1) << 8)); };
  auto f32 = [&](std::size_t at) {
    need(at, 4);
    float v;
    std::memcpy(&v, bytes.data() + at, 4);
    return v;
  };
  if (u8(1) != 0x50) fail("header byte 2 is not the C3D key 0x50");
  if (u8(0) < 2) fail("names a parameter block before the header");
  C3dData c;
  const std::size_t param_at = (static_cast<std::size_t>(u8(0)) - 1) * 512;
  c.points = i16(2);
  c.first_frame = i16(6);
  c.last_frame = i16(8);
  c.scale = f32(12);
  const int data_start = i16(16);
  c.rate = f32(20);
  if (c.points < 0 || c.first_frame < 1 || c.last_frame < c.first_frame - 1 || data_start < 2)
    fail("has a header with impossible counts");
  if (u8(param_at + 3) != 84) fail("is not an Intel-format file");
  std::map<int, std::string> groups;
  std::size_t at = param_at + 4;
  std::map<std::string, std::vector<float>> floats;
  for (int records = 0; records < 100000; ++records) {
    const int name_len = std::abs(static_cast<int>(s8(at)));
    const int id = s8(at + 1);
    if (name_len == 0) break;
    need(at + 2, static_cast<std::size_t>(name_len));
    const std::string name = bytes.substr(at + 2, static_cast<std::size_t>(name_len));
    const std::size_t off_at = at + 2 + static_cast<std::size_t>(name_len);
    const int next = i16(off_at);
    if (next < 0) fail("has a parameter record pointing backwards");
    if (id < 0) {
      groups[-id] = name;
    } else if (id > 0) {
      const int type = s8(off_at + 2);
      const int nd = u8(off_at + 3);
      std::vector<int> dims;
      for (int k = 0; k < nd; ++k) dims.push_back(u8(off_at + 4 + static_cast<std::size_t>(k)));
      const std::size_t data_at = off_at + 4 + static_cast<std::size_t>(nd);
      const std::string key = groups[id] + ":" + name;
      if (type == -1 && nd == 2) {
        need(data_at, static_cast<std::size_t>(dims[0]) * static_cast<std::size_t>(dims[1]));
        for (int k = 0; k < dims[1]; ++k) {
          std::string v = bytes.substr(data_at + static_cast<std::size_t>(k * dims[0]), static_cast<std::size_t>(dims[0]));
          while (!v.empty() && v.back() == ' ') v.pop_back();
          c.strings[key].push_back(v);
        }
      } else if (type == 4) {
        std::size_t n = 1;
        for (int dd : dims) n *= static_cast<std::size_t>(dd);
        need(data_at, 4 * n);
        for (std::size_t k = 0; k < n; ++k) floats[key].push_back(f32(data_at + 4 * k));
      }
    }
    if (next == 0) break;
    at = off_at + static_cast<std::size_t>(next);
  }
  c.labels = c.strings["POINT:LABELS"];
  c.event_contexts = c.strings["EVENT:CONTEXTS"];
  c.event_labels = c.strings["EVENT:LABELS"];
  c.event_times = floats["EVENT:TIMES"];
  const std::size_t frames = static_cast<std::size_t>(c.last_frame - c.first_frame + 1);
  const std::size_t p0 = (static_cast<std::size_t>(data_start) - 1) * 512;
  const std::size_t per_frame = static_cast<std::size_t>(c.points) * 16;
  if (p0 > bytes.size() || (per_frame > 0 && frames > (bytes.size() - p0) / per_frame)) fail("point data ends early");
  std::size_t p = p0;
  for (std::size_t f = 0; f < frames; ++f) {
    std::vector<std::array<float, 4>> fr;
    for (int k = 0; k < c.points; ++k, p += 16) fr.push_back({f32(p), f32(p + 4), f32(p + 8), f32(p + 12)});
    c.frames.push_back(fr);
  }
  return c;
}

}  // namespace agewalk
