#include "gui/standard_view.hpp"

#include <algorithm>
#include <cmath>

namespace porter::gui {

namespace {
// Leaves a little air around the framed sphere.
constexpr double kFrameMargin = 1.1;
// A sphere of zero radius (a single point) still gets a usable distance.
constexpr double kMinRadius = 0.5;
}  // namespace

const char* standardViewName(StandardView v) {
  switch (v) {
    case StandardView::Top: return "top";
    case StandardView::Front: return "front";
    case StandardView::Side: return "side";
    case StandardView::Iso: return "iso";
  }
  return "?";
}

CameraPose frameSphere(const osg::BoundingSphere& sphere, const osg::Vec3d& towardsEye, const osg::Vec3d& up,
                       double fovyDeg, double aspect) {
  const double radius = std::max(static_cast<double>(sphere.radius()), kMinRadius);
  const double halfFovy = 0.5 * fovyDeg * M_PI / 180.0;
  const double halfFovx = std::atan(std::tan(halfFovy) * std::max(aspect, 1e-3));
  const double distance = kFrameMargin * radius / std::sin(std::min(halfFovy, halfFovx));
  osg::Vec3d dir = towardsEye;
  dir.normalize();
  osg::Vec3d u = up;
  u.normalize();
  const osg::Vec3d center = sphere.center();
  return {center + dir * distance, center, u};
}

CameraPose standardViewPose(StandardView v, const osg::BoundingSphere& sphere, double fovyDeg, double aspect) {
  switch (v) {
    case StandardView::Top: return frameSphere(sphere, {0, 0, 1}, {0, 1, 0}, fovyDeg, aspect);
    case StandardView::Front: return frameSphere(sphere, {0, -1, 0}, {0, 0, 1}, fovyDeg, aspect);
    case StandardView::Side: return frameSphere(sphere, {1, 0, 0}, {0, 0, 1}, fovyDeg, aspect);
    case StandardView::Iso: break;
  }
  // Up made orthogonal to the view direction so a CameraPose is always a proper camera frame.
  const osg::Vec3d dir(1, -1, 1);
  osg::Vec3d up = osg::Vec3d(0, 0, 1) - dir * ((osg::Vec3d(0, 0, 1) * dir) / dir.length2());
  return frameSphere(sphere, dir, up, fovyDeg, aspect);
}

}  // namespace porter::gui
