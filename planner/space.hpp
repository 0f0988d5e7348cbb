#pragma once
// The configuration space a planner explores, seen through one small facade over the roles OMPL separates: a
// sampler (configuration_sampler.hpp), a configuration validator and a motion validator
// (configuration_validator.hpp, motion_validator.hpp), and the steering method that builds local paths
// (configuration_steering.hpp). The reduced cooperative system composes them (reduced_space.hpp); tests implement
// the facade directly on simple spaces.
#include <cstdint>

#include "core/math.hpp"
#include "planner/local_path.hpp"

namespace porter::planner {

class Space {
public:
  virtual ~Space() = default;

  /// Number of coordinates of a configuration.
  virtual int dimension() const = 0;
  /// A random configuration from the space's sampler (guided; not necessarily valid).
  virtual VecX sample(Rng& rng) = 0;
  /// Collision-free and within the constraints. Counts its collision checks.
  virtual bool isValid(const VecX& q) = 0;
  /// Metric used for neighbours and as the A* heuristic (a lower bound of a local path's length).
  virtual double distance(const VecX& a, const VecX& b) const = 0;
  /// The local path of the steering method from a to b (every body on its own curve, one shared parameter).
  virtual LocalPathPtr steer(const VecX& a, const VecX& b) const = 0;
  /// Whether local path `path` (one this space steered) is valid; its ends are assumed valid. Counts its checks.
  virtual bool checkMotion(const LocalPath& path) = 0;
  /// checkMotion of the local path from a to b.
  bool checkMotion(const VecX& a, const VecX& b) { return checkMotion(*steer(a, b)); }
  /// True when the local path from b to a is the path from a to b reversed (false for forward-only walkers).
  virtual bool symmetric() const { return true; }
  /// Collision checks made so far.
  virtual std::uint64_t collisionChecks() const = 0;
};

}  // namespace porter::planner
