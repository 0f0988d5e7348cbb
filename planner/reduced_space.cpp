#include "planner/reduced_space.hpp"

#include "core/scene_check.hpp"

namespace porter::planner {

ReducedSpace::ReducedSpace(const Scene& scene)
    : scene_(scene),
      sys_(scene),
      coop_(sys_),
      world_(makeCollisionWorld(scene)),
      sampler_(sys_, coop_),
      steering_(sys_),
      cachedSteering_(steering_),
      generation_(world_.get()),
      configurations_(scene_, sys_, coop_, *world_, &profiler_),
      cachedConfigurations_(configurations_, generation_, &profiler_),
      motions_(sys_, coop_, cachedConfigurations_, &profiler_),
      cachedMotions_(motions_, generation_, &profiler_) {}

bool ReducedSpace::isValid(const VecX& q) {
  profiler_.event(ValidityEvent::Configuration);
  return cachedConfigurations_.isValid(q);
}

LocalPathPtr ReducedSpace::steer(const VecX& a, const VecX& b) const {
  const ObservedWork timed(&profiler_, ValidityWork::Steer);
  return cachedSteering_.steer(a, b);
}

bool ReducedSpace::checkMotionAt(const LocalPath& path, double step) {
  profiler_.event(ValidityEvent::Motion);
  const bool ok = cachedMotions_.checkMotion(path, step);
  if (!ok) profiler_.event(ValidityEvent::MotionRejection);
  return ok;
}

void ReducedSpace::setFilter(ConfigurationFilter filter) {
  configurations_.setFilter(std::move(filter));
  generation_.forget();
}

void ReducedSpace::setFilterStep(double metres) {
  motions_.setFilterStep(metres);
  generation_.forget();
}

}  // namespace porter::planner
