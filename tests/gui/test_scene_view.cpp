// SceneView: renders through OSG into the QOpenGLWidget, frames the scene, takes standard views and mouse drags.
#include <QApplication>
#include <QMouseEvent>
#include <QTest>
#include <QWheelEvent>

#include <osg/Geode>

#include <memory>

#include "core/primitives.hpp"
#include "gui/character_node.hpp"
#include "gui/osg_convert.hpp"
#include "gui/scene_view.hpp"
#include "gui_tests.hpp"

namespace porter::gui::test {
namespace {

osg::ref_ptr<osg::Node> boxNode(const porter::Vec3& h, const porter::Pose& pose = porter::Pose::Identity()) {
  osg::ref_ptr<osg::Geode> geode = new osg::Geode;
  geode->addDrawable(toGeometry(porter::boxMesh(h), {0.9f, 0.45f, 0.1f, 1.f}));
  osg::ref_ptr<osg::MatrixTransform> t = new osg::MatrixTransform(toMatrix(pose));
  t->addChild(geode);
  return t;
}

bool same(const osg::Matrixd& a, const osg::Matrixd& b) {
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      if (std::abs(a(i, j) - b(i, j)) > 1e-9) return false;
  return true;
}

class SceneViewTests : public QObject {
  Q_OBJECT
  std::unique_ptr<SceneView> view_;

  double fraction(const QImage& img) {
    return double(countDiffering(img, SceneView::backgroundColour())) / (img.width() * img.height());
  }

private slots:
  void init() {
    view_ = std::make_unique<SceneView>();
    view_->resize(240, 180);
    view_->show();
    QVERIFY(QTest::qWaitForWindowExposed(view_.get()));
  }
  void cleanup() { view_.reset(); }

  void emptySceneWithoutDecorationsIsBackground() {
    view_->setDecorationsVisible(false);
    const QImage img = view_->grabImage();
    QCOMPARE(img.size(), QSize(240, 180));
    QCOMPARE(countDiffering(img, SceneView::backgroundColour()), 0);
  }

  void gridAndAxesAreDrawn() {
    const double f = fraction(view_->grabImage());
    QVERIFY2(f > 0.01, qPrintable(QString("grid covers %1").arg(f)));
  }

  void boxCoversPixels() {
    view_->setDecorationsVisible(false);
    view_->setSceneRoot(boxNode({0.5, 0.5, 0.5}, porter::makePose({0, 0, 0.5})).get());
    view_->frameAll();
    const double f = fraction(view_->grabImage());
    QVERIFY2(f > 0.1, qPrintable(QString("box covers %1").arg(f)));
    if (qEnvironmentVariableIsSet("PORTER_GUI_SAVE_DIR")) {
      view_->resize(800, 500);
      view_->setDecorationsVisible(true);
      osg::ref_ptr<osg::Group> scene = new osg::Group;
      scene->addChild(boxNode({0.4, 0.3, 0.25}, porter::makePose({0.9, 0.7, 0.25}, 0, 0, 0.4)));
      scene->addChild(boxNode({0.15, 0.15, 0.6}, porter::makePose({-0.6, 0.9, 0.6})));
      view_->setSceneRoot(scene.get());
      view_->setStandardView(StandardView::Iso);
      QTest::qWait(50);  // let the resize reach the GL widget
      saveForInspection(view_->grabImage(), "studio_first.png");
    }
  }

  void characterIsDrawn() {
    porter::ModelBuilder b("pillar");
    porter::Joint j;
    j.name = "root";
    j.type = porter::JointType::Planar;
    porter::Body body;
    body.name = "pillar";
    body.visual = {porter::makeBox({0.2, 0.2, 0.9}, porter::makePose({0, 0, 0.9}))};
    b.addJoint(j, body);
    CharacterNode character(std::move(b).build());
    porter::VecX q(3);
    q << 0.5, 0.5, 0.3;
    character.update(q);
    view_->setDecorationsVisible(false);
    view_->setSceneRoot(character.node());
    view_->setStandardView(StandardView::Front);
    const double f = fraction(view_->grabImage());
    QVERIFY2(f > 0.05, qPrintable(QString("character covers %1").arg(f)));
  }

  void standardViewsPointTheCamera() {
    view_->setSceneRoot(boxNode({0.5, 0.5, 0.5}).get());
    view_->setStandardView(StandardView::Top);
    // Row-vector convention: a world direction d becomes d * M in the eye frame (the eye looks down -Z).
    const osg::Vec3d upInEye = osg::Matrixd::transform3x3(osg::Vec3d(0, 0, 1), view_->viewMatrix());
    QVERIFY((upInEye - osg::Vec3d(0, 0, 1)).length() < 1e-9);  // world Z points at the viewer
    const osg::Matrixd top = view_->viewMatrix();
    view_->setStandardView(StandardView::Front);
    const osg::Vec3d forward = osg::Matrixd::transform3x3(osg::Vec3d(0, 1, 0), view_->viewMatrix());
    QVERIFY((forward - osg::Vec3d(0, 0, -1)).length() < 1e-9);  // looking along +Y
    QVERIFY(!same(top, view_->viewMatrix()));
  }

  void mouseDragOrbits() {
    const osg::Matrixd before = view_->viewMatrix();
    auto send = [this](QEvent::Type type, QPoint p, Qt::MouseButton button, Qt::MouseButtons buttons) {
      QMouseEvent e(type, p, view_->mapToGlobal(p), button, buttons, Qt::NoModifier);
      QApplication::sendEvent(view_.get(), &e);
    };
    send(QEvent::MouseButtonPress, {100, 90}, Qt::LeftButton, Qt::LeftButton);
    for (int x = 110; x <= 160; x += 10) send(QEvent::MouseMove, {x, 90}, Qt::NoButton, Qt::LeftButton);
    send(QEvent::MouseButtonRelease, {160, 90}, Qt::LeftButton, Qt::NoButton);
    view_->grabImage();  // the manipulator consumes the queued events during the frame
    QVERIFY(!same(before, view_->viewMatrix()));
  }

  // The middle button pans (the viewing direction stays), the wheel zooms (forward: closer).
  void middleDragPansAndWheelZooms() {
    view_->setSceneRoot(boxNode({0.5, 0.5, 0.5}).get());
    view_->setStandardView(StandardView::Iso);
    const osg::Matrixd before = view_->viewMatrix();
    auto send = [this](QEvent::Type type, QPoint p, Qt::MouseButton button, Qt::MouseButtons buttons) {
      QMouseEvent e(type, p, view_->mapToGlobal(p), button, buttons, Qt::NoModifier);
      QApplication::sendEvent(view_.get(), &e);
    };
    send(QEvent::MouseButtonPress, {100, 90}, Qt::MiddleButton, Qt::MiddleButton);
    for (int x = 110; x <= 160; x += 10) send(QEvent::MouseMove, {x, 90}, Qt::NoButton, Qt::MiddleButton);
    send(QEvent::MouseButtonRelease, {160, 90}, Qt::MiddleButton, Qt::NoButton);
    view_->grabImage();
    const osg::Matrixd panned = view_->viewMatrix();
    QVERIFY(!same(before, panned));
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) QVERIFY(std::abs(before(r, c) - panned(r, c)) < 1e-9);  // same direction

    auto eyeDistance = [this] {
      osg::Vec3d eye, centre, up;
      view_->viewMatrix().getLookAt(eye, centre, up);
      return eye.length();
    };
    const double far = eyeDistance();
    auto wheel = [this](int dy) {
      QWheelEvent e(QPointF(100, 90), view_->mapToGlobal(QPointF(100, 90)), QPoint(), QPoint(0, dy), Qt::NoButton,
                    Qt::NoModifier, Qt::NoScrollPhase, false);
      QApplication::sendEvent(view_.get(), &e);
      view_->grabImage();
    };
    wheel(120);
    const double near = eyeDistance();
    QVERIFY2(near < far, qPrintable(QString("%1 -> %2").arg(far).arg(near)));
    wheel(-120);
    QVERIFY(eyeDistance() > near);
  }
};

}  // namespace

std::unique_ptr<QObject> makeSceneViewTests() { return std::make_unique<SceneViewTests>(); }

}  // namespace porter::gui::test

#include "test_scene_view.moc"
