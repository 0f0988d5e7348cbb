#pragma once
// Draws one porter::Model: a MatrixTransform per body, placed by forward kinematics, holding the body's
// visual shapes (their `mesh` tessellation, placed by `offset` in the body frame).
#include <osg/Group>
#include <osg/MatrixTransform>
#include <osg/Vec4>
#include <osg/ref_ptr>

#include <vector>

#include "core/model.hpp"

namespace porter::gui {

class CharacterNode {
public:
  /// Builds the drawing of `model` (copied; the node stays valid whatever happens to the caller's model) in one
  /// colour (RGBA in [0, 1]). Bodies without visual shapes fall back to their collision shapes; shapes without a
  /// mesh are skipped. The bodies start at the model's neutral configuration.
  explicit CharacterNode(const porter::Model& model, const osg::Vec4& colour = {0.85f, 0.72f, 0.55f, 1.f});

  /// The node to add to a scene.
  osg::Group* node() const { return root_.get(); }
  /// Moves every body to configuration q (size model.nq()) with the root placed at `base` (world, metres).
  /// Throws porter::Error when q has the wrong size.
  void update(const porter::VecX& q, const porter::Pose& base = porter::Pose::Identity());

  const porter::Model& model() const { return model_; }
  /// The transform of body i (0 <= i < model().numBodies()).
  osg::MatrixTransform* bodyTransform(int i) const { return bodies_.at(i).get(); }

private:
  porter::Model model_;
  porter::Data data_;
  osg::ref_ptr<osg::Group> root_;
  std::vector<osg::ref_ptr<osg::MatrixTransform>> bodies_;
};

}  // namespace porter::gui
