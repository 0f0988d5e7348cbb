#pragma once
// Export of the mannequins' motion to BVH motion-capture files.
//
// One BVH joint per body of the Model, named after the body, with the Model's tree. The BVH joint frames are the
// body frames turned so that they are aligned with the world at the Model's neutral configuration (every joint
// angle 0: a person standing straight, arms and legs hanging): Porter's limb joint frames are rotated (x along
// the limb, z lateral, see scripts/make_characters.py), which a BVH rest pose cannot express. With A_b the world
// rotation of body b at neutral and R_b its world rotation in a frame:
//   BVH frame of b      F_b = R_b A_b^T
//   local rotation      L_b = F_parent^T F_b = A_parent (placement_b.linear() motion_b.linear()) A_b^T
//   rest offset         o_b = A_parent placement_b.translation()   (parent BVH frame = world axes at rest)
// so that the BVH joint positions equal Porter's body origins in every frame. The root has position and rotation
// channels (its rest offset is the standing root position of Character::rest), every other joint three rotation
// channels. Model frames on leaf bodies (grips, toes, heels, eyes) become End Sites.
#include <string>
#include <vector>

#include "animation/animation.hpp"
#include "animation/motion/bvh.hpp"

namespace porter::animation {

/// The motion of scene character `character` (an index into scene.characters and anim.characters) as a clip in
/// Porter's frame (metres, Z up), one clip frame per animation frame. The frame time is the mean step of
/// Animation::times (1 / fps with fewer than two frames); BVH has no other timing. Throws porter::Error when the
/// index is out of range, the character is not loaded, a non-root joint is not rotational (revolute or
/// spherical), or the animation's configurations do not match the model.
Clip mannequinClip(const Scene& scene, const Animation& anim, int character);

/// Writes DIR/<instance name>.bvh for every mannequin of the scene (robots are skipped), creating `dir` if
/// needed, in the file frame and units of `opt` (default: Y up, facing +Z, centimetres). Returns the paths
/// written, in scene order. Throws porter::Error as mannequinClip and writeBvh do.
std::vector<std::string> exportBvh(const Scene& scene, const Animation& anim, const std::string& dir,
                                   const BvhOptions& opt = {});

}  // namespace porter::animation
