#pragma once
// A steering method that hands back the same local path object for the same ends while it stays in a small
// direct-mapped table: the guide search checks a step lazily then at full resolution, and building a composite
// path (a Bezier's arc-length table) costs microseconds.
#include <cstdint>
#include <vector>

#include "planner/configuration_steering.hpp"

namespace porter::planner {

namespace magic {
/// Slots (a power of two) of the table of local paths steered lately.
constexpr int kPathCacheBits = 8;
}  // namespace magic

class CachingSteering final : public ConfigurationSteering {
public:
  /// inner: outlives this. Its paths must depend on their ends alone.
  explicit CachingSteering(const ConfigurationSteering& inner) : inner_(inner) {}
  LocalPathPtr steer(const VecX& a, const VecX& b) const override;

private:
  struct Slot {
    std::uint64_t hash = 0;
    LocalPathPtr path;
  };
  const ConfigurationSteering& inner_;
  mutable std::vector<Slot> slots_;
};

}  // namespace porter::planner
