#pragma once
// Where the validity time of a space goes: an observer of its validity pieces that sums their reports.
#include <cstdint>

#include "planner/validity_observer.hpp"

namespace porter::planner {

namespace magic {
/// One call in this many of each timed place reads the clock (ValidityProfile's seconds are estimates).
constexpr unsigned kTimedSample = 8;
}  // namespace magic

/// Summed since construction or reset(): how many configurations and local paths were looked at, and the wall
/// time of steering (building composite paths and evaluating them while they are checked), of the extra filter,
/// and of collision queries. Reports and benchmarks print it.
struct ValidityProfile {
  std::uint64_t configurations = 0;      ///< isValid calls
  std::uint64_t motions = 0;             ///< checkMotion / checkMotionAt calls
  std::uint64_t motionsRejected = 0;
  std::uint64_t motionPoints = 0;        ///< configurations examined on local paths
  std::uint64_t collisionTests = 0;      ///< configurations given to the collision world
  std::uint64_t collisionRejections = 0;
  std::uint64_t filterTests = 0, filterRejections = 0;
  std::uint64_t constraintRejections = 0;  ///< bounds or cooperative constraints
  std::uint64_t middleRejections = 0;      ///< local paths refused at their middle before being built whole
  std::uint64_t pointCacheHits = 0;        ///< configurations answered from the cache (no query made)
  std::uint64_t motionCacheHits = 0;       ///< local paths answered from the cache
  /// Estimated from one call in magic::kTimedSample of each place.
  double steerSeconds = 0, collisionSeconds = 0, filterSeconds = 0;
};

class ValidityProfiler final : public ValidityObserver {
public:
  void event(ValidityEvent e) override;
  /// Reads the clock at one entry in magic::kTimedSample of each place (reading it costs about as much as a small
  /// collision query on a virtual machine), and counts that sample for them all.
  std::int64_t enter(ValidityWork place) override;
  void leave(ValidityWork place, std::int64_t token) override;

  const ValidityProfile& profile() const { return profile_; }
  void reset() { profile_ = ValidityProfile{}; }

private:
  ValidityProfile profile_;
  std::uint32_t tickets_[kValidityWorkPlaces] = {};  // entries of each place
};

}  // namespace porter::planner
