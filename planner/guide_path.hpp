#pragma once
// A coarse guide for the sampler: the carrying group moved as one rigid body (every base kept where it stands
// relative to the object at the start) over a lattice of forward steps, turns and lifts, searched by A*. Narrow
// passages (doorways, gaps between columns) are where uniform samples of the 7–15 DOF reduced system almost never
// fall; the guide tells the sampler where they are. The guide is not the answer: the roadmap planner still
// builds and searches its roadmap from samples drawn around it and uniformly.
#include <vector>

#include "planner/reduced_space.hpp"

namespace porter::planner {

namespace magic {
constexpr double kGuideStep = 0.3;          ///< metres per lattice step of the object
constexpr double kGuideTurn = kPi / 8;      ///< heading change of a turning step, radians
constexpr double kGuideLift = 0.1;          ///< height change of a lifting step, metres
constexpr int kGuideMaxExpansions = 40000;  ///< lattice states expanded before the guide gives up
}  // namespace magic

struct GuidePath {
  bool found = false;
  std::vector<VecX> configurations;  ///< reduced configurations from near the start to near the goal
  int expansions = 0;
};

/// Searches the lattice from the scene's start to near its goal. Collision checks are counted by the space.
GuidePath findGuidePath(ReducedSpace& space);

}  // namespace porter::planner
