#pragma once
// Porter's planning Space seen by OMPL: a state space whose metric, interpolation (the steering method's local
// path) and sampler are the Space's, a validity checker and a motion validator that call the Space (so every
// collision check is counted where Porter's own planners count theirs). OMPL's states are only converted here.
#include <memory>
#include <vector>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "planner/space.hpp"

namespace porter::plugins::ompl_planners {

namespace ob = ompl::base;

namespace magic {
/// Samples drawn to size the space for OMPL (its extent, the bounds of its projection), before planning.
constexpr int kSizingSamples = 64;
/// KPIECE's grid: this many cells across the sampled extent of each projected coordinate.
constexpr double kCellsPerExtent = 20;
/// Checks along a local path when OMPL asks for the last valid configuration of an invalid one.
constexpr int kLastValidSteps = 32;
}  // namespace magic

/// The Space as an OMPL state space of plain doubles (a RealVectorStateSpace for storage only: bounds are not
/// enforced, the Space's validity covers them).
class SpaceAdapter final : public ob::RealVectorStateSpace {
public:
  /// space, rng: borrowed; rng drives the sampler (so a planner's seed fixes its samples).
  SpaceAdapter(planner::Space& space, Rng& rng);

  planner::Space& space() const { return space_; }
  Rng& rng() const { return rng_; }
  /// Configurations the sampler hands out first, in order, before drawing from the Space: the guide path that
  /// seeds Porter's own planners (Planner::seed), so that OMPL's planners start from the same knowledge.
  void setFirstSamples(std::vector<VecX> qs) {
    firstSamples_ = std::move(qs);
    nextFirst_ = 0;
  }
  /// Samples drawn so far (every kind): the planner's iterations, as Porter's planners count theirs.
  std::uint64_t samplesDrawn() const { return samples_; }
  void countSample() const { ++samples_; }
  /// The next of those first samples, or nullptr once they are used up.
  const VecX* nextFirstSample() const {
    return nextFirst_ < firstSamples_.size() ? &firstSamples_[nextFirst_++] : nullptr;
  }
  VecX toVec(const ob::State* s) const;
  void fromVec(const VecX& q, ob::State* s) const;

  double distance(const ob::State* a, const ob::State* b) const override;
  void interpolate(const ob::State* from, const ob::State* to, double t, ob::State* state) const override;
  double getMaximumExtent() const override { return extent_; }
  bool satisfiesBounds(const ob::State*) const override { return true; }
  void enforceBounds(ob::State*) const override {}
  ob::StateSamplerPtr allocDefaultStateSampler() const override;
  void registerProjections() override;
  /// OMPL's checks assume a symmetric space with Euclidean interpolation; the Space's steering is neither.
  void sanityChecks() const override {}
  void sanityChecks(double, double, unsigned int) const override {}

private:
  planner::Space& space_;
  Rng& rng_;
  double extent_ = 1;
  VecX lowSample_, highSample_;
  std::vector<VecX> firstSamples_;
  mutable std::size_t nextFirst_ = 0;
  mutable std::uint64_t samples_ = 0;
};

/// Builds the space information (state space, validity checker, motion validator) of a Space. bothWays: a
/// motion is valid only when the local paths both ways are (for planners whose edges are undirected, on a
/// space that is not symmetric: forward-only walkers).
ob::SpaceInformationPtr makeSpaceInformation(planner::Space& space, Rng& rng, bool bothWays = false);

}  // namespace porter::plugins::ompl_planners
