// porter bench [SCENES...] [--runs N] [--planner NAME]... [--json FILE]: the paper's timing tables, measured here.
#include <algorithm>
#include <chrono>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/commands.hpp"
#include "cli/options.hpp"
#include "core/error.hpp"
#include "core/paths.hpp"
#include "core/scene_json.hpp"
#include "animation/generate_animation.hpp"
#include "planner/path_planning.hpp"

namespace porter::cli {

namespace {

struct Stat {
  std::vector<double> v;
  void add(double x) { v.push_back(x); }
  double median() const {
    if (v.empty()) return 0;
    std::vector<double> s = v;
    std::sort(s.begin(), s.end());
    return s.size() % 2 ? s[s.size() / 2] : 0.5 * (s[s.size() / 2 - 1] + s[s.size() / 2]);
  }
  double min() const { return v.empty() ? 0 : *std::min_element(v.begin(), v.end()); }
  double max() const { return v.empty() ? 0 : *std::max_element(v.begin(), v.end()); }
  nlohmann::json json() const { return {{"median", median()}, {"min", min()}, {"max", max()}}; }
};

std::string ms(const Stat& s) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(1) << s.median() * 1e3 << " (" << s.min() * 1e3 << "–" << s.max() * 1e3 << ")";
  return o.str();
}

std::string num(const Stat& s) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(0) << s.median() << " (" << s.min() << "–" << s.max() << ")";
  return o.str();
}

std::string sceneFile(const std::string& s) {
  if (s.find('/') != std::string::npos || s.find(".json") != std::string::npos) return s;
  return dataDir() + "/scenes/" + s + ".json";
}

}  // namespace

int runBench(const std::vector<std::string>& args) {
  Options o(args, "porter bench [SCENES...] [--runs N] [--planner NAME]... [--json FILE]");
  const long runs = o.integer("--runs", 10);
  std::vector<std::string> planners = o.values("--planner");
  const std::string jsonOut = o.value("--json", "bench.json");
  std::vector<std::string> scenes = o.positionals();
  o.finish();
  if (runs < 1) throw Error("--runs must be at least 1");
  if (scenes.empty()) scenes = {"office", "factory", "columns", "living_room", "workout"};
  if (planners.empty()) planners = {"visprm"};

  nlohmann::json all = nlohmann::json::array();
  const std::vector<animation::Clip> library = animation::loadLibrary();
  std::cout << "| scene | planner | success | frames | learn ms | I. path ms | I. trajectory ms | II. locomotion ms | "
               "II. manipulation ms | nodes | collision checks | µs per check |\n"
               "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const std::string& name : scenes) {
    const Scene scene = loadScene(sceneFile(name));
    for (const std::string& pl : planners) {
      Stat learn, query, traj, nodes, checks, perCheck, loco, manip, frames;
      int ok = 0;
      for (long r = 0; r < runs; ++r) {
        planner::PathPlanningOptions po;
        po.planner = pl;
        po.seed = static_cast<std::uint64_t>(r + 1);
        planner::PathPlanning plan(scene, po);
        plan.learn();
        const bool found = plan.computePath();
        if (found) {
          plan.sample();
          animation::GenerateReport gr;
          animation::generateAnimation(plan.space().system(), plan.trajectory(), library, gr);
          loco.add(gr.locomotionSeconds);
          manip.add(gr.manipulationSeconds);
          frames.add(static_cast<double>(plan.trajectory().frames.size()));
        }
        ok += found;
        learn.add(plan.times().learn);
        query.add(plan.times().path);
        traj.add(plan.times().trajectory);
        nodes.add(plan.roadmap().numNodes());
        checks.add(static_cast<double>(plan.collisionChecks()));
        const double t = plan.times().learn + plan.times().path + plan.times().trajectory;
        perCheck.add(plan.collisionChecks() ? 1e6 * t / plan.collisionChecks() : 0);
      }
      std::cout << "| " << scene.name << " | " << pl << " | " << ok << "/" << runs << " | " << num(frames) << " | "
                << ms(learn) << " | " << ms(query) << " | " << ms(traj) << " | " << ms(loco) << " | " << ms(manip) << " | "
                << num(nodes) << " | " << num(checks) << " | "
                << std::fixed << std::setprecision(2) << perCheck.median() << " |\n";
      all.push_back({{"scene", scene.name}, {"planner", pl}, {"runs", runs}, {"success", ok},
                     {"frames", frames.json()}, {"learn_s", learn.json()}, {"query_s", query.json()},
                     {"trajectory_s", traj.json()}, {"locomotion_s", loco.json()}, {"manipulation_s", manip.json()},
                     {"nodes", nodes.json()}, {"collision_checks", checks.json()},
                     {"us_per_check", perCheck.json()}});
    }
  }
  std::ofstream(jsonOut) << all.dump(1) << "\n";
  std::cout << "\nmedian (min–max) over " << runs << " runs with seeds 1.." << runs << "; wrote " << jsonOut << "\n";
  return 0;
}

}  // namespace porter::cli
