// A plugin whose initialisation fails after registering a planner and a steering method: the loader must report
// the failure and keep none of its registrations.
#include <stdexcept>

#include "plugins/host/plugin_api.hpp"

namespace {

void init(porter::plugins::PluginHost& host) {
  host.registerPlanner("failing:Never", [](porter::planner::Space& s, std::uint64_t seed,
                                           const porter::planner::PlannerOptions& o) {
    return porter::planner::makePlanner("rrtconnect", s, seed, o);
  });
  porter::planner::SteeringMethod m;
  m.make = [](const porter::planner::SteeringContext&) -> std::unique_ptr<porter::planner::PlanarSteering> {
    return nullptr;
  };
  host.registerSteeringMethod("failing:steer", std::move(m));
  throw std::runtime_error("the test plugin refuses to start");
}

}  // namespace

PORTER_PLUGIN("failing", init)
