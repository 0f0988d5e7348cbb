#pragma once
// The local path of the reduced system: every body on its own steering method's curve (CompositePath), built
// when first asked for its length or a point. A planner steers before it knows whether it will need the curves:
// a motion validator can answer from its cache or refuse at the middle without them (a Bezier's arc-length
// table costs microseconds).
#include <optional>

#include "planner/local_path.hpp"
#include "planner/reduced_system.hpp"

namespace porter::planner {

class CompositeLocalPath final : public LocalPath {
public:
  /// sys: outlives the path.
  CompositeLocalPath(const ReducedSystem& sys, const VecX& a, const VecX& b) : LocalPath(a, b), sys_(&sys) {}

  double length() const override { return composite().length(); }
  VecX eval(double t) const override { return composite().eval(t); }
  /// Steered from end() to start() (the same curve the other way unless a body walks forward only).
  LocalPathPtr reversed() const override { return std::make_shared<CompositeLocalPath>(*sys_, end(), start()); }

  const ReducedSystem& system() const { return *sys_; }
  /// The bodies' curves (built on the first call). Not thread-safe: one planner owns its paths.
  const CompositePath& composite() const;
  bool built() const { return path_.has_value(); }

private:
  const ReducedSystem* sys_;
  mutable std::optional<CompositePath> path_;
};

}  // namespace porter::planner
