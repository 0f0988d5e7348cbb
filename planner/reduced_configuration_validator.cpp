#include "planner/reduced_configuration_validator.hpp"

#include "core/scene_check.hpp"

namespace porter::planner {

ReducedConfigurationValidator::ReducedConfigurationValidator(const Scene& scene, const ReducedSystem& sys,
                                                             const CooperativeSpace& coop, CollisionWorld& world,
                                                             ValidityObserver* observer)
    : scene_(scene), sys_(sys), coop_(coop), world_(world), observer_(observer) {}

bool ReducedConfigurationValidator::withinConstraints(const VecX& q) {
  if (!sys_.withinBounds(q) || !coop_.satisfied(q)) {  // cheap geometry before any collision query
    notify(observer_, ValidityEvent::ConstraintRejection);
    return false;
  }
  return true;
}

bool ReducedConfigurationValidator::collisionFree(const VecX& q) {
  notify(observer_, ValidityEvent::CollisionTest);
  bool free;
  {
    const ObservedWork timed(observer_, ValidityWork::Collision);
    CollisionWorld& w = world_;
    w.setPose(kSceneObjectGroup, sys_.objectPose(q));
    if (bodies_.empty()) {
      bodies_.push_back(kSceneObjectGroup);  // first: the body most likely to hit something in the air
      for (int c = 0; c < sys_.numCharacters(); ++c) bodies_.push_back(sceneCharacterGroup(c));
    }
    for (int c = 0; c < sys_.numCharacters(); ++c) w.setPose(sceneCharacterGroup(c), basePose(sys_.base(q, c)));
    // One query: the object and every locomotion bound against the environment (one walk of its BVH for the
    // group's common box), then among themselves.
    free = !w.anyCollision(bodies_, {}, true, true);
  }
  if (!free) notify(observer_, ValidityEvent::CollisionRejection);
  return free;
}

bool ReducedConfigurationValidator::passesFilter(const VecX& q) {
  if (!filter_) return true;
  ++filterChecks_;
  notify(observer_, ValidityEvent::FilterTest);
  bool ok;
  {
    const ObservedWork timed(observer_, ValidityWork::Filter);
    ok = filter_(q);
  }
  if (ok) return true;
  ++filterRejections_;
  notify(observer_, ValidityEvent::FilterRejection);
  return false;
}

std::string ReducedConfigurationValidator::whyInvalid(const VecX& q) {
  if (q.size() != sys_.dimension()) return "wrong number of coordinates";
  if (!sys_.withinBounds(q)) return "outside the bounds of the reduced system";
  const auto why = checkConfiguration(scene_, fromReducedVector(scene_, q), world_);
  if (!why.empty()) return why.front();
  if (!coop_.satisfied(q)) return "outside the reachable cooperative space (heading or link extension)";
  if (filter_ && !filter_(q)) return "refused by the configuration filter (a grasp out of its arm's reach)";
  return "";
}

}  // namespace porter::planner
