#pragma once
// The configuration space a planner explores, seen through one small interface (OMPL's validity checker and
// motion validator roles, composed). The reduced cooperative system implements it; tests use simple spaces.
#include <cstdint>

#include "core/math.hpp"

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
  /// Metric used for neighbours and as the A* heuristic (a lower bound of pathLength).
  virtual double distance(const VecX& a, const VecX& b) const = 0;
  /// Length of the local path of the steering method from a to b (the edge cost).
  virtual double pathLength(const VecX& a, const VecX& b) const = 0;
  /// Configuration at fraction t in [0, 1] of the local path from a to b (every body on its own curve,
  /// one shared parameter). interpolate(a, b, 0) = a, interpolate(a, b, 1) = b.
  virtual VecX interpolate(const VecX& a, const VecX& b, double t) const = 0;
  /// Whether the local path from a to b is valid; its ends are assumed valid. Counts its checks.
  virtual bool checkMotion(const VecX& a, const VecX& b) = 0;
  /// True when the local path from b to a is the path from a to b reversed (false for forward-only walkers).
  virtual bool symmetric() const { return true; }
  /// Collision checks made so far.
  virtual std::uint64_t collisionChecks() const = 0;
};

}  // namespace porter::planner
