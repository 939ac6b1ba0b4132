#include "analysis/crowd.h"

#include "analysis/population.h"
#include "engine/json_reader.h"
#include "engine/path.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <random>
#include <stdexcept>
#include <thread>

namespace agewalk {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kCorridorLane = 0.8;  // m between lanes
constexpr double kPlazaLane = 1.0;
// The plaza's fountain, and how its lanes bend round it: at the middle, a lane z from the plaza's axis
// (|z| < kBendReach) passes kFountainRadius + kClearance + |z| (kBendReach - kFountainRadius - kClearance) /
// kBendReach from the fountain's centre, its offset falling off as cos^2 over kBendHalfLength on either side.
// Two lanes on one side keep their order everywhere (the nearer one is pushed more, never past the other),
// and the closest lanes pass 0.68 m apart at the middle.
constexpr double kFountainRadius = 2.0;
constexpr double kClearance = 0.8;
constexpr double kBendReach = kFountainRadius + kClearance + 6.0;
constexpr double kBendHalfLength = 7.0;
constexpr double kPointSpacing = 0.5;

int lane_count(std::size_t walkers) { return static_cast<int>(std::clamp<std::size_t>(walkers / 6, 1, 40)); }

// A plaza lane at z, walked along +x (direction 1) or -x: its points from one end of the bend to the other.
WalkPath plaza_lane(double z, double direction) {
  const double side = z >= 0 ? 1.0 : -1.0;
  const double inner = kFountainRadius + kClearance;
  const double push = std::max(0.0, inner * (1.0 - std::abs(z) / kBendReach));
  std::vector<glm::dvec2> points;
  const double end = kBendHalfLength + 1.0;
  const int n = static_cast<int>(std::lround(2 * end / kPointSpacing));
  for (int i = 0; i <= n; ++i) {
    const double x = -end + i * kPointSpacing;
    const double c = std::abs(x) < kBendHalfLength ? std::cos(0.5 * kPi * x / kBendHalfLength) : 0.0;
    points.push_back({direction * x, side * (std::abs(z) + push * c * c)});
  }
  return WalkPath::through(points, PathLimits::kTurnRadiusDefault);
}

}  // namespace

const char* crowd_scene_name(CrowdScene s) { return s == CrowdScene::Plaza ? "plaza" : "corridor"; }

CrowdScene crowd_scene_from_name(const std::string& name) {
  if (name == "corridor") return CrowdScene::Corridor;
  if (name == "plaza") return CrowdScene::Plaza;
  throw std::invalid_argument("--scene must be corridor or plaza, got '" + name + "'");
}

Crowd walk_crowd(const CrowdSpec& spec) {
  if (spec.walkers < CrowdLimits::kWalkersMin || spec.walkers > CrowdLimits::kWalkersMax)
    throw std::invalid_argument("--crowd must be in [1, 5000] walkers, got " + std::to_string(spec.walkers));
  if (!(spec.duration >= CrowdLimits::kDurationMin && spec.duration <= CrowdLimits::kDurationMax))
    throw std::invalid_argument("a crowd walks 0.5-600 s (--duration), got " + format_number(spec.duration));
  const auto start = std::chrono::steady_clock::now();
  const Population pop = Population::builtin("fukuchi-2018");
  const SpeedLaw law = SpeedLaw::builtin("bohannon-andrews-2011");
  const Pattern pattern = Pattern::builtin("normative");
  const bool plaza = spec.scene == CrowdScene::Plaza;

  Crowd crowd;
  crowd.scene = spec.scene;
  crowd.lanes = lane_count(static_cast<std::size_t>(spec.walkers));
  const double lane_width = plaza ? kPlazaLane : kCorridorLane;
  crowd.half_width = 0.5 * lane_width * crowd.lanes + 1.5;
  if (plaza) {
    crowd.fountain_radius = kFountainRadius;
    crowd.half_width = std::max(crowd.half_width, kBendReach);
  }

  // Everyone drawn first (each with its own seed), so that the lanes can be ordered by speed.
  std::vector<Subject> subjects(static_cast<std::size_t>(spec.walkers));
  std::vector<std::uint32_t> seeds(subjects.size());
  crowd.walkers.resize(subjects.size());
  for (std::size_t i = 0; i < subjects.size(); ++i) {
    seeds[i] = spec.seed * 2654435761u + static_cast<std::uint32_t>(i);
    std::mt19937 rng(seeds[i]);
    Subject& sub = subjects[i];
    sub.label = "walker " + std::to_string(i + 1);
    while (!draw_person(pop, law, pattern, 20, 90, i % 2 ? Sex::Male : Sex::Female, rng, sub)) {
    }
    crowd.walkers[i].age = sub.age;
    crowd.walkers[i].speed = sub.speed.value;
  }

  // The lanes, both ways in turn; in each the fastest walks in front, 3-4.5 m apart, so no one catches up.
  // Each lane's queue is placed so that its middle passes the scene's middle half-way through the walk (a
  // lone walker crosses the middle at mid-time), give or take a couple of metres from lane to lane.
  std::vector<double> path_start(subjects.size(), 0.0);
  std::mt19937 rng(spec.seed);
  std::uniform_real_distribution<double> gap(3.0, 4.5), jitter(-2.0, 2.0);
  for (int l = 0; l < crowd.lanes; ++l) {
    std::vector<std::size_t> lane;
    for (std::size_t i = static_cast<std::size_t>(l); i < subjects.size(); i += static_cast<std::size_t>(crowd.lanes))
      lane.push_back(i);
    std::sort(lane.begin(), lane.end(), [&](std::size_t a, std::size_t b) { return crowd.walkers[a].speed > crowd.walkers[b].speed; });
    const double direction = l % 2 == 0 ? 1.0 : -1.0;
    const double z = (static_cast<double>(l) - 0.5 * static_cast<double>(crowd.lanes - 1)) * lane_width;
    const WalkPath path = plaza ? plaza_lane(z, direction) : WalkPath();
    std::vector<double> gaps(lane.size());
    double queue = 0, speed = 0;
    for (std::size_t k = 0; k < lane.size(); ++k) {
      gaps[k] = gap(rng);
      if (k + 1 < lane.size()) queue += gaps[k];
      speed += crowd.walkers[lane[k]].speed / static_cast<double>(lane.size());
    }
    double behind = 0.5 * queue - 0.5 * speed * spec.duration + jitter(rng);  // the front walker's, ahead of the middle
    for (std::size_t k = 0; k < lane.size(); ++k) {
      const std::size_t i = lane[k];
      CrowdWalker& w = crowd.walkers[i];
      w.lane = l;
      if (plaza) {
        subjects[i].path = path;
        path_start[i] = behind + kBendHalfLength + 1.0;  // the lane's first point is that far before the middle
      } else {
        w.direction = direction;
        w.x0 = direction * behind;
        w.z0 = z;
      }
      behind -= gaps[k];
    }
  }

  // Walked on every core.
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t i = next++; i < subjects.size(); i = next++) {
      RecordOptions ro;
      ro.duration = spec.duration + 0.1;
      ro.rate = 60;
      ro.seed = seeds[i];
      ro.path_start = path_start[i];
      CrowdWalker& w = crowd.walkers[i];
      w.trial = record_trial(resolve(subjects[i], law), pattern, ro);
      if (!plaza) w.root0 = w.trial.joints.front()[index(Joint::HumanoidRoot)];
    }
  };
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const unsigned n = std::min<unsigned>(spec.threads > 0 ? static_cast<unsigned>(spec.threads) : cores,
                                        static_cast<unsigned>(subjects.size()));
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < n; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  // The floor under everyone, all the way.
  crowd.floor_x0 = crowd.floor_z0 = 1e300;
  crowd.floor_x1 = crowd.floor_z1 = -1e300;
  for (const CrowdWalker& w : crowd.walkers)
    for (const auto& frame : w.trial.joints) {
      const glm::dvec3 r = w.place(frame[index(Joint::HumanoidRoot)]);
      crowd.floor_x0 = std::min(crowd.floor_x0, r.x), crowd.floor_x1 = std::max(crowd.floor_x1, r.x);
      crowd.floor_z0 = std::min(crowd.floor_z0, r.z), crowd.floor_z1 = std::max(crowd.floor_z1, r.z);
    }
  constexpr double kMargin = 3.0;  // m beyond the furthest root: a stride and the body's breadth
  const double least = plaza ? std::max(20.0, crowd.half_width + 4) : 40.0;  // m either way of the middle
  crowd.floor_x0 = std::min(crowd.floor_x0 - kMargin, -least);
  crowd.floor_x1 = std::max(crowd.floor_x1 + kMargin, least);
  crowd.floor_z0 = std::min(crowd.floor_z0 - kMargin, -crowd.half_width);
  crowd.floor_z1 = std::max(crowd.floor_z1 + kMargin, crowd.half_width);
  crowd.walk_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return crowd;
}

}  // namespace agewalk
