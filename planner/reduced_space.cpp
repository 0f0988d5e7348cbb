#include "planner/reduced_space.hpp"

#include <cmath>

#include "core/scene_check.hpp"

namespace porter::planner {

ReducedSpace::ReducedSpace(const Scene& scene)
    : scene_(scene), sys_(scene), coop_(sys_), world_(makeCollisionWorld(scene)) {}

VecX ReducedSpace::sample(Rng& rng) {
  VecX q;
  if (!guide_.empty() && rng.uniform() < magic::kGuideShare) {
    const VecX& c = guide_[rng.uniformInt(0, static_cast<int>(guide_.size()) - 1)];
    if (coop_.sampleNear(rng, c, magic::kGuideSpread, magic::kGuideYawSpread, q)) return q;
  }
  if (coop_.sample(rng, q)) return q;
  // The guided sampler failed (a very constrained system): hand back a uniform configuration; it will be
  // rejected by isValid and counted as a failed sample.
  q = VecX::Zero(dimension());
  for (int i = 0; i < dimension(); ++i) {
    const double lo = std::isfinite(sys_.lower()[i]) ? sys_.lower()[i] : -kPi;
    const double hi = std::isfinite(sys_.upper()[i]) ? sys_.upper()[i] : kPi;
    q[i] = rng.uniform(lo, hi);
  }
  return q;
}

bool ReducedSpace::collisionFree(const VecX& q) {
  CollisionWorld& w = *world_;
  w.setPose(kSceneObjectGroup, sys_.objectPose(q));
  std::vector<GroupId> bounds;
  for (int c = 0; c < sys_.numCharacters(); ++c) {
    w.setPose(sceneCharacterGroup(c), basePose(sys_.base(q, c)));
    bounds.push_back(sceneCharacterGroup(c));
  }
  // The object first: it is the body most likely to hit something in the air.
  if (w.collidesWithEnvironment(kSceneObjectGroup)) return false;
  for (GroupId b : bounds)
    if (w.collidesWithEnvironment(b)) return false;
  if (!bounds.empty() && w.anyCollision(bounds, {kSceneObjectGroup}, true)) return false;
  return true;
}

bool ReducedSpace::passesFilter(const VecX& q) {
  if (!filter_) return true;
  ++filterChecks_;
  if (filter_(q)) return true;
  ++filterRejections_;
  return false;
}

bool ReducedSpace::isValid(const VecX& q) {
  if (!sys_.withinBounds(q)) return false;
  if (!coop_.satisfied(q)) return false;  // cheap geometry before any collision query
  if (!passesFilter(q)) return false;
  return collisionFree(q);
}

std::string ReducedSpace::whyInvalid(const VecX& q) {
  if (q.size() != dimension()) return "wrong number of coordinates";
  if (!sys_.withinBounds(q)) return "outside the bounds of the reduced system";
  const auto why = checkConfiguration(scene_, fromReducedVector(scene_, q), *world_);
  if (!why.empty()) return why.front();
  if (!coop_.satisfied(q)) return "outside the reachable cooperative space (heading or link extension)";
  if (filter_ && !filter_(q)) return "refused by the configuration filter (a grasp out of its arm's reach)";
  return "";
}

const CompositePath& ReducedSpace::cached(const VecX& a, const VecX& b) const {
  if (!cache_ || cache_->start() != a || cache_->end() != b) cache_.emplace(sys_, a, b);
  return *cache_;
}

double ReducedSpace::pathLength(const VecX& a, const VecX& b) const { return cached(a, b).length(); }

VecX ReducedSpace::interpolate(const VecX& a, const VecX& b, double t) const { return cached(a, b).eval(t); }

int ReducedSpace::resolutionSteps(double length, double step) const {
  if (!(step > 0)) step = scene_.parameters.collisionStep > 0 ? scene_.parameters.collisionStep : 0.02;
  return std::max(1, static_cast<int>(std::ceil(length / step)));
}

bool ReducedSpace::checkMotion(const VecX& a, const VecX& b) { return checkMotionAt(a, b, 0); }

bool ReducedSpace::checkMotionAt(const VecX& a, const VecX& b, double step) {
  if (!sys_.forwardFeasible(a, b)) return false;
  const CompositePath path(sys_, a, b);
  if (path.tooSharpForMannequins()) return false;
  const int n = resolutionSteps(path.length(), step);
  // Check the interior points coarse to fine (bisection order): a blocked path is found after few checks.
  for (int stride = 1 << static_cast<int>(std::ceil(std::log2(std::max(2, n)))); stride >= 1; stride /= 2)
    for (int i = stride; i < n; i += stride) {
      if ((i / stride) % 2 == 0 && stride * 2 <= n) continue;  // already checked at a coarser level
      const VecX q = path.eval(static_cast<double>(i) / n);
      if (!sys_.withinBounds(q) || !coop_.satisfied(q) || !passesFilter(q) || !collisionFree(q)) return false;
    }
  return true;
}

}  // namespace porter::planner
