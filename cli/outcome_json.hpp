#pragma once
// The pipeline's typed outcomes (animation/pipeline_outcome.hpp) as report.json writes them.
#include <nlohmann/json.hpp>

#include "animation/pipeline_outcome.hpp"
#include "core/scene.hpp"

namespace porter::cli {

/// {stage, kind, message} and what the kind concerns: the planner's failure {kind, message, invalid}; a tuning
/// failure's character (name), chain, frames [first, last], frame and colliding_frames; run()'s cause and retries.
nlohmann::json toJson(const Scene& scene, const animation::Failure& failure);
/// {outcome, message}, and cleared_frames (tuned) or failure.
nlohmann::json toJson(const Scene& scene, const animation::Attempt& attempt);

}  // namespace porter::cli
