#include "cli/motion_json.hpp"

namespace porter::cli {

namespace {

const DofGroup kChains[3] = {DofGroup::Locomotion, DofGroup::Grasp, DofGroup::Adaptability};

std::string jointName(const Scene& scene, size_t c, int j) {
  return j < 0 ? std::string() : scene.characters[c].character->model.joint(j).name;
}

}  // namespace

nlohmann::json toJson(const animation::SkatingSummary& s) {
  return {{"stances", s.stances}, {"mean_m", s.mean}, {"median_m", s.median}, {"p95_m", s.p95}, {"max_m", s.max}};
}

nlohmann::json toJson(const animation::FootSkatingReport& r) {
  nlohmann::json j = toJson(r.animation);
  j["planted_height_m"] = animation::magic::kPlantedHeight;
  j["clips"] = toJson(r.clips);
  j["per_character"] = nlohmann::json::object();
  for (const auto& c : r.perCharacter) {
    nlohmann::json e = toJson(c.animation);
    e["clips"] = toJson(c.clips);
    j["per_character"][c.name] = e;
  }
  return j;
}

nlohmann::json jointMotionJson(const Scene& scene, const std::vector<animation::JointMotion>& motion) {
  nlohmann::json j = {{"pop_speed_rad_s", animation::magic::kPopSpeed},
                      {"max_speed", fastestJoint(scene, motion).speed},
                      {"per_character", nlohmann::json::object()}};
  for (size_t c = 0; c < motion.size() && c < scene.characters.size(); ++c) {
    nlohmann::json chains = nlohmann::json::object();
    for (DofGroup g : kChains) {
      const animation::ChainPeak& p = motion[c][size_t(g)];
      if (p.speedJoint < 0) continue;  // no angular joint in this chain
      chains[dofGroupName(g)] = {{"max_speed", p.maxSpeed},
                                 {"joint", jointName(scene, c, p.speedJoint)},
                                 {"frame", p.speedFrame},
                                 {"max_acceleration", p.maxAcceleration},
                                 {"acceleration_joint", jointName(scene, c, p.accelerationJoint)},
                                 {"acceleration_frame", p.accelerationFrame}};
    }
    j["per_character"][scene.characters[c].name] = chains;
  }
  return j;
}

FastestJoint fastestJoint(const Scene& scene, const std::vector<animation::JointMotion>& motion) {
  FastestJoint f;
  for (size_t c = 0; c < motion.size() && c < scene.characters.size(); ++c)
    for (DofGroup g : kChains) {
      const animation::ChainPeak& p = motion[c][size_t(g)];
      if (p.speedJoint < 0 || p.maxSpeed <= f.speed) continue;
      f.speed = p.maxSpeed;
      f.where = scene.characters[c].name + "/" + dofGroupName(g) + "/" + jointName(scene, c, p.speedJoint) +
                " at frame " + std::to_string(p.speedFrame);
    }
  return f;
}

}  // namespace porter::cli
