#include "cli/progress_printer.hpp"

#include <cstdio>
#include <iostream>

namespace porter::cli {

namespace {

std::string grouped(std::uint64_t v) {
  std::string s = std::to_string(v);
  for (int i = static_cast<int>(s.size()) - 3; i > 0; i -= 3) s.insert(static_cast<std::size_t>(i), ",");
  return s;
}

}  // namespace

std::string formatProgress(const std::string& who, const planner::PlanningProgress& p) {
  char t[64];
  if (p.limit > 0) std::snprintf(t, sizeof t, "%.1f s of %.0f s", p.elapsed, p.limit);
  else std::snprintf(t, sizeof t, "%.1f s", p.elapsed);
  std::string line = who + ": " + t + ", " + (p.phase.empty() ? "start" : p.phase);
  if (p.round > 0) line += " (round " + std::to_string(p.round + 1) + ")";
  line += ", " + grouped(p.nodes) + " nodes in " + grouped(p.components) + " components, " +
          grouped(p.collisionChecks) + " checks, guide " + grouped(p.guideExpansions) + " expansions";
  return line;
}

planner::ProgressObserver progressPrinter(const std::string& who, bool quiet) {
  if (quiet) return nullptr;
  return [who](const planner::PlanningProgress& p) {
    // The first second stays quiet: a quick plan prints nothing but its result.
    if (p.elapsed < 1.0) return;
    std::cerr << formatProgress(who, p) << "\n";
  };
}

}  // namespace porter::cli
