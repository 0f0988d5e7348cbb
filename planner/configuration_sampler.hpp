#pragma once
// Where a planner's samples come from (OMPL's state sampler role).
#include "core/math.hpp"

namespace porter::planner {

class ConfigurationSampler {
public:
  virtual ~ConfigurationSampler() = default;
  /// A random configuration (not necessarily valid).
  virtual VecX sample(Rng& rng) = 0;
};

}  // namespace porter::planner
