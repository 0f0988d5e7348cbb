// Stage I on the shipped scenes, every planner side by side in one run: learn and query time, roadmap nodes,
// collision checks and guide expansions, per planner and scene (the speed targets are for learn + query
// of the default planner, visprm).
//
//   bench_planners                                  every planner on every scene
//   bench_planners --benchmark_filter=visprm/office one pair
//
// Counters: learn_ms and query_ms (per run), nodes (roadmap nodes after the query), checks_learn and checks_query
// (collision queries), us_per_check (wall time of learn + query over all checks), guide_expansions, success,
// and where the time went (ReducedSpace's profile): collision_ms and us_per_config (collision queries per
// configuration tested), steer_ms (building and evaluating composite local paths), cache_hits (configurations
// and local paths answered without a query), rest_ms (sampling, neighbours, graph search: everything else).
#include <benchmark/benchmark.h>

#include <chrono>
#include <map>
#include <memory>

#include "core/paths.hpp"
#include "core/scene_json.hpp"
#include "planner/path_planning.hpp"

using namespace porter;
using namespace porter::planner;

namespace {

const Scene& scene(const std::string& name) {
  static std::map<std::string, std::unique_ptr<Scene>> cache;
  auto& s = cache[name];
  if (!s) s = std::make_unique<Scene>(loadScene(dataDir() + "/scenes/" + name + ".json"));
  return *s;
}

void plan(benchmark::State& state, const std::string& sceneName, const std::string& planner) {
  const Scene& s = scene(sceneName);
  double learn = 0, query = 0, nodes = 0, checksLearn = 0, checksQuery = 0, expansions = 0, ok = 0;
  double collision = 0, configs = 0, steer = 0, hits = 0;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    PathPlanningOptions o;
    o.planner = planner;
    o.seed = seed++;
    PathPlanning p(s, o);
    p.learn();
    const std::uint64_t c = p.collisionChecks();
    ok += p.computePath();
    learn += p.times().learn;
    query += p.times().path;
    nodes += p.roadmap().numNodes();
    checksLearn += static_cast<double>(c);
    checksQuery += static_cast<double>(p.collisionChecks() - c);
    expansions += p.guide().expansions;
    const ValidityProfile& vp = p.space().profile();
    collision += vp.collisionSeconds;
    configs += static_cast<double>(vp.collisionTests);
    steer += vp.steerSeconds;
    hits += static_cast<double>(vp.pointCacheHits + vp.motionCacheHits);
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["learn_ms"] = 1e3 * learn / n;
  state.counters["query_ms"] = 1e3 * query / n;
  state.counters["nodes"] = nodes / n;
  state.counters["checks_learn"] = checksLearn / n;
  state.counters["checks_query"] = checksQuery / n;
  state.counters["us_per_check"] = checksLearn + checksQuery > 0 ? 1e6 * (learn + query) / (checksLearn + checksQuery) : 0;
  state.counters["guide_expansions"] = expansions / n;
  state.counters["success"] = ok / n;
  state.counters["collision_ms"] = 1e3 * collision / n;
  state.counters["us_per_config"] = configs > 0 ? 1e6 * collision / configs : 0;
  state.counters["steer_ms"] = 1e3 * steer / n;
  state.counters["cache_hits"] = hits / n;
  state.counters["rest_ms"] = 1e3 * (learn + query - collision - steer) / n;
}

}  // namespace

int main(int argc, char** argv) {
  for (const std::string planner : {"visprm", "prm", "rrtconnect"})
    for (const std::string sceneName : {"office", "workout", "columns", "living_room", "factory"})
      benchmark::RegisterBenchmark((planner + "/" + sceneName).c_str(),
                                   [=](benchmark::State& st) { plan(st, sceneName, planner); })
          ->Unit(benchmark::kMillisecond)
          ->Iterations(sceneName == "factory" ? 1 : 3);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
