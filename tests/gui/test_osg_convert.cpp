// toGeometry and toMatrix: flat normals, vertex counts, the row-vector convention.
#include <QTest>

#include <osg/Geometry>

#include "core/error.hpp"
#include "core/primitives.hpp"
#include "gui/osg_convert.hpp"
#include "gui_tests.hpp"

namespace porter::gui::test {
namespace {

class OsgConvertTests : public QObject {
  Q_OBJECT
private slots:
  void boxHasThreeVerticesPerTriangleAndOutwardNormals() {
    const porter::TriangleMesh box = porter::boxMesh({0.5, 1.0, 2.0});
    osg::ref_ptr<osg::Geometry> g = toGeometry(box, {1, 0, 0, 1});
    const auto* points = dynamic_cast<const osg::Vec3Array*>(g->getVertexArray());
    const auto* normals = dynamic_cast<const osg::Vec3Array*>(g->getNormalArray());
    QVERIFY(points && normals);
    QCOMPARE(points->size(), 3 * box.triangles.size());
    QCOMPARE(normals->size(), points->size());
    for (std::size_t i = 0; i < points->size(); i += 3) {
      const osg::Vec3 centre = ((*points)[i] + (*points)[i + 1] + (*points)[i + 2]) / 3.f;
      const osg::Vec3& n = (*normals)[i];
      QVERIFY(std::abs(n.length() - 1.f) < 1e-5f);
      QVERIFY(n * centre > 0.f);  // outward: the box is convex and centred
      QCOMPARE((*normals)[i + 1], n);
      QCOMPARE((*normals)[i + 2], n);
    }
    QCOMPARE(g->getColorArray()->getBinding(), osg::Array::BIND_OVERALL);
  }

  void degenerateTriangleGetsUpNormal() {
    porter::TriangleMesh m;
    m.vertices = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
    m.triangles = {{0, 1, 2}};
    osg::ref_ptr<osg::Geometry> g = toGeometry(m, {1, 1, 1, 1});
    const auto* normals = dynamic_cast<const osg::Vec3Array*>(g->getNormalArray());
    QCOMPARE((*normals)[0], osg::Vec3(0, 0, 1));
  }

  void badIndexThrows() {
    porter::TriangleMesh m;
    m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    m.triangles = {{0, 1, 3}};
    QVERIFY_THROWS_EXCEPTION(porter::Error, toGeometry(m, {1, 1, 1, 1}));
  }

  void matrixMovesPointsLikeThePose() {
    const porter::Pose pose = porter::makePose({1, -2, 3}, 0.3, -0.2, 1.1);
    const porter::Vec3 p(0.4, 0.5, -0.6);
    const porter::Vec3 expected = pose * p;
    const osg::Vec3d got = toVec3(p) * toMatrix(pose);
    QVERIFY((porter::Vec3(got.x(), got.y(), got.z()) - expected).norm() < 1e-12);
  }
};

}  // namespace

std::unique_ptr<QObject> makeOsgConvertTests() { return std::make_unique<OsgConvertTests>(); }

}  // namespace porter::gui::test

#include "test_osg_convert.moc"
