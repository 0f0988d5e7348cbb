#pragma once
// Standard camera views of a Z-up world and the camera placement that frames a bounding box.
#include <osg/BoundingBox>
#include <osg/Vec3d>

namespace porter::gui {

/// Top looks down -Z with +Y up on screen; Front looks along +Y (X to the right); Side looks along -X
/// (Y to the right); Iso looks from (+1, -1, +1).
enum class StandardView { Top, Front, Side, Iso };

const char* standardViewName(StandardView v);

/// A camera placement: eye and centre in world metres, up a unit vector.
struct CameraPose {
  osg::Vec3d eye, center, up;
};

/// Camera looking at the box's centre from direction `towardsEye` (world, need not be unit), as close as it can
/// be with every corner of the box inside a perspective view of vertical field `fovyDeg` (degrees) and
/// width/height `aspect`, plus a small margin. `up` need not be orthogonal to the view direction.
CameraPose frameBox(const osg::BoundingBox& box, const osg::Vec3d& towardsEye, const osg::Vec3d& up, double fovyDeg,
                    double aspect);

/// The camera of standard view v framing `box`.
CameraPose standardViewPose(StandardView v, const osg::BoundingBox& box, double fovyDeg, double aspect);

}  // namespace porter::gui
