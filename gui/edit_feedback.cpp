#include "gui/edit_feedback.hpp"

#include "core/scene_check.hpp"

namespace porter::gui {

EditChecker::EditChecker(const porter::Scene& scene)
    : scene_(scene), world_(porter::makeCollisionWorld(scene)), system_(scene), space_(system_) {}

EditChecker::~EditChecker() = default;

EditFeedback EditChecker::check(const porter::SceneConfig& c) {
  EditFeedback f;
  const std::size_t n = scene_.characters.size();
  f.charactersColliding.assign(n, false);
  f.problems = porter::checkConfiguration(scene_, c, *world_);
  if (c.bases.size() != n) {
    f.reachable = false;
    return f;
  }
  // checkConfiguration left the groups at c; ask which ones touch something.
  porter::CollisionWorld& w = *world_;
  f.objectColliding = w.collidesWithEnvironment(porter::kSceneObjectGroup);
  for (std::size_t i = 0; i < n; ++i) {
    const porter::GroupId g = porter::sceneCharacterGroup(i);
    bool hit = w.collidesWithEnvironment(g);
    if (w.collides(g, porter::kSceneObjectGroup)) hit = f.objectColliding = true;
    for (std::size_t j = 0; j < n; ++j)
      if (j != i && w.collides(g, porter::sceneCharacterGroup(j))) hit = true;
    f.charactersColliding[i] = hit;
  }
  f.reachable = space_.satisfied(porter::toReducedVector(scene_, c));
  return f;
}

std::vector<porter::planner::WorldShell> EditChecker::shells(const porter::SceneConfig& c) const {
  return space_.shells(porter::toReducedVector(scene_, c));
}

}  // namespace porter::gui
