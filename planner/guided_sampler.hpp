#pragma once
// The reduced system's sampler (§5.1): configurations from the cooperative space, half of them around a guide
// path through the narrow passages once there is one.
#include <vector>

#include "planner/configuration_sampler.hpp"
#include "planner/cooperative_space.hpp"

namespace porter::planner {

namespace magic {
/// Share of samples drawn around the guide path, and their spread (metres, radians).
constexpr double kGuideShare = 0.5;
constexpr double kGuideSpread = 0.15;
constexpr double kGuideYawSpread = 0.15;
}  // namespace magic

class GuidedSampler final : public ConfigurationSampler {
public:
  /// sys and coop: outlive the sampler.
  GuidedSampler(const ReducedSystem& sys, const CooperativeSpace& coop) : sys_(sys), coop_(coop) {}

  VecX sample(Rng& rng) override;
  /// Configurations that samples are drawn around (half of them).
  void setGuide(std::vector<VecX> guide) { guide_ = std::move(guide); }
  const std::vector<VecX>& guide() const { return guide_; }

private:
  const ReducedSystem& sys_;
  const CooperativeSpace& coop_;
  std::vector<VecX> guide_;
};

}  // namespace porter::planner
