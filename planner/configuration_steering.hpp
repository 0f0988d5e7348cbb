#pragma once
// The local path between two configurations of a space (hpp-core's steering method role; the per-body planar
// steering methods are steering/steering_registry.hpp's).
#include "planner/local_path.hpp"

namespace porter::planner {

class ConfigurationSteering {
public:
  virtual ~ConfigurationSteering() = default;
  virtual LocalPathPtr steer(const VecX& a, const VecX& b) const = 0;
};

}  // namespace porter::planner
