#include "gui/osg_convert.hpp"

#include <osg/BlendFunc>

#include <string>

#include "core/error.hpp"

namespace porter::gui {

osg::ref_ptr<osg::Geometry> toGeometry(const porter::TriangleMesh& mesh, const osg::Vec4& colour) {
  const int nv = static_cast<int>(mesh.vertices.size());
  osg::ref_ptr<osg::Vec3Array> points = new osg::Vec3Array;
  osg::ref_ptr<osg::Vec3Array> normals = new osg::Vec3Array;
  points->reserve(3 * mesh.triangles.size());
  normals->reserve(3 * mesh.triangles.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    for (int i : tri)
      if (i < 0 || i >= nv)
        throw porter::Error("", "triangle " + std::to_string(t),
                            "vertex index " + std::to_string(i) + " outside [0, " + std::to_string(nv) + ")");
    const Vec3& a = mesh.vertices[tri[0]];
    const Vec3& b = mesh.vertices[tri[1]];
    const Vec3& c = mesh.vertices[tri[2]];
    Vec3 n = (b - a).cross(c - a);
    const double len = n.norm();
    n = len > 1e-12 ? Vec3(n / len) : Vec3::UnitZ();
    for (const Vec3* p : {&a, &b, &c}) {
      points->push_back(osg::Vec3(toVec3(*p)));
      normals->push_back(osg::Vec3(toVec3(n)));
    }
  }
  osg::ref_ptr<osg::Vec4Array> colours = new osg::Vec4Array;
  colours->push_back(colour);

  osg::ref_ptr<osg::Geometry> g = new osg::Geometry;
  g->setUseDisplayList(false);
  g->setUseVertexBufferObjects(true);
  g->setVertexArray(points.get());
  g->setNormalArray(normals.get(), osg::Array::BIND_PER_VERTEX);
  g->setColorArray(colours.get(), osg::Array::BIND_OVERALL);
  g->addPrimitiveSet(new osg::DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(points->size())));
  if (colour.a() < 1.f) {
    // Translucent meshes are sorted back to front after the opaque ones. They leave the framebuffer's alpha
    // at 1: Qt composes the QOpenGLWidget's image with that alpha, and anything less shows the window through.
    osg::StateSet* ss = g->getOrCreateStateSet();
    ss->setAttributeAndModes(new osg::BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA));
    ss->setRenderingHint(osg::StateSet::TRANSPARENT_BIN);
  }
  return g;
}

osg::Matrixd toMatrix(const porter::Pose& pose) {
  // OSG multiplies row vectors, so its matrix is the transpose of Eigen's column-vector one.
  const Eigen::Matrix4d m = pose.matrix();
  osg::Matrixd r;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) r(i, j) = m(j, i);
  return r;
}

}  // namespace porter::gui
