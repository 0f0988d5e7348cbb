// Cost of the locomotion controller (paper §3.2.2): frames per second per character for a whole stage-I-like
// trajectory (speed ramps, turns), with and without the foot-sliding report, and one blended pose.
#include "animation/locomotion/locomotion_controller.hpp"
#include "core/character.hpp"
#include "core/paths.hpp"

#include <benchmark/benchmark.h>

#include <cmath>

using namespace porter;
using namespace porter::animation;

namespace {

constexpr double kFps = 30;
constexpr double kDuration = 120;  // s: 3,601 frames

const Character& mannequin() {
  static const Character c = loadBuiltinCharacter("mannequin");
  return c;
}

const LocomotionController& controller(bool sliding) {
  static const std::vector<Clip> clips = loadMotionLibrary(dataDir() + "/motions");
  LocomotionOptions with, without;
  without.measureSliding = false;
  static const LocomotionController a(mannequin(), clips, with), b(mannequin(), clips, without);
  return sliding ? a : b;
}

// A walk that speeds up, slows down and turns both ways, as a planned trajectory does.
const PlanarTrajectory& trajectory() {
  static const PlanarTrajectory t = [] {
    PlanarTrajectory p;
    p.frameTime = 1 / kFps;
    Vec3 x(0, 0, 0);
    const int n = int(kDuration * kFps) + 1;
    for (int k = 0; k < n; ++k) {
      p.poses.push_back(x);
      const double time = k / kFps;
      const double v = 0.9 + 0.5 * std::sin(0.21 * time), w = 0.6 * std::sin(0.37 * time);
      x += Vec3(v * std::cos(x.z()) / kFps, v * std::sin(x.z()) / kFps, w / kFps);
    }
    return p;
  }();
  return t;
}

void BM_Animate(benchmark::State& state) {
  const LocomotionController& ctl = controller(state.range(0) != 0);
  const PlanarTrajectory& t = trajectory();
  for (auto _ : state) benchmark::DoNotOptimize(ctl.animate(t).frames.data());
  state.counters["frames_per_second"] =
      benchmark::Counter(double(t.poses.size()), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_Animate)->Arg(0)->Arg(1)->ArgName("sliding_report")->Unit(benchmark::kMillisecond);

void BM_Pose(benchmark::State& state) {
  const LocomotionController& ctl = controller(false);
  FrameBlend b;
  b.count = 3;
  b.clip = {1, 9, 10, 0, 0, 0};
  b.weight = {0.2, 0.3, 0.5, 0, 0, 0};
  VecX q = mannequin().rest;
  double phase = 0;
  for (auto _ : state) {
    ctl.pose(b, phase, Vec3(1, 2, 0.3), q);
    phase += 0.0137;
    benchmark::DoNotOptimize(q.data());
  }
  state.counters["frames_per_second"] = benchmark::Counter(1, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_Pose);

}  // namespace

BENCHMARK_MAIN();
