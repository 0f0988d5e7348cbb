#pragma once
// A steering method that doesn't care where in the plane it steers (Bezier, Reeds–Shepp, straight lines: their
// curve between two configurations, moved rigidly, is the curve between the moved configurations) needs to be
// asked once per relative motion. Stage I asks the same few again and again: the lattice guide moves the group
// rigidly, so a carrier's step relative to itself repeats (the factory's robot: 13 distinct motions in 20,000
// Reeds–Shepp calls), and a local path is steered again when it is checked after being costed.
#include <array>
#include <unordered_map>
#include <memory>

#include "planner/steering/local_path.hpp"

namespace porter::planner {

namespace magic {
/// Relative goals are rounded to this (metres and radians) to be remembered: the paths handed back end that
/// close to the goal asked (far below any collision step), and the float noise of a rigid move falls within it.
constexpr double kSteeringMemoResolution = 1e-9;
/// Remembered motions before the memory starts afresh (random samples don't repeat).
constexpr std::size_t kSteeringMemoSize = 4096;
}  // namespace magic

/// A planar path moved rigidly: `local` starts at the origin heading along +X, this one at `at`.
class MovedPath final : public PlanarPath {
public:
  MovedPath(std::shared_ptr<const PlanarPath> local, const PlanarConfig& at);

  double length() const override { return local_->length(); }
  PlanarConfig eval(double s) const override;
  bool forwardAt(double s) const override { return local_->forwardAt(s); }
  double curvature(double s) const override { return local_->curvature(s); }
  std::unique_ptr<PlanarPath> clone() const override { return std::make_unique<MovedPath>(*this); }
  /// The path in the start's frame (to ask what only its own type knows, a Bezier's largest curvature).
  const PlanarPath& local() const { return *local_; }

private:
  std::shared_ptr<const PlanarPath> local_;
  PlanarConfig at_;
  double cos_ = 1, sin_ = 0;
};

/// Wraps a steering method that commutes with rigid motions of the plane and remembers its paths by the goal in
/// the start's frame. Not for concurrent calls: steer() writes the memory (each reduced system has its own).
class SteeringMemo final : public PlanarSteering {
public:
  explicit SteeringMemo(std::unique_ptr<PlanarSteering> inner);
  std::unique_ptr<PlanarPath> steer(const PlanarConfig& from, const PlanarConfig& to) const override;

  std::uint64_t hits() const { return hits_; }
  std::uint64_t misses() const { return misses_; }

private:
  std::unique_ptr<PlanarSteering> inner_;
  struct KeyHash {
    std::size_t operator()(const std::array<long long, 3>& k) const;
  };
  mutable std::unordered_map<std::array<long long, 3>, std::shared_ptr<const PlanarPath>, KeyHash> paths_;
  mutable std::uint64_t hits_ = 0, misses_ = 0;
};

}  // namespace porter::planner
