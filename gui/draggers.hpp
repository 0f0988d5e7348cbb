#pragma once
// Draggers in the 3D view (osgManipulator) that place and turn the selected object or character: a 2D
// translation in the floor plane and a rotation about the vertical. A drag is one undoable edit of the current
// configuration; the draggers follow the body when it is moved any other way.
#include <osg/Group>
#include <osg/MatrixTransform>
#include <osg/ref_ptr>
#include <osgManipulator/RotateCylinderDragger>
#include <osgManipulator/Translate2DDragger>

#include "core/scene.hpp"
#include "gui/scene_tree.hpp"

namespace porter::gui {

class SceneDocument;

class PlacementDraggers {
public:
  explicit PlacementDraggers(SceneDocument& doc);
  ~PlacementDraggers();

  /// The node to add to the view's scene; empty when nothing is attached.
  osg::Group* node() const { return root_.get(); }
  /// Attaches to the object or a character (other parts detach) at the current configuration.
  void attach(const porter::gui::ScenePart& part);
  const ScenePart& attached() const { return part_; }
  /// Places the draggers on the attached body again (after an edit, undo or redo); ignored during a drag.
  void follow();
  bool dragging() const { return dragging_; }

  osgManipulator::Translate2DDragger* translateDragger() const { return translate_.get(); }
  osgManipulator::RotateCylinderDragger* rotateDragger() const { return rotate_.get(); }
  /// World position of the draggers' centre (metres).
  porter::Vec3 centre() const;

  /// Called by the draggers' callback: a drag started, moved, ended.
  void dragStarted();
  void dragMoved(bool rotating);
  void dragFinished();

private:
  /// (x, y, heading, z) of the attached body in `c`.
  porter::Vec3 planar(const porter::SceneConfig& c, double* z = nullptr) const;

  SceneDocument& doc_;
  ScenePart part_;
  osg::ref_ptr<osg::Group> root_;
  osg::ref_ptr<osg::MatrixTransform> translateFrame_, rotateFrame_;  ///< place each dragger's own frame
  osg::ref_ptr<osgManipulator::Translate2DDragger> translate_;
  osg::ref_ptr<osgManipulator::RotateCylinderDragger> rotate_;
  bool dragging_ = false;
  porter::SceneConfig startConfig_;
};

}  // namespace porter::gui
