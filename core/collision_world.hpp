#pragma once
// Collision queries through Bullet. The environment is static (BVH triangle meshes); bodies and the carried
// object are movable groups of shapes. Bullet types never leave collision_world.cpp.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/mesh.hpp"

namespace porter {

/// Handle of a movable group (one rigid body of a character, a locomotion box, the carried object).
using GroupId = int;

struct Contact {
  GroupId a = -1, b = -1;  ///< b == kEnvironment for a contact with the environment
  double depth = 0;        ///< penetration depth, metres (>= 0)
  Vec3 point = Vec3::Zero();
};

class CollisionWorld {
public:
  static constexpr GroupId kEnvironment = -2;

  CollisionWorld();
  ~CollisionWorld();
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  /// Adds a static environment mesh, placed by pose. Call finalize() (or let the first query do it) after the
  /// last one.
  void addStatic(const TriangleMesh& mesh, const Pose& pose = Pose::Identity(), const std::string& name = "");
  /// Builds the BVH of all static meshes added so far.
  void finalize();
  /// Uses the environment of `from` (finalized first) instead of one of its own: the BVH is shared, not copied
  /// or rebuilt (the planner's world lends a scene's 150 k triangles to the animation's). Only on a world with no
  /// statics yet, and none may be added after.
  void shareEnvironment(CollisionWorld& from);
  std::size_t staticPolygonCount() const;

  /// Adds a movable group made of shapes (primitives are exact; Kind::Mesh shapes keep their concave shape).
  GroupId addGroup(const std::vector<Shape>& shapes, const std::string& name = "");
  int numGroups() const;
  const std::string& groupName(GroupId g) const;
  void setPose(GroupId g, const Pose& pose);
  const Pose& pose(GroupId g) const;
  /// A disabled group takes part in no query.
  void setEnabled(GroupId g, bool on);

  /// Never test this pair (adjacent links, a hand and the object it holds).
  void ignorePair(GroupId a, GroupId b);
  bool pairIgnored(GroupId a, GroupId b) const;

  /// Boolean queries; each call adds one to checkCount(). They stop at the first contact.
  bool collidesWithEnvironment(GroupId g);
  bool collides(GroupId a, GroupId b);
  /// Any contact of any group in `groups` with the environment or with any group in `others` (pairs inside
  /// `groups` are also tested when `selfToo`); ignored pairs skipped. Without `withEnvironment`, only the
  /// pairs of groups (for a caller that has just tested each group against the environment).
  bool anyCollision(const std::vector<GroupId>& groups, const std::vector<GroupId>& others, bool selfToo = false,
                    bool withEnvironment = true);

  /// Every contact (deeper than `margin`) among the enabled groups and with the environment; one check.
  std::vector<Contact> allContacts(double margin = 0.0);

  /// Changes whenever what a query can answer changes other than by setPose (statics, groups, enabling,
  /// ignored pairs): callers that cache answers per configuration drop them when it moves.
  std::uint64_t revision() const { return revision_; }

  /// Number of boolean or contact queries made since construction or the last resetCount().
  std::uint64_t checkCount() const { return checks_; }
  void resetCount() { checks_ = 0; }

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::uint64_t checks_ = 0;
  std::uint64_t revision_ = 0;
};

}  // namespace porter
