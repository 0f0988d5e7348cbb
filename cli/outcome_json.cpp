#include "cli/outcome_json.hpp"

namespace porter::cli {

using animation::FailureKind;

nlohmann::json toJson(const Scene& scene, const animation::Failure& f) {
  nlohmann::json j = {{"stage", animation::name(f.stage)}, {"kind", animation::name(f.kind)},
                      {"message", animation::describe(f)}};
  const FailureKind k = f.cause != FailureKind::None ? f.cause : f.kind;
  if (f.path.kind != planner::PathFailureKind::None) {
    j["path"] = {{"kind", planner::name(f.path.kind)}, {"message", f.path.query}};
    if (!f.path.invalid.empty()) j["path"]["invalid"] = f.path.invalid;
  }
  if (k == FailureKind::TuningFailed || k == FailureKind::StillColliding) {
    const int c = f.block.character;
    if (c >= 0 && c < static_cast<int>(scene.characters.size())) {
      j["character"] = scene.characters[c].name;
      j["chain"] = dofGroupName(f.block.chain);
      j["frames"] = {f.block.first, f.block.last};
    }
    j["frame"] = f.frame;
    j["colliding_frames"] = f.collidingFrames;
  }
  if (k == FailureKind::GraspsOpen) {
    j["frame"] = f.frame;
    j["ik_failures"] = f.ikFailures;
  }
  if (f.cause != FailureKind::None) j["cause"] = animation::name(f.cause);
  if (f.kind == FailureKind::ReplanningExhausted) j["retries"] = f.retries;
  return j;
}

nlohmann::json toJson(const Scene& scene, const animation::Attempt& a) {
  nlohmann::json j = {{"outcome", animation::name(a.outcome)}, {"message", animation::describe(a)}};
  if (a.outcome == animation::AttemptOutcome::Tuned) j["cleared_frames"] = a.clearedFrames;
  else if (a.failure.failed()) j["failure"] = toJson(scene, a.failure);
  return j;
}

}  // namespace porter::cli
