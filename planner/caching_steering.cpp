#include "planner/caching_steering.hpp"

#include "planner/configuration_hash.hpp"

namespace porter::planner {

LocalPathPtr CachingSteering::steer(const VecX& a, const VecX& b) const {
  if (slots_.empty()) slots_.resize(std::size_t(1) << magic::kPathCacheBits);
  const std::uint64_t h = hashBits(b, hashBits(a));
  Slot& slot = slots_[h & ((std::size_t(1) << magic::kPathCacheBits) - 1)];
  if (slot.hash != h || !slot.path || !sameBits(slot.path->start(), a) || !sameBits(slot.path->end(), b)) {
    slot.path = inner_.steer(a, b);
    slot.hash = h;
  }
  return slot.path;
}

}  // namespace porter::planner
