// Benchmarks of the engine (not tests): poses per second for one walker, and crowd throughput.
#include "engine/walker.h"

#include "analysis/study.h"

#include <benchmark/benchmark.h>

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
