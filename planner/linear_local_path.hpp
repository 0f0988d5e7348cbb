#pragma once
// The local path of a vector space with straight-line steering (the simple spaces of the tests).
#include "planner/local_path.hpp"

namespace porter::planner {

/// The straight segment of a vector space: length ||b - a||, eval(t) = a + t (b - a) (the simple test spaces).
class LinearLocalPath final : public LocalPath {
public:
  LinearLocalPath(const VecX& a, const VecX& b) : LocalPath(a, b), length_((b - a).norm()) {}

  double length() const override { return length_; }
  VecX eval(double t) const override;
  LocalPathPtr reversed() const override { return std::make_shared<LinearLocalPath>(end(), start()); }

private:
  double length_;
};

}  // namespace porter::planner
