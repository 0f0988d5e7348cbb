#pragma once
// The full-body collision world of stages II–III: the environment, every rigid body of every character and the
// carried object, with the pairs that can never matter filtered out (adjacent links, pairs already touching in
// the character's rest pose, and each grasping hand with the object it holds). A scene's BVH of 150 k triangles
// takes 200 ms to build: the pipeline borrows the planner's, built with the scene.
#include <memory>
#include <vector>

#include "animation/animation.hpp"
#include "core/collision_world.hpp"

namespace porter::animation {

/// The behaviour chain a body belongs to (§4.2); the object counts with the grasp chain (§5.3).
using Chain = DofGroup;

/// Throws porter::Error when the body holding a grasp frame sits more than 2 mm inside the object at that grasp
/// (it is rigid with the object while the grasp holds, so this is the scene's to fix). BodyWorld leaves that body
/// out against the object, and checks this first.
void checkHoldingBodies(const Scene& scene);

class BodyWorld {
public:
  /// scene: with assets loaded; kept by reference. The whole environment.
  explicit BodyWorld(const Scene& scene);
  /// The whole environment, shared with `environment` (a world holding exactly the scene's environment, built
  /// already: the planner's), so nothing is built here.
  BodyWorld(const Scene& scene, CollisionWorld& environment);
  ~BodyWorld();

  /// Places character c at configuration q (size model.nq()). Place bodies and the object through this class
  /// only: a pose set on a group through world() directly is not seen (a body whose joints keep their values
  /// stays where the last placement put it, and queries cull by the bounds of the last placement).
  void placeCharacter(int c, const VecX& q);
  /// The same for a q that differs from frame k of `near` in a few joints only (tuning's blends): each frame's
  /// placement is remembered, so coming back to a frame moves those joints only, not the whole body.
  void placeCharacter(int c, const VecX& q, const Animation& near, int k);
  void placeObject(const Pose& pose);
  /// Places everything as at frame k of the animation (placements remembered per frame, as above).
  void placeFrame(const Animation& anim, int k);

  /// Group of body b of character c, and of the object.
  GroupId group(int c, int b) const { return groups_[c][b]; }
  GroupId objectGroup() const { return object_; }
  int numCharacters() const { return static_cast<int>(groups_.size()); }
  int numBodies(int c) const { return static_cast<int>(groups_[c].size()); }
  Chain chainOf(int c, int b) const;

  /// True when any body of character c in `chain` collides with anything (environment, other characters, the
  /// object, its own non-adjacent bodies). The chain's bodies as placed now.
  bool chainCollides(int c, Chain chain);
  /// True when any body of character c collides with anything (what chainCollides asks of each chain, all
  /// chains at once: false means false for every chain).
  bool characterCollides(int c) { return bodiesCollide(c, allBodies_[c]); }
  /// Bodies of character c in the given chain.
  const std::vector<int>& chainBodies(int c, Chain chain) const;
  /// True when any of the given bodies of character c collides with anything (each other too) but the bodies of c
  /// in `except` (TUNING asks this of one arm, or of the spine leaving its own arms to the grasp chain). The
  /// bodies as placed now.
  bool bodiesCollide(int c, const std::vector<int>& bodies, const std::vector<int>& except = {});

  const Scene& scene() const { return scene_; }

  CollisionWorld& world() { return *world_; }
  std::uint64_t checks() const { return world_->checkCount(); }

private:
  struct Box {
    Vec3 centre = Vec3::Zero(), half = Vec3::Zero();  ///< in the body (object) frame
    bool none = true;                                   ///< no collision shape
  };
  // What a character was last placed at (empty q: not yet), for moving only what changes.
  struct Placement {
    VecX q;
    Data data;
    std::vector<char> moved;      // per joint, in the last placement
    std::vector<int> movedJoints;  // the same as a list
  };
  BodyWorld(const Scene& scene, CollisionWorld* environment);
  // Places character c at q from its current placement, moving the joints that differ (every body's pose set
  // again when everyBody: the placement was just copied from another frame's).
  void moveJoints(int c, const VecX& q, bool everyBody);
  // Sets the world pose and bounds of character c's bodies that moved in its last placement.
  void poseBodies(int c);
  Box boundsOf(const std::vector<Shape>& shapes) const;
  // Group g's world bounds from its shapes' local box placed at pose.
  void setBox(GroupId g, const Box& box, const Pose& pose);

  const Scene& scene_;
  std::unique_ptr<CollisionWorld> world_;
  std::vector<std::vector<GroupId>> groups_;
  std::vector<std::vector<std::vector<int>>> chainBodies_;  // [c][chain][i]
  std::vector<std::vector<int>> upperBodies_;                // [c]: the spine's and the arms' bodies
  std::vector<std::vector<int>> allBodies_;                 // [c]: 0 .. numBodies - 1
  std::vector<GroupId> everything_;
  GroupId object_ = -1;
  std::vector<std::vector<Box>> bodyBoxes_;  // [c][b]: each body's collision shapes' bounds
  Box objectBox_;
  std::vector<Placement> placed_;
  std::vector<std::vector<std::unique_ptr<Placement>>> frames_;  // [c][frame]: that frame's placement, when known
  std::vector<std::pair<Vec3, Vec3>> groupBox_;  // per group: world bounds where it was last placed
  std::vector<char> skip_;                       // per group: scratch of bodiesCollide
  std::vector<GroupId> mine_, others_;
};

}  // namespace porter::animation
