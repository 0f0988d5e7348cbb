#pragma once
// Stage I's progress on stderr, about once a second, for the commands that can run long (plan, bench).
#include <string>

#include "planner/budget.hpp"

namespace porter::cli {

/// An observer printing "porter plan: 3.0 s of 60 s, learn, 1,234 nodes in 12 components, ..." lines to stderr;
/// empty (prints nothing) when quiet.
planner::ProgressObserver progressPrinter(const std::string& who, bool quiet);

/// One progress line (what progressPrinter prints).
std::string formatProgress(const std::string& who, const planner::PlanningProgress& p);

}  // namespace porter::cli
