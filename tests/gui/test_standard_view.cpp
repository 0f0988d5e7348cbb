// frameBox and the standard views: every corner of the box ends up in view, from the named direction.
#include <QTest>

#include <osg/Matrixd>

#include "gui/standard_view.hpp"
#include "gui_tests.hpp"

namespace porter::gui::test {
namespace {

constexpr double kFovy = 40, kAspect = 1.6;

// Largest |NDC x| or |NDC y| over the box's corners seen from `pose`.
double widestCorner(const CameraPose& pose, const osg::BoundingBox& box) {
  const osg::Matrixd view = osg::Matrixd::lookAt(pose.eye, pose.center, pose.up);
  const osg::Matrixd projection = osg::Matrixd::perspective(kFovy, kAspect, 0.01, 1000);
  double widest = 0;
  for (int i = 0; i < 8; ++i) {
    const osg::Vec3d ndc = box.corner(i) * view * projection;
    widest = std::max({widest, std::abs(ndc.x()), std::abs(ndc.y())});
  }
  return widest;
}

class StandardViewTests : public QObject {
  Q_OBJECT
private slots:
  void everyViewFitsTheBoxSnugly() {
    const osg::BoundingBox room(-1, 2, 0, 9, 8, 3);
    for (StandardView v : {StandardView::Top, StandardView::Front, StandardView::Side, StandardView::Iso}) {
      const double w = widestCorner(standardViewPose(v, room, kFovy, kAspect), room);
      QVERIFY2(w <= 1.0 && w > 0.85, qPrintable(QString("%1: %2").arg(standardViewName(v)).arg(w)));
    }
  }

  void viewsLookFromTheirSide() {
    const osg::BoundingBox box(-1, -1, -1, 1, 1, 1);
    QVERIFY(standardViewPose(StandardView::Top, box, kFovy, kAspect).eye.z() > 1);
    QVERIFY(standardViewPose(StandardView::Front, box, kFovy, kAspect).eye.y() < -1);
    QVERIFY(standardViewPose(StandardView::Side, box, kFovy, kAspect).eye.x() > 1);
    const CameraPose iso = standardViewPose(StandardView::Iso, box, kFovy, kAspect);
    QVERIFY(iso.eye.x() > 1 && iso.eye.y() < -1 && iso.eye.z() > 1);
    QVERIFY(std::abs(iso.up * (iso.center - iso.eye)) < 1e-9);  // up is orthogonal to the view
  }

  void pointIsFramedWithRoomAroundIt() {
    const osg::BoundingBox point(1, 2, 3, 1, 2, 3);
    const CameraPose p = frameBox(point, {0, -1, 0}, {0, 0, 1}, kFovy, kAspect);
    QVERIFY((p.center - osg::Vec3d(1, 2, 3)).length() < 1e-12);
    QVERIFY((p.eye - p.center).length() > 0.1);
  }
};

}  // namespace

std::unique_ptr<QObject> makeStandardViewTests() { return std::make_unique<StandardViewTests>(); }

}  // namespace porter::gui::test

#include "test_standard_view.moc"
