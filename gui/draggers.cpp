#include "gui/draggers.hpp"

#include <osg/BlendFunc>
#include <osg/Geode>
#include <osg/ShapeDrawable>
#include <osgUtil/IntersectionVisitor>
#include <osgUtil/LineSegmentIntersector>

#include <algorithm>
#include <cmath>

#include "gui/scene_document.hpp"

namespace porter::gui {

namespace {

// Sizes of the draggers around a body (metres): the translation arrows inside the rotation ring.
constexpr double kCharacterRing = 0.6;
constexpr double kObjectRingMargin = 0.15;
constexpr double kArrowShare = 0.45;
// Drawn above everything else, so that a dragger inside a body can still be seen and grabbed.
constexpr int kOnTopBin = 100;

void drawOnTop(osg::Node* n) {
  osg::StateSet* ss = n->getOrCreateStateSet();
  ss->setMode(GL_DEPTH_TEST, osg::StateAttribute::OFF);
  ss->setRenderBinDetails(kOnTopBin, "RenderBin");
}

bool onPath(const osg::NodePath& path, const osg::Node* n) { return std::find(path.begin(), path.end(), n) != path.end(); }

}  // namespace

PlacementDraggers::PlacementDraggers(SceneDocument& doc)
    : doc_(doc),
      root_(new osg::Group),
      translateFrame_(new osg::MatrixTransform),
      rotateFrame_(new osg::MatrixTransform),
      translate_(new osgManipulator::Translate2DDragger(osg::Plane(0, 0, 1, 0))),  // the floor plane
      rotate_(new osgManipulator::RotateCylinderDragger) {
  root_->setName("placement draggers");
  translate_->setupDefaultGeometry();
  rotate_->setupDefaultGeometry();
  // The default arrows are thin to hit; a translucent disc between them is the grip.
  osg::ref_ptr<osg::Geode> grip = new osg::Geode;
  osg::ref_ptr<osg::ShapeDrawable> disc = new osg::ShapeDrawable(new osg::Cylinder(osg::Vec3(0, 0, 0), 0.3f, 0.02f));
  disc->setColor(osg::Vec4(1.f, 1.f, 0.2f, 0.45f));
  grip->addDrawable(disc);
  grip->getOrCreateStateSet()->setAttributeAndModes(new osg::BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA));
  translate_->addChild(grip);
  for (osgManipulator::Dragger* d : {static_cast<osgManipulator::Dragger*>(translate_.get()),
                                     static_cast<osgManipulator::Dragger*>(rotate_.get())}) {
    d->setHandleEvents(false);  // press(), move() and release() drive the drag
    drawOnTop(d);
  }
  translateFrame_->addChild(translate_);
  rotateFrame_->addChild(rotate_);
}

PlacementDraggers::~PlacementDraggers() = default;

porter::Vec3 PlacementDraggers::planar(const porter::SceneConfig& c, double* z) const {
  if (part_.kind == ScenePart::Kind::Character) {
    if (z) *z = 0;
    return c.bases.at(part_.index);
  }
  if (z) *z = c.object.position.z();
  return {c.object.position.x(), c.object.position.y(), c.object.yaw};
}

void PlacementDraggers::attach(const ScenePart& part) {
  root_->removeChildren(0, root_->getNumChildren());
  handle_ = Handle::None;
  const bool movable = part.kind == ScenePart::Kind::Object ||
                       (part.kind == ScenePart::Kind::Character && part.index >= 0 &&
                        part.index < static_cast<int>(doc_.scene().characters.size()));
  part_ = movable ? part : ScenePart{};
  if (!movable) return;
  root_->addChild(translateFrame_);
  root_->addChild(rotateFrame_);
  follow();
}

void PlacementDraggers::follow() {
  if (part_.kind == ScenePart::Kind::None) return;
  double z = 0;
  const porter::Vec3 p = planar(doc_.current(), &z);
  ring_ = kCharacterRing;
  if (part_.kind == ScenePart::Kind::Object && doc_.scene().object.mesh) {
    const auto [lo, hi] = doc_.scene().object.mesh->bounds();
    ring_ = 0.5 * (hi - lo).head<2>().norm() + kObjectRingMargin;
  }
  const osg::Matrixd at = osg::Matrixd::rotate(p.z(), osg::Vec3d(0, 0, 1)) * osg::Matrixd::translate(p.x(), p.y(), z);
  // The default arrows span [-0.5, 0.5].
  const double arrows = 2 * ring_ * kArrowShare;
  translateFrame_->setMatrix(osg::Matrixd::scale(arrows, arrows, arrows) * at);
  rotateFrame_->setMatrix(osg::Matrixd::scale(ring_, ring_, 0.05 * ring_) * at);
}

porter::Vec3 PlacementDraggers::centre() const {
  const osg::Vec3d t = translateFrame_->getMatrix().getTrans();
  return {t.x(), t.y(), t.z()};
}

std::optional<osg::Vec3d> PlacementDraggers::onPlane(const ViewRay& ray) const {
  const osg::Vec3d d = ray.to - ray.from;
  const double z = centre().z();
  if (std::abs(d.z()) < 1e-9) return std::nullopt;
  const double t = (z - ray.from.z()) / d.z();
  if (t < 0) return std::nullopt;
  return ray.from + d * t;
}

void PlacementDraggers::setVisible(bool on) {
  root_->setNodeMask(on ? ~0u : 0u);
  if (!on) handle_ = Handle::None;
}

PlacementDraggers::Handle PlacementDraggers::pick(const ViewRay& ray) const {
  if (part_.kind == ScenePart::Kind::None || !visible()) return Handle::None;
  // The geometry first: the nearest dragger part the ray passes through.
  osg::ref_ptr<osgUtil::LineSegmentIntersector> hits = new osgUtil::LineSegmentIntersector(ray.from, ray.to);
  osgUtil::IntersectionVisitor visitor(hits.get());
  root_->accept(visitor);
  for (const osgUtil::LineSegmentIntersector::Intersection& h : hits->getIntersections()) {
    if (onPath(h.nodePath, translate_.get())) return Handle::Translate;
    if (onPath(h.nodePath, rotate_.get())) return Handle::Rotate;
  }
  // Then the drawn shapes in the plane, forgiving the thin arrows and ring.
  const std::optional<osg::Vec3d> q = onPlane(ray);
  if (!q) return Handle::None;
  const porter::Vec3 c = centre();
  const double r = std::hypot(q->x() - c.x(), q->y() - c.y());
  if (r <= ring_ * kArrowShare) return Handle::Translate;
  if (std::abs(r - ring_) <= magic::kRingPickTolerance * ring_) return Handle::Rotate;
  return Handle::None;
}

bool PlacementDraggers::press(const ViewRay& ray) {
  const Handle h = pick(ray);
  const std::optional<osg::Vec3d> q = onPlane(ray);
  if (h == Handle::None || !q) return false;
  handle_ = h;
  pressPoint_ = *q;
  startConfig_ = doc_.current();
  doc_.endMerge();  // the drag is a step of its own
  return true;
}

void PlacementDraggers::move(const ViewRay& ray) {
  if (handle_ == Handle::None || part_.kind == ScenePart::Kind::None) return;
  const std::optional<osg::Vec3d> q = onPlane(ray);
  if (!q) return;
  double z = 0;
  const porter::Vec3 start = planar(startConfig_, &z);
  porter::Vec3 p = start;
  if (handle_ == Handle::Rotate) {
    // The angle the pointer swept about the body's vertical axis.
    const double a0 = std::atan2(pressPoint_.y() - start.y(), pressPoint_.x() - start.x());
    const double a1 = std::atan2(q->y() - start.y(), q->x() - start.x());
    p.z() = porter::wrapAngle(start.z() + a1 - a0);
  } else {
    p.x() += q->x() - pressPoint_.x();
    p.y() += q->y() - pressPoint_.y();
  }
  if (p == planar(doc_.current())) return;  // no step for a click without a move
  porter::SceneConfig c = startConfig_;
  if (part_.kind == ScenePart::Kind::Character) {
    c.bases[part_.index] = p;
  } else {
    c.object.position.x() = p.x();
    c.object.position.y() = p.y();
    c.object.yaw = p.z();
  }
  doc_.setCurrent(c, handle_ == Handle::Rotate ? QObject::tr("Turn with the dragger") : QObject::tr("Move with the dragger"),
                  true);
}

void PlacementDraggers::release(const ViewRay& ray) {
  if (handle_ == Handle::None) return;
  move(ray);
  handle_ = Handle::None;
  doc_.endMerge();
  follow();
}

}  // namespace porter::gui
