#include "planner/caching_configuration_validator.hpp"

#include "planner/configuration_hash.hpp"

namespace porter::planner {

CachingConfigurationValidator::CachingConfigurationValidator(StagedConfigurationValidator& inner,
                                                             CacheGeneration& generation, ValidityObserver* observer)
    : inner_(inner), generation_(generation), observer_(observer) {
  clearIfStale();
}

void CachingConfigurationValidator::clear() {
  slots_.assign(std::size_t(1) << magic::kPointCacheBits, Slot{});
  cleared_ = generation_.generation();
}

bool CachingConfigurationValidator::isValid(const VecX& q, bool withFilter) {
  if (!inner_.withinConstraints(q)) return false;
  generation_.sync();
  clearIfStale();
  const std::uint64_t h = hashBits(q);
  Slot& slot = slots_[h & ((std::size_t(1) << magic::kPointCacheBits) - 1)];
  if (slot.hash == h && sameBits(slot.q, q)) {
    notify(observer_, ValidityEvent::PointCacheHit);
    if (!slot.collisionFree || !withFilter) return slot.collisionFree;
    if (!slot.filterKnown) slot.filterOk = inner_.passesFilter(q), slot.filterKnown = true;
    return slot.filterOk;
  }
  // Collisions before the filter: a collision query costs a few microseconds and rejects a third of the
  // configurations the searches look at; the filter's arm IK costs more and rejects few (report.json profile).
  slot.hash = h;
  slot.q = q;
  slot.collisionFree = inner_.collisionFree(q);
  slot.filterKnown = slot.collisionFree && withFilter;
  slot.filterOk = slot.filterKnown && inner_.passesFilter(q);
  return slot.collisionFree && (!withFilter || slot.filterOk);
}

}  // namespace porter::planner
