#pragma once
// A small scene built in code for the export tests: two environment boxes, a box object, a mannequin and a
// mobile manipulator, and an animation of a few frames in which every joint moves.
#include <memory>

#include "animation/animation.hpp"
#include "core/character.hpp"
#include "core/scene.hpp"

namespace porter::testing {

inline Scene exportTestScene() {
  Scene s;
  s.name = "export test";
  auto item = [&](const std::string& name, const Vec3& half, const Pose& pose) {
    EnvironmentItem e;
    e.name = name;
    e.pose = pose;
    e.shapes.push_back(Primitive::box(half));
    e.mesh = std::make_shared<const TriangleMesh>(primitiveMesh(e.shapes.front()));
    s.environment.push_back(std::move(e));
  };
  item("floor", Vec3(4, 4, 0.01), makePose(Vec3(0, 0, -0.01)));
  item("table", Vec3(0.6, 0.4, 0.37), makePose(Vec3(2, 1, 0.37), 0, 0, 0.3));

  s.object.name = "box";
  s.object.shapes.push_back(Primitive::box(Vec3(0.3, 0.2, 0.15)));
  auto om = std::make_shared<TriangleMesh>();
  for (Shape& sh : primitiveShapes(s.object.shapes.front())) {
    om->append(*sh.mesh, sh.offset);
    s.object.collisionShapes.push_back(std::move(sh));
  }
  s.object.mesh = om;

  CharacterInstance man{"alice", "mannequin", 0, std::make_shared<const Character>(loadBuiltinCharacter("mannequin")), ""};
  CharacterInstance robot{"r2", "mobile_manipulator", 0,
                          std::make_shared<const Character>(loadBuiltinCharacter("mobile_manipulator")), ""};
  s.characters = {man, robot};
  return s;
}

/// n frames at 25 fps: each character goes from its rest pose to a random configuration within limits while
/// its root travels and turns; the object rises and turns.
inline animation::Animation exportTestAnimation(const Scene& s, int n = 6, std::uint64_t seed = 7) {
  animation::Animation a;
  a.fps = 25;
  Rng rng(seed);
  for (const CharacterInstance& ci : s.characters) {
    const Model& m = ci.character->model;
    VecX target = m.sample(rng);
    const VecX start = ci.character->rest;
    // Keep the root near the start so that positions stay readable; the sample gives the orientation.
    target.head(2) = start.head(2) + Vec3(1.5, -0.5, 0).head(2);
    if (m.joint(0).type == JointType::FreeFlyer) target[2] = start[2] + 0.05;
    std::vector<VecX> frames;
    for (int k = 0; k < n; ++k) frames.push_back(m.interpolate(start, target, n > 1 ? double(k) / (n - 1) : 0));
    a.characters.push_back(std::move(frames));
  }
  for (int k = 0; k < n; ++k) {
    a.times.push_back(k / a.fps);
    a.object.push_back(makePose(Vec3(1 + 0.1 * k, 0.5, 0.9 + 0.02 * k), 0.05 * k, -0.03 * k, 0.4 * k));
    a.segment.push_back(0);
  }
  return a;
}

}  // namespace porter::testing
