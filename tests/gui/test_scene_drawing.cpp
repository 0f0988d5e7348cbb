// SceneDrawing: a loaded scene becomes environment, object, goal ghost and characters; cut-away height.
#include <QTest>

#include "core/character.hpp"
#include "core/error.hpp"
#include "core/scene_json.hpp"
#include "gui/osg_convert.hpp"
#include "gui/scene_drawing.hpp"
#include "gui_tests.hpp"

namespace porter::gui::test {
namespace {

osg::MatrixTransform* childNamed(osg::Group* g, const std::string& name) {
  for (unsigned i = 0; i < g->getNumChildren(); ++i)
    if (g->getChild(i)->getName() == name) return dynamic_cast<osg::MatrixTransform*>(g->getChild(i));
  return nullptr;
}

class SceneDrawingTests : public QObject {
  Q_OBJECT
  porter::Scene scene_;

private slots:
  void initTestCase() { scene_ = porter::parseScene(kSmallScene, "small.json"); }

  void everyPartIsDrawn() {
    SceneDrawing d(scene_);
    auto* environment = dynamic_cast<osg::Group*>(d.node()->getChild(0));
    QVERIFY(environment);
    QCOMPARE(environment->getNumChildren(), 1u);
    QVERIFY(childNamed(environment, "wall"));
    QVERIFY(childNamed(d.node(), "crate"));
    QVERIFY(childNamed(d.node(), "crate (goal)"));
    QVERIFY(d.node()->getNumChildren() == 4u);  // environment, object, goal ghost, one character
  }

  void showMovesTheObject() {
    SceneDrawing d(scene_);
    osg::MatrixTransform* crate = childNamed(d.node(), "crate");
    QVERIFY((crate->getMatrix().getTrans() - osg::Vec3d(0.5, 0, 1)).length() < 1e-12);
    d.show(scene_.goal);
    QVERIFY((crate->getMatrix().getTrans() - osg::Vec3d(3.5, 1, 1)).length() < 1e-12);
    porter::SceneConfig bad = scene_.goal;
    bad.bases.clear();
    QVERIFY_THROWS_EXCEPTION(porter::Error, d.show(bad));
  }

  void cutAwayClearsTheTallestPart() {
    SceneDrawing d(scene_);
    QVERIFY(d.cutAway());
    const double tallest = std::max(scene_.characters[0].character->height, 1.15);  // crate top: 1 + 0.15
    QVERIFY(d.cutHeight() > tallest);
    QVERIFY(d.cutHeight() < tallest + 1.0);
    d.setCutAway(false);
    QVERIFY(!d.cutAway());
    d.setCutAway(true);
    d.setCutAway(true);
    QVERIFY(d.cutAway());
  }
};

}  // namespace

std::unique_ptr<QObject> makeSceneDrawingTests() { return std::make_unique<SceneDrawingTests>(); }

}  // namespace porter::gui::test

#include "test_scene_drawing.moc"
