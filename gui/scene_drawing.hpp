#pragma once
// The drawing of a whole porter::Scene: environment items, the carried object and every character, placed at
// one reduced configuration, plus a translucent ghost of the object at the goal.
#include <osg/Group>
#include <osg/MatrixTransform>
#include <osg/ref_ptr>

#include <memory>
#include <vector>

#include "core/scene.hpp"
#include "gui/character_node.hpp"

namespace porter::gui {

class SceneDrawing {
public:
  /// Draws `scene` (its derived meshes and characters must be loaded: loadScene does it) at scene.start.
  explicit SceneDrawing(const porter::Scene& scene);
  ~SceneDrawing();

  osg::Group* node() const { return root_.get(); }
  /// Moves the object and the characters (at their rest posture) to configuration c; c.bases has one entry
  /// per character. Throws porter::Error when it does not.
  void show(const porter::SceneConfig& c);

private:
  osg::ref_ptr<osg::Group> root_;
  osg::ref_ptr<osg::MatrixTransform> object_;
  std::vector<std::unique_ptr<CharacterNode>> characters_;
  std::vector<porter::VecX> rest_;  ///< rest configuration per character
};

}  // namespace porter::gui
