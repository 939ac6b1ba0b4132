// The walker's stateless stages as jobs, after ozz-animation's runtime: each a small struct of inputs and
// outputs (spans, so that one job serves one walker or a batch of them), with validate(), which says what
// is wrong with its inputs (empty: nothing), and run(), which does the work and returns false, writing
// nothing, when validate() would complain. The Walker orchestrates them around its stateful stages (the
// velocity control loop's cache, the stride trim, the stride-time draws); the foot lock is a job too, whose
// state the walker holds (engine/foot_lock.h) — see docs/ENGINE.md for the picture.
//
//   GaitSolveJob         the velocity control loop for a speed: RV_t, f', L', RDs'
//   SamplePatternJob     the personified pattern at cycle phases: every DOF of both sides
//   ForwardKinematicsJob local rotations and the root down the joint tree: world rotations and positions
//   SitesJob             the skeleton's sites (heels, balls, toes, head top, hands) from the joints
//   ComJob               the whole-body centre of mass from the segments (Dempster via Winter)
#pragma once

#include "engine/body.h"
#include "engine/dof.h"
#include "engine/pattern.h"
#include "engine/profile.h"

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <cstddef>
#include <string>

namespace agewalk {

// A view of contiguous elements (C++17 has no std::span).
template <class T>
struct Span {
  T* data = nullptr;
  std::size_t size = 0;
  Span() = default;
  Span(T* d, std::size_t n) : data(d), size(n) {}
  template <std::size_t N>
  Span(std::array<std::remove_const_t<T>, N>& a) : data(a.data()), size(N) {}  // NOLINT: implicit by design
  template <std::size_t N>
  Span(const std::array<std::remove_const_t<T>, N>& a) : data(a.data()), size(N) {}  // NOLINT
  T& operator[](std::size_t i) const { return data[i]; }
};

struct GaitSolution;

// The velocity control loop (MODEL.md section 3) for one requested speed.
struct GaitSolveJob {
  const Body* body = nullptr;
  const Pattern* pattern = nullptr;
  const Profile* profile = nullptr;
  double speed = 0;  // m/s, >= 0
  GaitSolution* output = nullptr;
  std::string validate() const;
  bool run() const;
};

using DofValues = std::array<std::array<double, kDofCount>, 2>;  // [side][dof]

// The personified pattern at each of `phases` (the right leg's, in [0, 1); the left runs half a cycle behind):
// `output[i]` holds every DOF of both sides. Hip flexion may be compiled at another velocity than the other
// DOFs (the control loop's RV_t): the tracks are given as compiled.
struct SamplePatternJob {
  const std::array<CompiledTrajectory, kDofCount>* tracks = nullptr;
  const Personification* personification = nullptr;
  Span<const double> phases;
  Span<DofValues> output;
  std::string validate() const;
  bool run() const;
};

// Poses: the root's position and each joint's rotation relative to its parent (the root's in the world), in;
// world rotations and joint positions out, for as many poses as the spans hold.
using JointRotations = std::array<glm::dquat, kJointCount>;
using JointPositions = std::array<glm::dvec3, kJointCount>;
using SitePositions = std::array<glm::dvec3, kSiteCount>;
struct ForwardKinematicsJob {
  const Body* body = nullptr;
  Span<const glm::dvec3> root;
  Span<const JointRotations> local;
  Span<JointRotations> world;
  Span<JointPositions> positions;
  std::string validate() const;
  bool run() const;
};

struct SitesJob {
  const Body* body = nullptr;
  Span<const JointRotations> world;
  Span<const JointPositions> joints;
  Span<SitePositions> sites;
  std::string validate() const;
  bool run() const;
};

struct ComJob {
  const Body* body = nullptr;
  Span<const JointPositions> joints;
  Span<const SitePositions> sites;
  Span<glm::dvec3> com;
  std::string validate() const;
  bool run() const;
};

}  // namespace agewalk
