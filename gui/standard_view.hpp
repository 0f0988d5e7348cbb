#pragma once
// Standard camera views of a Z-up world and the camera placement that frames a bounding sphere.
#include <osg/BoundingSphere>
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

/// Camera on the line through the sphere's centre along `towardsEye` (world, need not be unit), far enough
/// that the sphere fits a perspective view of vertical field `fovyDeg` (degrees) and width/height `aspect`.
CameraPose frameSphere(const osg::BoundingSphere& sphere, const osg::Vec3d& towardsEye, const osg::Vec3d& up,
                       double fovyDeg, double aspect);

/// The camera of standard view v framing `sphere`.
CameraPose standardViewPose(StandardView v, const osg::BoundingSphere& sphere, double fovyDeg, double aspect);

}  // namespace porter::gui
