#include "engine/jobs.h"

#include "engine/fast_math.h"
#include "engine/spline.h"
#include "engine/walker.h"
#include "engine/walker_internal.h"

#include <algorithm>
#include <cmath>

namespace agewalk {

namespace {

using walker_detail::kDeg;
using walker_detail::kRvFloor;

// The stance foot's forward excursion from heel strike to toe off (sagittal leg kinematics), of the generic or
// the personified pattern.
double excursion(const Body& body, const CompiledTrajectory& hip, const CompiledTrajectory& knee, const Personification* p,
                 double rds) {
  const double l1 = body.dims().thigh, l2 = body.dims().shank;
  auto x = [&](double t) {
    double h = hip(t), k = knee(t);
    if (p) {
      h = p->apply(Dof::HipFlexion, h);
      k = p->apply(Dof::KneeFlexion, k);
    }
    return l1 * std::sin(h * kDeg) + l2 * std::sin((h - k) * kDeg);
  };
  return x(0.0) - x(rds);
}


template <class A, class B>
std::string same_size(const char* what_a, const Span<A>& a, const char* what_b, const Span<B>& b) {
  if (a.size == b.size) return "";
  return std::string(what_a) + " and " + what_b + " must hold as many poses (" + std::to_string(a.size) + " and " +
         std::to_string(b.size) + ")";
}

}  // namespace

std::string GaitSolveJob::validate() const {
  if (!body || !pattern || !profile || !output) return "GaitSolveJob: body, pattern, profile and output are required";
  if (!(speed >= 0) || !std::isfinite(speed)) return "GaitSolveJob: the speed must be a number >= 0 m/s";
  return "";
}

bool GaitSolveJob::run() const {
  if (!validate().empty()) return false;

  const GlobalLaws& laws = pattern->laws();
  const double ht = body->leg_length();
  const double v = std::max(speed, 0.0);
  GaitSolution g;
  g.rv = std::clamp(v / ht, kRvFloor, laws.rv_max);
  Personification p;
  profile->at(g.rv, p);
  auto rds_of = [&](double rv) { return laws.relative_support(laws.cycle_duration(rv)); };
  CompiledTrajectory knee;
  pattern->compile(Dof::KneeFlexion, g.rv, rds_of(g.rv), knee);
  auto ratio = [&](double x) {
    const double rds = rds_of(x);
    CompiledTrajectory hip;
    pattern->compile(Dof::HipFlexion, x, rds, hip);
    const double e = excursion(*body, hip, knee, nullptr, rds);
    const double ep = excursion(*body, hip, knee, &p, rds);
    return e > 1e-9 ? ep / e : 1.0;
  };
  // Solve RV_t * r(RV_t) = RV, i.e. L'(RV_t) f(RV_t) = V. The identity profile gives r = 1 at once.
  auto residual = [&](double x) { return x * ratio(x) - g.rv; };
  double x = g.rv;
  double fx = residual(x);
  if (std::fabs(fx) > 1e-12 * g.rv) {
    double lo = kRvFloor * 0.1, hi = laws.rv_max;
    double flo = residual(lo), fhi = residual(hi);
    if (fhi < 0) {
      x = hi;
      g.saturated = true;
    } else if (flo > 0) {
      x = lo;
    } else {
      // Illinois regula falsi: bracketed and superlinear.
      int side = 0;
      for (int it = 0; it < 100; ++it) {
        x = (lo * fhi - hi * flo) / (fhi - flo);
        fx = residual(x);
        if (std::fabs(fx) < 1e-13 * g.rv || hi - lo < 1e-14) break;
        if (fx * fhi > 0) {
          hi = x;
          fhi = fx;
          if (side == -1) flo *= 0.5;
          side = -1;
        } else {
          lo = x;
          flo = fx;
          if (side == 1) fhi *= 0.5;
          side = 1;
        }
      }
    }
  }
  g.rv_theory = x;
  g.excursion_ratio = ratio(x);
  g.stride_length = laws.relative_stride(x) * ht * g.excursion_ratio;
  g.frequency = v > 0 ? v / g.stride_length : 0.0;
  const double dc = g.frequency > 0 ? 1.0 / g.frequency : laws.cycle_duration(g.rv);
  g.stance_fraction = std::clamp(laws.relative_support(dc) + p.stance_offset, 0.505, 0.95);
  *output = g;
  return true;
}

std::string SamplePatternJob::validate() const {
  if (!tracks || !personification) return "SamplePatternJob: tracks and personification are required";
  if (const std::string e = same_size("phases", phases, "output", output); !e.empty()) return "SamplePatternJob: " + e;
  for (std::size_t i = 0; i < phases.size; ++i)
    if (!(phases[i] >= 0.0 && phases[i] < 1.0)) return "SamplePatternJob: a phase is in [0, 1), got " + std::to_string(phases[i]);
  return "";
}

bool SamplePatternJob::run() const {
  if (!validate().empty()) return false;
  const Personification& pers = *personification;
  for (std::size_t i = 0; i < phases.size; ++i) {
    DofValues& out = output[i];
    for (int s = 0; s < 2; ++s) {
      const double t = s == 0 ? phases[i] : wrap01(phases[i] + 0.5);
      for (std::size_t d = 0; d < kDofCount; ++d) {
        const Dof dof = static_cast<Dof>(d);
        if (s == 1 && !is_sided(dof)) {
          out[1][d] = out[0][d];
          continue;
        }
        out[static_cast<std::size_t>(s)][d] = pers.apply(dof, (*tracks)[d](t));
      }
    }
  }
  return true;
}

std::string ForwardKinematicsJob::validate() const {
  if (!body) return "ForwardKinematicsJob: a body is required";
  std::string e = same_size("root", root, "local", local);
  if (e.empty()) e = same_size("local", local, "world", world);
  if (e.empty()) e = same_size("world", world, "positions", positions);
  return e.empty() ? e : "ForwardKinematicsJob: " + e;
}

bool ForwardKinematicsJob::run() const {
  if (!validate().empty()) return false;
  for (std::size_t i = 0; i < root.size; ++i) {
    const JointRotations& L = local[i];
    JointRotations& W = world[i];
    JointPositions& P = positions[i];
    W[0] = L[0];
    P[0] = root[i];
    for (std::size_t j = 1; j < kJointCount; ++j) {
      const auto p = static_cast<std::size_t>(kJointParent[j]);
      W[j] = W[p] * L[j];
      P[j] = P[p] + W[p] * body->offset(static_cast<Joint>(j));
    }
  }
  return true;
}

std::string SitesJob::validate() const {
  if (!body) return "SitesJob: a body is required";
  std::string e = same_size("world", world, "joints", joints);
  if (e.empty()) e = same_size("joints", joints, "sites", sites);
  return e.empty() ? e : "SitesJob: " + e;
}

bool SitesJob::run() const {
  if (!validate().empty()) return false;
  for (std::size_t i = 0; i < joints.size; ++i)
    for (std::size_t k = 0; k < kSiteCount; ++k) {
      const auto parent = index(body->site_parent(static_cast<Site>(k)));
      sites[i][k] = joints[i][parent] + world[i][parent] * body->site_offset(static_cast<Site>(k));
    }
  return true;
}

std::string ComJob::validate() const {
  if (!body) return "ComJob: a body is required";
  std::string e = same_size("joints", joints, "sites", sites);
  if (e.empty()) e = same_size("joints", joints, "com", com);
  return e.empty() ? e : "ComJob: " + e;
}

bool ComJob::run() const {
  if (!validate().empty()) return false;
  const SegmentMass& m = body->mass();
  auto along = [](const glm::dvec3& a, const glm::dvec3& b, double f) { return a + f * (b - a); };
  for (std::size_t i = 0; i < joints.size; ++i) {
    const JointPositions& P = joints[i];
    const SitePositions& S = sites[i];
    auto J = [&](Joint j) -> const glm::dvec3& { return P[index(j)]; };
    glm::dvec3 c(0.0);
    for (int s = 0; s < 2; ++s) {
      const bool r = s == 0;
      c += m.thigh * along(J(r ? Joint::RHip : Joint::LHip), J(r ? Joint::RKnee : Joint::LKnee), m.thigh_com);
      c += m.shank * along(J(r ? Joint::RKnee : Joint::LKnee), J(r ? Joint::RAnkle : Joint::LAnkle), m.shank_com);
      c += m.foot * along(J(r ? Joint::RAnkle : Joint::LAnkle), J(r ? Joint::RMidtarsal : Joint::LMidtarsal), m.foot_com);
      c += m.upper_arm * along(J(r ? Joint::RShoulder : Joint::LShoulder), J(r ? Joint::RElbow : Joint::LElbow), m.upper_arm_com);
      c += m.forearm * along(J(r ? Joint::RElbow : Joint::LElbow), J(r ? Joint::RWrist : Joint::LWrist), m.forearm_com);
      c += m.hand * along(J(r ? Joint::RWrist : Joint::LWrist), S[index(r ? Site::RHand : Site::LHand)], m.hand_com);
    }
    c += m.head_neck * along(J(Joint::Skullbase), S[index(Site::HeadTop)], 0.25);
    const glm::dvec3 mid_shoulder = 0.5 * (J(Joint::RShoulder) + J(Joint::LShoulder));
    c += m.trunk * along(J(Joint::HumanoidRoot), mid_shoulder, m.trunk_com);
    com[i] = c;  // the fractions sum to 1
  }
  return true;
}

}  // namespace agewalk
