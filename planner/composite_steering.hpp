#pragma once
// The reduced system's steering method: every body along its own steering method's curve (CompositeLocalPath).
#include <memory>

#include "planner/composite_local_path.hpp"
#include "planner/configuration_steering.hpp"

namespace porter::planner {

class CompositeSteering final : public ConfigurationSteering {
public:
  /// sys: outlives this and every path it steers.
  explicit CompositeSteering(const ReducedSystem& sys) : sys_(sys) {}
  LocalPathPtr steer(const VecX& a, const VecX& b) const override {
    return std::make_shared<const CompositeLocalPath>(sys_, a, b);
  }

private:
  const ReducedSystem& sys_;
};

}  // namespace porter::planner
