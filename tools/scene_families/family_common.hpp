#pragma once
// What the four families share: the carrying groups (layouts taken from the shipped scenes' grasps and stances),
// walls and floors from boxes, the turning test of a rigid footprint at a corner, and the final check.
#include <limits>
#include <string>
#include <vector>

#include "core/math.hpp"
#include "tools/scene_families/scene_families.hpp"

namespace porter::generators {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// A carrier of a group: its base (x, y, heading) in the object frame.
struct CarrierPlace {
  std::string name, type;
  double height = 0;
  Vec3 inObject = Vec3::Zero();
};

/// A carrying group: the object, its grasps, the carriers' places, the object's height, and its footprint (the
/// object's and the locomotion bounds' extent in the object frame, x along the way it walks).
struct Group {
  std::string layout;
  CarriedObject object;
  std::vector<CarrierPlace> carriers;
  double z = 1.1;
  Vec2 lo = Vec2::Zero(), hi = Vec2::Zero();
  double length() const { return hi.x() - lo.x(); }
  double width() const { return hi.y() - lo.y(); }
  Vec2 centre() const { return (lo + hi) / 2; }
};

struct GroupLimits {
  int minCarriers = 1, maxCarriers = 4;
  double maxWidth = std::numeric_limits<double>::infinity();  ///< metres of footprint
};

/// Draws a group (count of carriers, then a layout with that count, then the object's size) whose footprint is
/// at most limits.maxWidth wide. Throws porter::Error when no layout fits the limits.
Group drawGroup(Rng& rng, const GroupLimits& limits);

/// The group's configuration with its footprint centred at `centre` (world, metres), walking towards `yaw`.
SceneConfig placeGroup(const Group& g, const Vec2& centre, double yaw);
/// Puts the group into the scene: object, characters, start and goal.
void addGroup(Scene& s, const Group& g, const Vec2& startCentre, double startYaw, const Vec2& goalCentre,
              double goalYaw);

/// The longest rectangle of width w that turns a right-angled corner from a corridor of width a into one of
/// width b (the ladder-around-a-corner bound, min over the angle of (a cos t + b sin t - w) / (sin t cos t));
/// 0 when w >= min(a, b).
double longestTurning(double a, double b, double w);

/// An axis-aligned rectangle on the floor.
struct Rect {
  Vec2 lo, hi;
  bool overlaps(const Rect& o, double gap = 0) const {
    return lo.x() < o.hi.x() + gap && o.lo.x() < hi.x() + gap && lo.y() < o.hi.y() + gap && o.lo.y() < hi.y() + gap;
  }
  Rect grown(double d) const { return {lo - Vec2(d, d), hi + Vec2(d, d)}; }
};

/// Adds an environment item made of one box between two corners (world frame).
void addBox(Scene& s, const std::string& name, const Vec3& lo, const Vec3& hi);
/// A floor slab (top 1 cm below z = 0, as in the shipped scenes) under a rectangle.
void addFloor(Scene& s, const std::string& name, const Rect& r);
/// A wall of thickness t along the segment a -> b, on the side of the outward normal n (unit, horizontal), from the
/// floor to `height`, lengthened by ext0 before a and ext1 after b.
void addWall(Scene& s, const std::string& name, const Vec2& a, const Vec2& b, const Vec2& n, double t, double height,
             double ext0 = 0, double ext1 = 0);

/// Common end of every family: loads the assets, checks start and goal with checkConfiguration and with the
/// planner's own validity test (the pipeline's grasp filter included). Returns the reasons (empty when valid).
std::vector<std::string> checkStartAndGoal(Scene& s);

/// Writes the family, layout, footprint and margins into the scene's name and description.
void describe(GeneratedScene& g, std::uint64_t seed, const std::string& what);

/// Rounds to the centimetre (dimensions of generated geometry).
double cm(double v);

/// The families.
GeneratedScene generateCorridor(Rng& rng);
GeneratedScene generateAisle(Rng& rng);
GeneratedScene generateRoom(Rng& rng);
GeneratedScene generateCourt(Rng& rng);

}  // namespace porter::generators
