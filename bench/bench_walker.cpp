// Benchmarks of the engine (not tests): poses per second for one walker, and crowd throughput.
#include "engine/age_model.h"
#include "engine/walk_cycle.h"
#include "engine/walker.h"

#include "analysis/study.h"
#include "bench/naive_reference.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <thread>
#include <vector>

using namespace agewalk;

namespace {

const Pattern& classic() {
  static const Pattern p = Pattern::builtin("classic");
  return p;
}

Profile hip_scaled(double s) {
  ProfileKey k;
  k.values.scale[index(Dof::HipFlexion)] = s;
  Profile p;
  p.set_keys({k});
  return p;
}

// One walker stepped at 60 Hz at a constant speed: every iteration is one full pose (all DOFs, forward
// kinematics of all joints, foot locks, contacts, COM).
void BM_WalkerPose(benchmark::State& state) {
  Walker w(Body::from_height(1.75), classic(), hip_scaled(0.85));
  w.step(0.0, 1.2);
  for (auto _ : state) {
    w.step(1.0 / 60.0, 1.2);
    benchmark::DoNotOptimize(w.pose().com);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_WalkerPose);

// The naive reference (bench/naive_reference.h, -O2): 30 Catmull-Rom splines, glm forward kinematics of 22
// joints and a centre of mass, per pose, on one core.
void BM_NaiveReference(benchmark::State& state) {
  bench::NaiveWalker w;
  double t = 0;
  for (auto _ : state) {
    t += 1.0 / 60.0;
    w.pose(std::fmod(t, 1.0), t, 1.2);
    benchmark::DoNotOptimize(w.com());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_NaiveReference);

// The same with a speed that changes every frame, so the control loop and the pattern are re-solved
// each frame.
void BM_WalkerPoseChangingSpeed(benchmark::State& state) {
  Walker w(Body::from_height(1.75), classic(), hip_scaled(0.85));
  w.step(0.0, 1.0);
  double t = 0;
  for (auto _ : state) {
    t += 1.0 / 60.0;
    w.step(1.0 / 60.0, 1.0 + 0.4 * std::sin(0.2 * t));
    benchmark::DoNotOptimize(w.pose().com);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_WalkerPoseChangingSpeed);

// A crowd of N walkers of different heights, speeds and personifications, stepped one 60 Hz frame per
// iteration on two threads (the machine's two cores). items/s divided by 60 = walkers per frame.
void BM_Crowd(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::vector<std::unique_ptr<Walker>> crowd;
  std::vector<double> speed;
  for (int i = 0; i < n; ++i) {
    const double h = 1.50 + 0.40 * ((i * 37) % 100) / 100.0;
    const double v = 0.5 + 1.1 * ((i * 53) % 100) / 100.0;
    const double hip = 0.7 + 0.3 * ((i * 71) % 100) / 100.0;
    crowd.push_back(std::make_unique<Walker>(Body::from_height(h), classic(), hip_scaled(hip),
                                             WalkerOptions{static_cast<std::uint32_t>(i + 1)}));
    crowd.back()->step(0.0, v);
    speed.push_back(v);
  }
  auto run = [&](int begin, int end) {
    for (int i = begin; i < end; ++i) crowd[static_cast<std::size_t>(i)]->step(1.0 / 60.0, speed[static_cast<std::size_t>(i)]);
  };
  for (auto _ : state) {
    std::thread other(run, 0, n / 2);
    run(n / 2, n);
    other.join();
  }
  state.SetItemsProcessed(state.iterations() * n);
  state.counters["walkers_per_60Hz_frame"] =
      benchmark::Counter(static_cast<double>(n) / 60.0, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_Crowd)->Arg(1000)->Arg(10000)->UseRealTime()->Unit(benchmark::kMillisecond);

// Baked cycles for the batch benchmarks: `count` gaits of the normative pattern (ages 20-90, heights
// 1.50-1.90 m, each at its age's usual speed), baked once per run.
const std::vector<WalkCycle>& cycles(std::size_t count) {
  static std::vector<WalkCycle> baked;
  const Pattern& normative = [] () -> const Pattern& { static const Pattern p = Pattern::builtin("normative"); return p; }();
  while (baked.size() < count) {
    const std::size_t i = baked.size();
    const double age = 20 + 70.0 * static_cast<double>((i * 37) % 64) / 63.0;
    const double h = 1.50 + 0.40 * static_cast<double>((i * 53) % 64) / 63.0;
    const double v = 1.45 - 0.006 * (age - 20);
    baked.push_back(WalkCycle::bake(Body::from_height(h), normative, AgeModel::builtin().profile_for(age), v));
  }
  return baked;
}

// The batch path (engine/walk_cycle.h): N walkers on 16 baked cycles, each iteration one 60 Hz frame of all
// of them (clock and full pose: 18 joints, 9 sites, the COM and the sagittal leg angles) on one core.
// items/s = poses per second per core.
void BM_WalkerPoseBatch(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const std::vector<WalkCycle>& c = cycles(16);
  CrowdBatch batch;
  for (std::size_t i = 0; i < n; ++i)
    batch.add(c[i % c.size()], static_cast<double>((i * 7919) % 1000) / 1000.0, 0.0, 1.2 * static_cast<double>(i % 40));
  std::vector<float> out(n * WalkCycle::kFloats);
  for (auto _ : state) {
    batch.step(1.0 / 60.0);
    batch.pose(0, n, out.data());
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(n));
}
BENCHMARK(BM_WalkerPoseBatch)->Arg(1000)->Arg(50000);

// A crowd on the batch path: N walkers on 64 baked gaits, one 60 Hz frame per iteration on the two cores.
void BM_CrowdBatch(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const std::vector<WalkCycle>& c = cycles(64);
  CrowdBatch batch;
  for (std::size_t i = 0; i < n; ++i)
    batch.add(c[(i * 13) % c.size()], static_cast<double>((i * 7919) % 1000) / 1000.0, 0.0, 1.2 * static_cast<double>(i % 40));
  std::vector<float> out(n * WalkCycle::kFloats);
  auto run = [&](std::size_t begin, std::size_t end) { batch.pose(begin, end, out.data() + begin * WalkCycle::kFloats); };
  for (auto _ : state) {
    batch.step(1.0 / 60.0);
    std::thread other(run, 0, n / 2);
    run(n / 2, n);
    other.join();
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(n));
  state.counters["walkers_per_60Hz_frame"] =
      benchmark::Counter(static_cast<double>(n) / 60.0, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_CrowdBatch)->Arg(50000)->Arg(200000)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace

// As the app and the CLI run (analysis/study.h): trial-sized buffers stay in the heap.
int main(int argc, char** argv) {
  agewalk::reuse_large_allocations();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
