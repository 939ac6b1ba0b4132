// A crowd for animators (`agewalk-cli render --crowd N`): N people of mixed ages, drawn from the population
// data (population.h), each walked as the model walks a person of that age, height and preferred speed, and
// placed in a scene:
// - a corridor: straight lanes, both ways in turn;
// - a plaza: the same lanes across an open square, bent around a round fountain in its middle, so that the
//   walkers turn into and out of the curves (each follows its lane as a path, engine/path.h).
// In each lane the fastest walks in front, so no one catches up with another; lanes never cross (a lane
// further from the middle bends less), so no two walkers meet. No rendering here (viz/crowd.h draws it).
#pragma once

#include "analysis/trial.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace agewalk {

enum class CrowdScene { Corridor, Plaza };
const char* crowd_scene_name(CrowdScene s);
// "corridor" or "plaza"; throws std::invalid_argument naming the allowed names.
CrowdScene crowd_scene_from_name(const std::string& name);

struct CrowdSpec {
  int walkers = 200;       // 1-5000
  double duration = 10;    // s walked, 0.5-600
  std::uint32_t seed = 1;  // the same seed, the same crowd
  CrowdScene scene = CrowdScene::Corridor;
  int threads = 0;         // for walking the trials; 0: one per core
};

struct CrowdWalker {
  Trial trial;
  double age = 0, speed = 0;
  int lane = 0;
  // The trial's points are moved to the scene by x0 + direction * (x - root0.x) (and so for z): in the corridor
  // every trial walks along +x from its own start; in the plaza the trial walks its lane already.
  double x0 = 0, z0 = 0, direction = 1;
  glm::dvec3 root0{0.0};
  glm::dvec3 place(const glm::dvec3& trial_point) const {
    return {x0 + direction * (trial_point.x - root0.x), trial_point.y, z0 + direction * (trial_point.z - root0.z)};
  }
};

struct Crowd {
  CrowdScene scene = CrowdScene::Corridor;
  std::vector<CrowdWalker> walkers;
  int lanes = 1;
  double half_width = 0;       // m: the walkway's half width across the lanes (z)
  // The floor that every walker stays on over the whole walk (x and z, m; the walkway's width at least).
  double floor_x0 = 0, floor_x1 = 0, floor_z0 = 0, floor_z1 = 0;
  double fountain_radius = 0;  // m, at the origin (the plaza; 0 in the corridor)
  double walk_seconds = 0;     // what walking the trials took
};

struct CrowdLimits {
  static constexpr int kWalkersMin = 1, kWalkersMax = 5000;
  static constexpr double kDurationMin = 0.5, kDurationMax = 600;
};

// Draws, places and walks everyone (about 2.5 ms a person, on every core). Throws std::invalid_argument for
// a spec outside its ranges, naming the option.
Crowd walk_crowd(const CrowdSpec& spec);

}  // namespace agewalk
