#pragma once
// The animation's motion measures (foot skating per stance, joint speeds per chain) as report.json and porter
// bench write them.
#include <nlohmann/json.hpp>

#include "animation/foot_skating.hpp"
#include "animation/joint_motion.hpp"

namespace porter::cli {

/// {stances, mean_m, median_m, p95_m, max_m}.
nlohmann::json toJson(const animation::SkatingSummary& s);
/// {stances, mean_m, median_m, p95_m, max_m, planted_height_m, clips: {...}, per_character: {name: {..., clips}}}:
/// the animation's figures, the source clips' beside them.
nlohmann::json toJson(const animation::FootSkatingReport& r);
/// {pop_speed_rad_s, max_speed, per_character: {name: {locomotion|grasp|adaptability: {max_speed, joint, frame,
/// max_acceleration, acceleration_joint, acceleration_frame}}}}; max_speed is the largest of all (rad/s).
nlohmann::json jointMotionJson(const Scene& scene, const std::vector<animation::JointMotion>& motion);

/// The fastest chain of all characters: its speed (rad/s), and "character/chain/joint at frame k".
struct FastestJoint {
  double speed = 0;
  std::string where;
};
FastestJoint fastestJoint(const Scene& scene, const std::vector<animation::JointMotion>& motion);

}  // namespace porter::cli
