// BVH: writer and reader.
#include "analysis/export.h"

#include "analysis/format.h"
#include "engine/error.h"

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

namespace agewalk {

namespace {

constexpr double kRadToDeg = 57.29577951308232;

}  // namespace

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
    out += ind + "  OFFSET " + format_number("%.4f", o.x) + " " + format_number("%.4f", o.y) + " " + format_number("%.4f", o.z) + "\n";
    out += ind + (j == 0 ? "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
                         : "  CHANNELS 3 Zrotation Xrotation Yrotation\n");
    order.push_back(j);
    const std::vector<int> c = children_of(j);
    if (c.empty()) {
      const glm::dvec3 e = end_site(body, j) * 100.0;
      out += ind + "  End Site\n" + ind + "  {\n" + ind + "    OFFSET " + format_number("%.4f", e.x) + " " + format_number("%.4f", e.y) +
             " " + format_number("%.4f", e.z) + "\n" + ind + "  }\n";
    }
    for (int k : c) write(k, depth + 1);
    out += ind + "}\n";
  };
  write(0, 0);
  const Trial& t = s.trial;
  out += "MOTION\nFrames: " + std::to_string(t.frames()) + "\nFrame Time: " + format_number("%.6f", 1.0 / t.rate) + "\n";
  for (std::size_t f = 0; f < t.frames(); ++f) {
    const glm::dvec3 p = t.joints[f][0] * 100.0;
    std::string line = format_number("%.4f", p.x) + " " + format_number("%.4f", p.y) + " " + format_number("%.4f", p.z);
    for (int j : order) {
      const auto e = euler_zxy(t.local_rotation[f][static_cast<std::size_t>(j)]);
      line += " " + format_number("%.4f", e[0]) + " " + format_number("%.4f", e[1]) + " " + format_number("%.4f", e[2]);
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

}  // namespace agewalk
