#include "planner/reduced_space.hpp"

#include <chrono>
#include <cmath>
#include <cstring>

#include "core/scene_check.hpp"

namespace porter::planner {

namespace {

/// Adds the wall time of its scope to a profile field: one call in magic::kTimedSample of each place is timed and
/// counts for them all. Reading the clock costs about as much as a small query on a virtual machine (timing
/// every call made stage I 10 % slower on the office).
class Timed {
public:
  Timed(double& sum, std::uint32_t& ticket) : sum_(sum), on_(++ticket % magic::kTimedSample == 0) {
    if (on_) t0_ = std::chrono::steady_clock::now();
  }
  ~Timed() {
    if (on_) sum_ += magic::kTimedSample * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  }
  Timed(const Timed&) = delete;
  Timed& operator=(const Timed&) = delete;

private:
  double& sum_;
  bool on_;
  std::chrono::steady_clock::time_point t0_;
};

/// A hash of the bits of the coordinates, a word at a time, folded with a seed (exact keys: equal bits, equal
/// configuration).
std::uint64_t hashBits(const VecX& q, std::uint64_t h = 1469598103934665603ull) {
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    std::uint64_t w;
    std::memcpy(&w, q.data() + i, sizeof w);
    h = (h ^ w) * 0x9E3779B97F4A7C15ull;
    h ^= h >> 32;
  }
  return h;
}

bool sameBits(const VecX& a, const VecX& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), static_cast<std::size_t>(a.size()) * sizeof(double)) == 0;
}

}  // namespace

ReducedSpace::ReducedSpace(const Scene& scene)
    : scene_(scene), sys_(scene), coop_(sys_), world_(makeCollisionWorld(scene)) {
  bool mannequin = false, other = false;
  for (int c = 0; c < sys_.numCharacters(); ++c) (sys_.isMannequin(c) ? mannequin : other) = true;
  hasMixedCarriers_ = mannequin && other;
  clearCaches();
}

void ReducedSpace::clearCaches() {
  pointCache_.assign(std::size_t(1) << magic::kPointCacheBits, PointSlot{});
  motionCache_.assign(std::size_t(1) << magic::kMotionCacheBits, MotionSlot{});
  if (world_) cacheRevision_ = world_->revision();
}

void ReducedSpace::syncCaches() {
  if (world_->revision() != cacheRevision_) clearCaches();
}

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
  ++profile_.collisionTests;
  Timed timed(profile_.collisionSeconds, tickets_[0]);
  const bool free = collisionFreeUntimed(q);
  if (!free) ++profile_.collisionRejections;
  return free;
}

bool ReducedSpace::collisionFreeUntimed(const VecX& q) {
  CollisionWorld& w = *world_;
  w.setPose(kSceneObjectGroup, sys_.objectPose(q));
  if (bodies_.empty()) {
    bodies_.push_back(kSceneObjectGroup);  // first: the body most likely to hit something in the air
    for (int c = 0; c < sys_.numCharacters(); ++c) bodies_.push_back(sceneCharacterGroup(c));
  }
  for (int c = 0; c < sys_.numCharacters(); ++c) w.setPose(sceneCharacterGroup(c), basePose(sys_.base(q, c)));
  // One query: the object and every locomotion bound against the environment (one walk of its BVH for the
  // group's common box), then among themselves.
  return !w.anyCollision(bodies_, {}, true, true);
}

bool ReducedSpace::passesFilter(const VecX& q) {
  if (!filter_) return true;
  ++filterChecks_;
  ++profile_.filterTests;
  bool ok;
  {
    Timed timed(profile_.filterSeconds, tickets_[1]);
    ok = filter_(q);
  }
  if (ok) return true;
  ++filterRejections_;
  ++profile_.filterRejections;
  return false;
}

bool ReducedSpace::isValid(const VecX& q) {
  ++profile_.configurations;
  return configurationValid(q);
}

bool ReducedSpace::configurationValid(const VecX& q, bool withFilter) {
  if (!sys_.withinBounds(q) || !coop_.satisfied(q)) {  // cheap geometry before any collision query
    ++profile_.constraintRejections;
    return false;
  }
  syncCaches();
  const std::uint64_t h = hashBits(q);
  PointSlot& slot = pointCache_[h & ((std::size_t(1) << magic::kPointCacheBits) - 1)];
  if (slot.hash == h && sameBits(slot.q, q)) {
    ++profile_.pointCacheHits;
    if (!slot.collisionFree || !withFilter) return slot.collisionFree;
    if (!slot.filterKnown) slot.filterOk = passesFilter(q), slot.filterKnown = true;
    return slot.filterOk;
  }
  // Collisions before the filter: a collision query costs a few microseconds and rejects a third of the
  // configurations the searches look at; the filter's arm IK costs 10-30 and rejects few (report.json profile).
  slot.hash = h;
  slot.q = q;
  slot.collisionFree = collisionFree(q);
  slot.filterKnown = slot.collisionFree && withFilter;
  slot.filterOk = slot.filterKnown && passesFilter(q);
  return slot.collisionFree && (!withFilter || slot.filterOk);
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

LocalPathPtr ReducedSpace::steer(const VecX& a, const VecX& b) const {
  Timed timed(profile_.steerSeconds, tickets_[2]);
  if (paths_.empty()) paths_.resize(std::size_t(1) << magic::kPathCacheBits);
  const std::uint64_t h = hashBits(b, hashBits(a));
  PathSlot& slot = paths_[h & ((std::size_t(1) << magic::kPathCacheBits) - 1)];
  if (slot.hash != h || !slot.path || !sameBits(slot.path->start(), a) || !sameBits(slot.path->end(), b)) {
    slot.path = std::make_shared<const CompositeLocalPath>(sys_, a, b);
    slot.hash = h;
  }
  return slot.path;
}

int ReducedSpace::resolutionSteps(double length, double step) const {
  if (!(step > 0)) step = scene_.parameters.collisionStep > 0 ? scene_.parameters.collisionStep : 0.02;
  const int n = std::max(2, static_cast<int>(std::ceil(length / step)));
  return n + n % 2;
}

bool ReducedSpace::checkMotion(const LocalPath& path) { return checkMotionAt(path, 0); }

bool ReducedSpace::checkMotionAt(const LocalPath& local, double step) {
  // A path this space steered is checked as it is; another one (a caller's own) by this space's steering.
  const auto* own = dynamic_cast<const CompositeLocalPath*>(&local);
  LocalPathPtr steered;
  if (!own || &own->system() != &sys_) {
    steered = steer(local.start(), local.end());
    own = static_cast<const CompositeLocalPath*>(steered.get());
  }
  const VecX& a = own->start();
  const VecX& b = own->end();
  ++profile_.motions;
  syncCaches();
  const std::uint64_t h = hashBits(b, hashBits(a)) ^ std::hash<double>{}(step);
  MotionSlot& slot = motionCache_[h & ((std::size_t(1) << magic::kMotionCacheBits) - 1)];
  if (slot.hash == h && slot.step == step && sameBits(slot.a, a) && sameBits(slot.b, b)) {
    ++profile_.motionCacheHits;
    if (!slot.valid) ++profile_.motionsRejected;
    if (slot.valid && step == 0) local.setValidated(true);
    return slot.valid;
  }
  const bool ok = motionValid(*own, step);
  if (!ok) ++profile_.motionsRejected;
  // motionValid may have cleared the caches (clearCaches keeps the tables where they are).
  MotionSlot& s = motionCache_[h & ((std::size_t(1) << magic::kMotionCacheBits) - 1)];
  s.hash = h;
  s.a = a;
  s.b = b;
  s.step = step;
  s.valid = ok;
  if (ok && step == 0) local.setValidated(true);
  return ok;
}

bool ReducedSpace::middleHolds(const VecX& a, const VecX& b) const {
  Timed timed(profile_.steerSeconds, tickets_[4]);
  VecX q = a;
  sys_.setObject(q, StraightLinePath{sys_.objectConfig(a), sys_.objectConfig(b), sys_.horizontal()}.eval(0.5));
  for (int c = 0; c < sys_.numCharacters(); ++c) {
    if (sys_.isMannequin(c)) continue;
    const Vec3 pa = sys_.base(a, c), pb = sys_.base(b, c);
    const auto p = sys_.steering(c).steer({pa.x(), pa.y(), pa.z()}, {pb.x(), pb.y(), pb.z()});
    const PlanarConfig m = p->eval(0.5 * p->length());
    q.segment<3>(sys_.baseIndex(c)) = Vec3(m.x, m.y, m.theta);
    if (!coop_.carrierSatisfied(q, c)) return false;
  }
  return true;
}

bool ReducedSpace::motionValid(const CompositeLocalPath& local, double step) {
  const VecX& a = local.start();
  const VecX& b = local.end();
  if (!sys_.forwardFeasible(a, b)) return false;
  // Where mannequins and robots carry together, most local paths the lattice guide proposes fail because a
  // robot's Reeds–Shepp curve swings it out of its hold: seen at the middle for the price of that curve alone,
  // before the mannequins' Bezier tables are built.
  if (hasMixedCarriers_ && !middleHolds(a, b)) {
    ++profile_.middleRejections;
    return false;
  }
  const CompositePath* built;
  {
    Timed timed(profile_.steerSeconds, tickets_[5]);
    built = &local.composite();  // built already when the planner asked its length
  }
  const CompositePath& path = *built;
  if (path.tooSharpForMannequins()) return false;
  const int n = resolutionSteps(path.length(), step);
  // The filter at every filterStride-th point only (setFilterStep).
  const int filterStride =
      filterStep_ > 0 ? std::max(1, static_cast<int>(std::floor(filterStep_ * n / std::max(path.length(), 1e-12)))) : 1;
  // Check the interior points coarse to fine (bisection order): a blocked path is found after few checks.
  for (int stride = 1 << static_cast<int>(std::ceil(std::log2(std::max(2, n)))); stride >= 1; stride /= 2)
    for (int i = stride; i < n; i += stride) {
      if ((i / stride) % 2 == 0 && stride * 2 <= n) continue;  // already checked at a coarser level
      VecX q;
      {
        Timed timed(profile_.steerSeconds, tickets_[6]);
        q = path.eval(static_cast<double>(i) / n);
      }
      ++profile_.motionPoints;
      if (!configurationValid(q, i % filterStride == 0)) return false;
    }
  return true;
}

}  // namespace porter::planner
