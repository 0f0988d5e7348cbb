#include "gui/standard_view.hpp"

#include <algorithm>
#include <cmath>

namespace porter::gui {

namespace {
// Leaves a little air around the framed box.
constexpr double kFrameMargin = 1.08;
// A box of zero size (a single point) is framed as this much around it, metres.
constexpr double kMinHalfSize = 0.25;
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

CameraPose frameBox(const osg::BoundingBox& box, const osg::Vec3d& towardsEye, const osg::Vec3d& up, double fovyDeg,
                    double aspect) {
  osg::Vec3d back = towardsEye;  // from the centre towards the eye
  back.normalize();
  osg::Vec3d right = up ^ back;  // eye frame: right, upward, back (right-handed)
  right.normalize();
  const osg::Vec3d upward = back ^ right;

  const osg::Vec3d center = box.center();
  const osg::Vec3d half = osg::Vec3d(std::max<double>(0.5 * (box.xMax() - box.xMin()), kMinHalfSize),
                                     std::max<double>(0.5 * (box.yMax() - box.yMin()), kMinHalfSize),
                                     std::max<double>(0.5 * (box.zMax() - box.zMin()), kMinHalfSize));
  const double tanY = std::tan(0.5 * fovyDeg * M_PI / 180.0);
  const double tanX = tanY * std::max(aspect, 1e-3);
  // A corner c (relative to the centre) is in view from distance d when |c.right| <= tanX (d - c.back) and
  // |c.upward| <= tanY (d - c.back); the nearest such d over all corners frames the box.
  double distance = 0;
  for (int i = 0; i < 8; ++i) {
    const osg::Vec3d c((i & 1) ? half.x() : -half.x(), (i & 2) ? half.y() : -half.y(), (i & 4) ? half.z() : -half.z());
    distance = std::max(distance, c * back + std::abs(c * right) / tanX);
    distance = std::max(distance, c * back + std::abs(c * upward) / tanY);
  }
  return {center + back * (kFrameMargin * distance), center, upward};
}

CameraPose standardViewPose(StandardView v, const osg::BoundingBox& box, double fovyDeg, double aspect) {
  switch (v) {
    case StandardView::Top: return frameBox(box, {0, 0, 1}, {0, 1, 0}, fovyDeg, aspect);
    case StandardView::Front: return frameBox(box, {0, -1, 0}, {0, 0, 1}, fovyDeg, aspect);
    case StandardView::Side: return frameBox(box, {1, 0, 0}, {0, 0, 1}, fovyDeg, aspect);
    case StandardView::Iso: break;
  }
  return frameBox(box, {1, -1, 1}, {0, 0, 1}, fovyDeg, aspect);
}

}  // namespace porter::gui
