#pragma once
// Draggers in the 3D view that place and turn the selected object or character: arrows and a grip disc for a
// translation in the floor plane, a ring for a rotation about the vertical (osgManipulator's geometry). Picking
// is the studio's own (osgManipulator's event handling does not reach the draggers through the embedded
// window): a press casts the view's ray at the draggers, and the drag follows the pointer projected onto the
// horizontal plane of the draggers. A drag is one undoable edit of the current configuration; the draggers
// follow the body when it is moved any other way.
#include <osg/Group>
#include <osg/MatrixTransform>
#include <osg/ref_ptr>
#include <osgManipulator/RotateCylinderDragger>
#include <osgManipulator/Translate2DDragger>

#include <optional>

#include "core/scene.hpp"
#include "gui/scene_tree.hpp"
#include "gui/scene_view.hpp"

namespace porter::gui {

class SceneDocument;

namespace magic {
/// A press this close to the ring (share of its radius, in the draggers' plane) grabs it even off its geometry.
constexpr double kRingPickTolerance = 0.15;
}

class PlacementDraggers : public PointerHandler {
public:
  enum class Handle { None, Translate, Rotate };

  explicit PlacementDraggers(SceneDocument& doc);
  ~PlacementDraggers() override;

  /// The node to add to the view's scene; empty when nothing is attached.
  osg::Group* node() const { return root_.get(); }
  /// Attaches to the object or a character (other parts detach) at the current configuration.
  void attach(const porter::gui::ScenePart& part);
  const ScenePart& attached() const { return part_; }
  /// Places the draggers on the attached body again (after an edit, undo or redo).
  void follow();
  bool dragging() const { return handle_ != Handle::None; }
  /// Hidden draggers are not drawn and grab nothing (while the view shows a frame of the results).
  void setVisible(bool on);
  bool visible() const { return root_->getNodeMask() != 0; }

  /// World position of the draggers' centre (metres) and the ring's radius.
  porter::Vec3 centre() const;
  double ringRadius() const { return ring_; }
  /// The handle a press along `ray` grabs.
  Handle pick(const ViewRay& ray) const;

  // PointerHandler: the view's left button.
  bool press(const ViewRay& ray) override;
  void move(const ViewRay& ray) override;
  void release(const ViewRay& ray) override;

private:
  /// (x, y, heading) of the attached body in `c`, and its height in *z.
  porter::Vec3 planar(const porter::SceneConfig& c, double* z = nullptr) const;
  /// Where `ray` meets the horizontal plane of the draggers; none when it runs along it or away from it.
  std::optional<osg::Vec3d> onPlane(const ViewRay& ray) const;

  SceneDocument& doc_;
  ScenePart part_;
  osg::ref_ptr<osg::Group> root_;
  osg::ref_ptr<osg::MatrixTransform> translateFrame_, rotateFrame_;  ///< place each dragger's own frame
  osg::ref_ptr<osgManipulator::Translate2DDragger> translate_;
  osg::ref_ptr<osgManipulator::RotateCylinderDragger> rotate_;
  double ring_ = 0;
  Handle handle_ = Handle::None;
  osg::Vec3d pressPoint_;  ///< on the plane, at the press
  porter::SceneConfig startConfig_;
};

}  // namespace porter::gui
