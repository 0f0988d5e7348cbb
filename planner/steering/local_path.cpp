#include "planner/steering/local_path.hpp"

#include <algorithm>
#include <cassert>

namespace porter::planner {

std::unique_ptr<PlanarPath> PlanarPath::reversed() const { return std::make_unique<ReversedPath>(clone()); }

ReversedPath::ReversedPath(std::unique_ptr<PlanarPath> original) : original_(std::move(original)) {
  assert(original_);
}

PlanarConfig ReversedPath::eval(double s) const {
  const double L = original_->length();
  return original_->eval(L - std::clamp(s, 0.0, L));
}

bool ReversedPath::forwardAt(double s) const {
  const double L = original_->length();
  return !original_->forwardAt(L - std::clamp(s, 0.0, L));
}

// The heading at each point is unchanged but s runs the other way, so d(theta)/ds changes sign.
double ReversedPath::curvature(double s) const {
  const double L = original_->length();
  return -original_->curvature(L - std::clamp(s, 0.0, L));
}

std::unique_ptr<PlanarPath> ReversedPath::clone() const {
  return std::make_unique<ReversedPath>(original_->clone());
}

}  // namespace porter::planner
