#include "animation/animation.hpp"

#include "core/kinematics.hpp"

namespace porter::animation {

std::vector<Pose> bodyPoses(const Scene& scene, const Animation& anim, int c, int k) {
  const Model& m = scene.characters.at(c).character->model;
  Data d(m);
  forwardKinematics(m, d, anim.characters.at(c).at(k));
  return d.bodyPoses;
}

}  // namespace porter::animation
