#pragma once
// A configuration validator that remembers its answers: the guide search checks a step lazily then at full
// resolution, and the roadmap checks the guide's steps again. Direct-mapped by the configuration's bits.
#include <cstdint>
#include <vector>

#include "planner/cache_generation.hpp"
#include "planner/configuration_validator.hpp"
#include "planner/validity_observer.hpp"

namespace porter::planner {

namespace magic {
/// Slots (a power of two) of the cache of configuration validity.
constexpr int kPointCacheBits = 15;
}  // namespace magic

class CachingConfigurationValidator final : public ConfigurationValidator {
public:
  /// inner and generation outlive this; observer may be null. The answers are kept while the generation stays.
  CachingConfigurationValidator(StagedConfigurationValidator& inner, CacheGeneration& generation,
                                ValidityObserver* observer);

  /// The inner validator's answer: its constraints every time (cheaper than a look-up), its collision and
  /// filter answers once per configuration (the filter's only when asked for).
  bool isValid(const VecX& q, bool withFilter = true) override;

private:
  struct Slot {
    std::uint64_t hash = 0;
    VecX q;
    bool collisionFree = false;  ///< bounds, constraints and collisions
    bool filterKnown = false, filterOk = false;
  };
  void clearIfStale() {
    if (slots_.empty() || cleared_ != generation_.generation()) clear();
  }
  void clear();

  StagedConfigurationValidator& inner_;
  CacheGeneration& generation_;
  ValidityObserver* observer_;
  std::vector<Slot> slots_;
  std::uint64_t cleared_ = 0;  ///< the generation the slots belong to
};

}  // namespace porter::planner
