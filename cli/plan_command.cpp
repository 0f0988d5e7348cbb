// porter plan SCENE [--stage plan] [--seed N] [--planner NAME] [--roadmap FILE] [--out DIR] [--fps F]
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/options.hpp"
#include "core/error.hpp"
#include "core/scene_json.hpp"
#include "animation/export/bvh_export.hpp"
#include "animation/export/gltf_export.hpp"
#include "animation/generate_animation.hpp"
#include "planner/path_planning.hpp"

namespace porter::cli {

namespace {

nlohmann::json vec(const VecX& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

void writeJson(const std::string& path, const nlohmann::json& j) {
  std::ofstream out(path);
  if (!out) throw Error(path, "", "cannot write the file");
  out << j.dump(1) << "\n";
}

}  // namespace

int runPlan(const std::vector<std::string>& args) {
  Options o(args, "porter plan SCENE [--stage plan|animate] [--seed N] [--planner NAME] [--roadmap FILE] [--out DIR] [--fps F] [--motions DIR]");
  const std::string file = o.positional("SCENE");
  const std::string stage = o.value("--stage", "plan");
  const std::string out = o.value("--out", "porter-out");
  planner::PathPlanningOptions po;
  po.planner = o.value("--planner", "");
  po.seed = static_cast<std::uint64_t>(o.integer("--seed", 0));
  po.roadmapFile = o.value("--roadmap", "");
  const double fps = o.number("--fps", 0);
  const std::string motions = o.value("--motions", "");
  o.finish();
  if (stage != "plan" && stage != "animate")
    throw Error("--stage " + stage + " is not available yet (known: plan, animate)");

  const Scene scene = loadScene(file);
  planner::PathPlanning plan(scene, po);
  plan.learn();
  const bool ok = plan.computePath();
  if (ok) plan.sample(fps);

  std::filesystem::create_directories(out);
  const planner::Roadmap& rm = plan.roadmap();
  nlohmann::json report;
  report["scene"] = scene.name;
  report["success"] = ok;
  if (!ok) report["reason"] = plan.reason();
  report["seed"] = plan.seed();
  report["planner"] = plan.plannerName();
  report["frames"] = ok ? plan.trajectory().frames.size() : 0;
  report["fps"] = ok ? plan.trajectory().fps : (fps > 0 ? fps : scene.parameters.fps);
  report["duration_s"] = ok ? plan.trajectory().duration : 0.0;
  report["collision_checks"] = plan.collisionChecks();
  report["roadmap"] = {{"nodes", rm.count(planner::NodeKind::Guard) + rm.count(planner::NodeKind::Connector) +
                                    rm.count(planner::NodeKind::Guide)},
                       {"guards", rm.count(planner::NodeKind::Guard)},
                       {"connectors", rm.count(planner::NodeKind::Connector)},
                       {"guide_nodes", rm.count(planner::NodeKind::Guide)},
                       {"edges", rm.numEdges()},
                       {"loaded", plan.roadmapLoaded()}};
  report["stages"] = {{"learn", {{"seconds", plan.times().learn}}},
                      {"path", {{"seconds", plan.times().path}}},
                      {"trajectory", {{"seconds", plan.times().trajectory}}}};
  report["reduced_dofs"] = plan.space().dimension();
  std::vector<std::string> exported;
  if (ok && stage == "animate") {
    // Stage II: GENERATEANIMATION, then the exports.
    const std::vector<animation::Clip> library = animation::loadLibrary(motions);
    animation::GenerateReport gr;
    const animation::Animation anim = animation::generateAnimation(plan.space().system(), plan.trajectory(), library, gr);
    report["stages"]["locomotion"] = {{"seconds", gr.locomotionSeconds}};
    report["stages"]["manipulation"] = {{"seconds", gr.manipulationSeconds}};
    report["closure_error_max_m"] = gr.closureErrorMax;
    report["closure_angle_max_rad"] = gr.closureAngleMax;
    report["ik_failures"] = gr.ikFailures;
    report["foot_sliding_m_per_step"] = gr.footSlidingPerStep;
    report["outside_motion_hull_fraction"] = gr.outsideHullFraction;
    animation::exportGltf(scene, anim, out + "/animation.glb");
    exported.push_back(out + "/animation.glb");
    for (const std::string& f : animation::exportBvh(scene, anim, out)) exported.push_back(f);
    report["exports"] = exported;
  }
  writeJson(out + "/report.json", report);
  if (ok) {
    nlohmann::json path;
    path["scene"] = scene.name;
    path["layout"] = scene.object.keepHorizontal ? "object x y z yaw, then x y theta per character"
                                                 : "object x y z roll pitch yaw, then x y theta per character";
    path["characters"] = nlohmann::json::array();
    for (const auto& c : scene.characters) path["characters"].push_back(c.name);
    path["fps"] = plan.trajectory().fps;
    auto& frames = path["frames"] = nlohmann::json::array();
    for (std::size_t k = 0; k < plan.trajectory().frames.size(); ++k)
      frames.push_back({{"t", plan.trajectory().times[k]}, {"q", vec(plan.trajectory().frames[k])}});
    path["waypoints"] = nlohmann::json::array();
    for (const VecX& w : plan.path().waypoints) path["waypoints"].push_back(vec(w));
    writeJson(out + "/path.json", path);
  }
  if (!ok) {
    std::cerr << "porter plan: no path for " << scene.name << ": " << plan.reason() << "\n";
    return 4;
  }
  std::cout << scene.name << ": path found, " << plan.trajectory().frames.size() << " frames ("
            << plan.trajectory().duration << " s), roadmap " << rm.numNodes() << " nodes, "
            << plan.collisionChecks() << " collision checks; wrote " << out << "/report.json and path.json";
  for (const std::string& f : exported) std::cout << ", " << f;
  std::cout << "\n";
  return 0;
}

}  // namespace porter::cli
