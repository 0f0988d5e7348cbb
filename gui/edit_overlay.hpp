#pragma once
// What the studio draws over a scene while it is edited: bodies in collision tinted red, and the arms'
// reachable shells (§3.1.3: two concentric spheres cut by a cone) as translucent volumes.
#include <osg/Group>
#include <osg/Node>
#include <osg/ref_ptr>

#include <vector>

#include "core/mesh.hpp"
#include "planner/cooperative_space.hpp"

namespace porter::gui {

/// Colour of a body in collision (RGBA in [0, 1]).
osg::Vec4 collisionTintColour();

/// Draws `node` in collisionTintColour() (true) or in its own colours again (false).
void setCollisionTint(osg::Node* node, bool on);
bool hasCollisionTint(const osg::Node* node);

/// The closed surface of one shell: outer and inner caps within the cone, joined by the cone's side.
/// `segments` around the axis; the cap is cut in segments / 3 bands.
porter::TriangleMesh shellMesh(const porter::planner::WorldShell& shell, int segments = 32);

/// Every shell as one translucent volume, one colour per character.
osg::ref_ptr<osg::Group> shellsNode(const std::vector<porter::planner::WorldShell>& shells);

}  // namespace porter::gui
