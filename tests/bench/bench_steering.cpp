// Cost of the stage-I steering methods (paper §5.1): one steer, and one steer plus sampling the path
// as a collision checker would.
#include "core/math.hpp"
#include "planner/steering/bezier_steering.hpp"
#include "planner/steering/reeds_shepp.hpp"

#include <benchmark/benchmark.h>

#include <vector>

using namespace porter;
using namespace porter::planner;

namespace {

constexpr int kQueries = 1024;
constexpr int kSamplesPerPath = 100;
constexpr double kRadius = 0.8;  // metres, a typical mobile base
constexpr double kHandle = 0.5;  // metres, the Bezier handle distance

struct Query {
  PlanarConfig a, b;
};

const std::vector<Query>& queries() {
  static const std::vector<Query> qs = [] {
    Rng rng(2006);
    std::vector<Query> out(kQueries);
    for (auto& q : out) {
      q.a = {rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-kPi, kPi)};
      q.b = {rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-kPi, kPi)};
    }
    return out;
  }();
  return qs;
}

template <class Path>
double sample(const Path& p) {
  double sum = 0;
  const double L = p.length();
  for (int k = 0; k <= kSamplesPerPath; ++k) sum += p.eval(L * k / kSamplesPerPath).x;
  return sum;
}

void BM_ReedsSheppDistance(benchmark::State& state) {
  const auto& qs = queries();
  size_t i = 0;
  for (auto _ : state) {
    const Query& q = qs[i++ % qs.size()];
    benchmark::DoNotOptimize(reedsSheppDistance(q.a, q.b, kRadius));
  }
}
BENCHMARK(BM_ReedsSheppDistance);

void BM_ReedsSheppSteer(benchmark::State& state) {
  const auto& qs = queries();
  size_t i = 0;
  for (auto _ : state) {
    const Query& q = qs[i++ % qs.size()];
    benchmark::DoNotOptimize(reedsShepp(q.a, q.b, kRadius));
  }
}
BENCHMARK(BM_ReedsSheppSteer);

void BM_ReedsSheppSteerEval(benchmark::State& state) {
  const auto& qs = queries();
  size_t i = 0;
  for (auto _ : state) {
    const Query& q = qs[i++ % qs.size()];
    benchmark::DoNotOptimize(sample(reedsShepp(q.a, q.b, kRadius)));
  }
}
BENCHMARK(BM_ReedsSheppSteerEval);

void BM_BezierSteer(benchmark::State& state) {
  const auto& qs = queries();
  size_t i = 0;
  for (auto _ : state) {
    const Query& q = qs[i++ % qs.size()];
    BezierPath p = bezierSteer(q.a, q.b, kHandle);
    benchmark::DoNotOptimize(p.maxCurvature());
  }
}
BENCHMARK(BM_BezierSteer);

void BM_BezierSteerEval(benchmark::State& state) {
  const auto& qs = queries();
  size_t i = 0;
  for (auto _ : state) {
    const Query& q = qs[i++ % qs.size()];
    benchmark::DoNotOptimize(sample(bezierSteer(q.a, q.b, kHandle)));
  }
}
BENCHMARK(BM_BezierSteerEval);

}  // namespace

BENCHMARK_MAIN();
