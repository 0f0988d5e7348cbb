#include "gui/character_node.hpp"

#include <osg/Geode>

#include <map>
#include <string>

#include "core/error.hpp"
#include "core/kinematics.hpp"
#include "gui/osg_convert.hpp"

namespace porter::gui {

CharacterNode::CharacterNode(const porter::Model& model, const osg::Vec4& colour)
    : model_(model), data_(model_), root_(new osg::Group) {
  root_->setName(model_.name());
  // Bodies often share one tessellation (left and right limbs); convert each mesh once.
  std::map<const porter::TriangleMesh*, osg::ref_ptr<osg::Geode>> converted;
  for (const porter::Body& body : model_.bodies()) {
    osg::ref_ptr<osg::MatrixTransform> bt = new osg::MatrixTransform;
    bt->setName(body.name);
    const std::vector<porter::Shape>& shapes = body.visual.empty() ? body.collision : body.visual;
    for (const porter::Shape& shape : shapes) {
      if (!shape.mesh) continue;
      osg::ref_ptr<osg::Geode>& geode = converted[shape.mesh.get()];
      if (!geode) {
        geode = new osg::Geode;
        geode->addDrawable(toGeometry(*shape.mesh, colour));
      }
      osg::ref_ptr<osg::MatrixTransform> st = new osg::MatrixTransform(toMatrix(shape.offset));
      st->addChild(geode);
      bt->addChild(st);
    }
    root_->addChild(bt);
    bodies_.push_back(bt);
  }
  update(model_.neutral());
}

void CharacterNode::update(const porter::VecX& q, const porter::Pose& base) {
  if (q.size() != model_.nq())
    throw porter::Error("", "", "configuration of '" + model_.name() + "' has " + std::to_string(q.size()) +
                                    " values, expected " + std::to_string(model_.nq()));
  porter::forwardKinematics(model_, data_, q, base);
  for (int i = 0; i < model_.numBodies(); ++i) bodies_[i]->setMatrix(toMatrix(data_.bodyPoses[i]));
}

}  // namespace porter::gui
