#pragma once
// Live feedback while a scene is edited: which bodies of the reduced model collide (the object, each
// character's locomotion bound), whether the configuration lies in the reachable cooperative space (§4.3) and
// every reason it is invalid (core/scene_check), and the reachable shells (§3.1.3) to draw.
#include <memory>
#include <string>
#include <vector>

#include "core/collision_world.hpp"
#include "core/scene.hpp"
#include "planner/cooperative_space.hpp"
#include "planner/reduced_system.hpp"

namespace porter::gui {

struct EditFeedback {
  bool objectColliding = false;
  std::vector<bool> charactersColliding;  ///< per character
  bool reachable = true;                  ///< inside the reachable cooperative space
  std::vector<std::string> problems;      ///< empty: a valid configuration
};

class EditChecker {
public:
  /// `scene` with its assets loaded. Keeps a reference; rebuild after the environment or the start changes
  /// (the cooperative space keeps each character's placement relative to the object at the start).
  explicit EditChecker(const porter::Scene& scene);
  ~EditChecker();

  EditFeedback check(const porter::SceneConfig& c);
  std::vector<porter::planner::WorldShell> shells(const porter::SceneConfig& c) const;
  const porter::planner::ReducedSystem& system() const { return system_; }

private:
  const porter::Scene& scene_;
  std::unique_ptr<porter::CollisionWorld> world_;
  porter::planner::ReducedSystem system_;
  porter::planner::CooperativeSpace space_;
};

}  // namespace porter::gui
