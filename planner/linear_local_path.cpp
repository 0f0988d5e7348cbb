#include "planner/linear_local_path.hpp"

#include <algorithm>

namespace porter::planner {

VecX LinearLocalPath::eval(double t) const {
  t = std::clamp(t, 0.0, 1.0);
  if (t == 0) return start();
  if (t == 1) return end();
  return start() + t * (end() - start());
}

}  // namespace porter::planner
