#pragma once
// When the validity caches of a space must forget what they know: the collision world changed (its revision
// moved) or the filter was replaced. The caches share one generation, so that a change any of them notices makes
// every one of them forget.
#include <cstdint>

#include "core/collision_world.hpp"

namespace porter::planner {

class CacheGeneration {
public:
  /// world: outlives this; may be null (nothing but forget() starts a generation).
  explicit CacheGeneration(const CollisionWorld* world) : world_(world) { forget(); }

  /// A new generation when the world's revision moved since it was last looked at.
  void sync() {
    if (world_ && world_->revision() != seen_) forget();
  }
  /// A new generation now (the answers' other inputs changed).
  void forget() {
    seen_ = world_ ? world_->revision() : 0;
    ++generation_;
  }
  std::uint64_t generation() const { return generation_; }

private:
  const CollisionWorld* world_;
  std::uint64_t seen_ = 0;
  std::uint64_t generation_ = 0;
};

}  // namespace porter::planner
