#include "gui/draggers.hpp"

#include <osg/BlendFunc>
#include <osg/Geode>
#include <osg/ShapeDrawable>
#include <osgManipulator/Command>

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

class Callback : public osgManipulator::DraggerCallback {
public:
  Callback(PlacementDraggers& owner, bool rotating) : owner_(owner), rotating_(rotating) {}
  bool receive(const osgManipulator::MotionCommand& command) override {
    switch (command.getStage()) {
      case osgManipulator::MotionCommand::START: owner_.dragStarted(); break;
      case osgManipulator::MotionCommand::MOVE: owner_.dragMoved(rotating_); break;
      case osgManipulator::MotionCommand::FINISH: owner_.dragFinished(); break;
      default: break;
    }
    return true;
  }

private:
  PlacementDraggers& owner_;
  bool rotating_;
};

void drawOnTop(osg::Node* n) {
  osg::StateSet* ss = n->getOrCreateStateSet();
  ss->setMode(GL_DEPTH_TEST, osg::StateAttribute::OFF);
  ss->setRenderBinDetails(kOnTopBin, "RenderBin");
}

double yawOfRows(const osg::Matrixd& m) { return std::atan2(m(0, 1), m(0, 0)); }  // image of X, row vectors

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
    d->setHandleEvents(true);  // the dragger marks its events handled; the camera ignores those
    drawOnTop(d);
  }
  translate_->addDraggerCallback(new Callback(*this, false));
  rotate_->addDraggerCallback(new Callback(*this, true));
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
  dragging_ = false;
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
  if (dragging_ || part_.kind == ScenePart::Kind::None) return;
  double z = 0;
  const porter::Vec3 p = planar(doc_.current(), &z);
  double ring = kCharacterRing;
  if (part_.kind == ScenePart::Kind::Object && doc_.scene().object.mesh) {
    const auto [lo, hi] = doc_.scene().object.mesh->bounds();
    ring = 0.5 * (hi - lo).head<2>().norm() + kObjectRingMargin;
  }
  const osg::Matrixd at = osg::Matrixd::rotate(p.z(), osg::Vec3d(0, 0, 1)) * osg::Matrixd::translate(p.x(), p.y(), z);
  // The default arrows span [-0.5, 0.5].
  const double arrows = 2 * ring * kArrowShare;
  translateFrame_->setMatrix(osg::Matrixd::scale(arrows, arrows, arrows) * at);
  rotateFrame_->setMatrix(osg::Matrixd::scale(ring, ring, 0.05 * ring) * at);
  translate_->setMatrix(osg::Matrixd::identity());
  rotate_->setMatrix(osg::Matrixd::identity());
}

porter::Vec3 PlacementDraggers::centre() const {
  const osg::Vec3d t = (translate_->getMatrix() * translateFrame_->getMatrix()).getTrans();
  return {t.x(), t.y(), t.z()};
}

void PlacementDraggers::dragStarted() {
  dragging_ = true;
  startConfig_ = doc_.current();
  doc_.endMerge();  // the drag is a step of its own
}

void PlacementDraggers::dragMoved(bool rotating) {
  if (!dragging_ || part_.kind == ScenePart::Kind::None) return;
  porter::SceneConfig c = startConfig_;
  const porter::Vec3 start = planar(startConfig_);
  porter::Vec3 p = start;
  if (rotating) {
    p.z() = porter::wrapAngle(start.z() + yawOfRows(rotate_->getMatrix()));
  } else {
    const porter::Vec3 w = centre();
    p.x() = w.x();
    p.y() = w.y();
  }
  if (part_.kind == ScenePart::Kind::Character) {
    c.bases[part_.index] = p;
  } else {
    c.object.position.x() = p.x();
    c.object.position.y() = p.y();
    c.object.yaw = p.z();
  }
  doc_.setCurrent(c, rotating ? QObject::tr("Turn with the dragger") : QObject::tr("Move with the dragger"), true);
}

void PlacementDraggers::dragFinished() {
  dragging_ = false;
  doc_.endMerge();
  follow();
}

}  // namespace porter::gui
