#include "gui/view_decorations.hpp"

#include <osg/Geode>
#include <osg/Geometry>
#include <osg/LineWidth>
#include <osg/MatrixTransform>
#include <osg/ShapeDrawable>

#include <cmath>

namespace porter::gui {

namespace {

// Lifts the axes just above the grid so the two sets of lines on z = 0 do not fight in the depth buffer.
constexpr double kAxisLift = 0.002;

osg::ref_ptr<osg::Geometry> lines(osg::Vec3Array* points, osg::Vec4Array* colours) {
  osg::ref_ptr<osg::Geometry> g = new osg::Geometry;
  g->setUseDisplayList(false);
  g->setUseVertexBufferObjects(true);
  g->setVertexArray(points);
  g->setColorArray(colours, osg::Array::BIND_PER_VERTEX);
  g->addPrimitiveSet(new osg::DrawArrays(GL_LINES, 0, static_cast<GLsizei>(points->size())));
  return g;
}

void addLine(osg::Vec3Array& p, osg::Vec4Array& c, const osg::Vec3& a, const osg::Vec3& b, const osg::Vec4& colour) {
  p.push_back(a);
  p.push_back(b);
  c.push_back(colour);
  c.push_back(colour);
}

}  // namespace

osg::ref_ptr<osg::Node> makeGroundGrid(const GroundGridDef& def) {
  const osg::Vec4 minor(0.62f, 0.65f, 0.70f, 1.f), major(0.45f, 0.48f, 0.53f, 1.f);
  osg::ref_ptr<osg::Vec3Array> p = new osg::Vec3Array;
  osg::ref_ptr<osg::Vec4Array> c = new osg::Vec4Array;
  const int n = static_cast<int>(std::floor(def.halfSize / def.step + 1e-9));
  const float h = static_cast<float>(n * def.step);
  for (int i = -n; i <= n; ++i) {
    const float t = static_cast<float>(i * def.step);
    const osg::Vec4& colour = (def.majorEvery > 0 && i % def.majorEvery == 0) ? major : minor;
    addLine(*p, *c, {t, -h, 0}, {t, h, 0}, colour);
    addLine(*p, *c, {-h, t, 0}, {h, t, 0}, colour);
  }
  osg::ref_ptr<osg::Geode> geode = new osg::Geode;
  geode->setName("ground grid");
  geode->addDrawable(lines(p.get(), c.get()));
  geode->getOrCreateStateSet()->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
  return geode;
}

osg::ref_ptr<osg::Node> makeAxes(double length) {
  const float l = static_cast<float>(length), z = static_cast<float>(kAxisLift);
  const osg::Vec4 red(0.85f, 0.15f, 0.15f, 1.f), green(0.15f, 0.65f, 0.15f, 1.f), blue(0.15f, 0.3f, 0.9f, 1.f);
  osg::ref_ptr<osg::Vec3Array> p = new osg::Vec3Array;
  osg::ref_ptr<osg::Vec4Array> c = new osg::Vec4Array;
  addLine(*p, *c, {0, 0, z}, {l, 0, z}, red);
  addLine(*p, *c, {0, 0, z}, {0, l, z}, green);
  addLine(*p, *c, {0, 0, z}, {0, 0, l}, blue);

  osg::ref_ptr<osg::Geode> shafts = new osg::Geode;
  shafts->addDrawable(lines(p.get(), c.get()));
  osg::StateSet* ss = shafts->getOrCreateStateSet();
  ss->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
  ss->setAttributeAndModes(new osg::LineWidth(3.f));

  // Arrow heads: cones along local +Z, turned onto each axis.
  osg::ref_ptr<osg::Group> axes = new osg::Group;
  axes->setName("axes");
  axes->addChild(shafts);
  const float headLength = 0.12f * l, headRadius = 0.04f * l;
  struct Head {
    osg::Quat turn;
    osg::Vec3 tip;
    osg::Vec4 colour;
  };
  const Head heads[] = {{osg::Quat(M_PI_2, osg::Y_AXIS), {l, 0, z}, red},
                        {osg::Quat(-M_PI_2, osg::X_AXIS), {0, l, z}, green},
                        {osg::Quat(), {0, 0, l}, blue}};
  for (const Head& head : heads) {
    // osg::Cone's origin sits a quarter of the height above its base.
    osg::ref_ptr<osg::Cone> cone = new osg::Cone(osg::Vec3(0, 0, -0.75f * headLength), headRadius, headLength);
    osg::ref_ptr<osg::ShapeDrawable> d = new osg::ShapeDrawable(cone.get());
    d->setColor(head.colour);
    osg::ref_ptr<osg::Geode> g = new osg::Geode;
    g->addDrawable(d);
    osg::ref_ptr<osg::MatrixTransform> t = new osg::MatrixTransform(osg::Matrix::rotate(head.turn) *
                                                                     osg::Matrix::translate(head.tip));
    t->addChild(g);
    axes->addChild(t);
  }
  return axes;
}

}  // namespace porter::gui
