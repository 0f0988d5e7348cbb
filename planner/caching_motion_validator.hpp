#pragma once
// A motion validator that remembers its answers by (start, end, step): the guide search and the roadmap ask
// of the same local paths again. Direct-mapped by the ends' bits.
#include <cstdint>
#include <vector>

#include "planner/cache_generation.hpp"
#include "planner/motion_validator.hpp"
#include "planner/validity_observer.hpp"

namespace porter::planner {

namespace magic {
/// Slots (a power of two) of the cache of local-path validity.
constexpr int kMotionCacheBits = 13;
}  // namespace magic

class CachingMotionValidator final : public MotionValidator {
public:
  /// inner and generation outlive this; observer may be null. The answers are kept while the generation stays.
  CachingMotionValidator(MotionValidator& inner, CacheGeneration& generation, ValidityObserver* observer);

  bool checkMotion(const LocalPath& path, double step = 0) override;

private:
  struct Slot {
    std::uint64_t hash = 0;
    VecX a, b;
    double step = -1;
    bool valid = false;
  };
  void clearIfStale() {
    if (slots_.empty() || cleared_ != generation_.generation()) clear();
  }
  void clear();

  MotionValidator& inner_;
  CacheGeneration& generation_;
  ValidityObserver* observer_;
  std::vector<Slot> slots_;
  std::uint64_t cleared_ = 0;  ///< the generation the slots belong to
};

}  // namespace porter::planner
