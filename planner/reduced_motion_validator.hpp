#pragma once
// Validity of a local path of the reduced system (§5.1): the composite path's interior points checked at the
// scene's resolution, coarse to fine, by a configuration validator; the filter at some of them only.
#include "planner/composite_local_path.hpp"
#include "planner/configuration_validator.hpp"
#include "planner/cooperative_space.hpp"
#include "planner/motion_validator.hpp"
#include "planner/validity_observer.hpp"

namespace porter::planner {

class ReducedMotionValidator final : public MotionValidator {
public:
  /// Every argument outlives the validator; observer may be null. configurations: what checks every point.
  ReducedMotionValidator(const ReducedSystem& sys, const CooperativeSpace& coop, ConfigurationValidator& configurations,
                         ValidityObserver* observer);

  /// A path that is not a CompositeLocalPath of this system is checked along the one steered between its ends.
  bool checkMotion(const LocalPath& path, double step = 0) override;

  /// Along a local path the filter is asked at points this far apart (metres of the path; 0: at every point
  /// the collision check looks at). Its ends are nodes, asked already. Stage II's grasp filter changes slowly
  /// along a path and costs far more than a collision query.
  void setFilterStep(double metres) { filterStep_ = metres; }
  double filterStep() const { return filterStep_; }
  /// Number of intervals a local path of this length is cut into, its points i/n (0 < i < n) checked (step:
  /// metres between them; 0: the scene's collision step). Even, so that the middle is one of them.
  int resolutionSteps(double length, double step = 0) const;

private:
  bool valid(const CompositeLocalPath& path, double step);
  /// The middle of the local path for the object and the bodies that aren't mannequins only, against their
  /// cooperative constraints: false when one of them breaks there (then the path is invalid).
  bool middleHolds(const VecX& a, const VecX& b) const;

  const ReducedSystem& sys_;
  const CooperativeSpace& coop_;
  ConfigurationValidator& configurations_;
  ValidityObserver* observer_;
  double filterStep_ = 0;
  bool hasMixedCarriers_ = false;  // mannequins and other characters together (middleHolds pays off)
};

}  // namespace porter::planner
