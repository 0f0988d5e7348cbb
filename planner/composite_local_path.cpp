#include "planner/composite_local_path.hpp"

namespace porter::planner {

const CompositePath& CompositeLocalPath::composite() const {
  if (!path_) path_.emplace(*sys_, start(), end());
  return *path_;
}

}  // namespace porter::planner
