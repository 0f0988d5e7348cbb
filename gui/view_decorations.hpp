#pragma once
// What the 3D view draws besides the scene: a ground grid on z = 0 and the world axes at the origin.
#include <osg/Node>
#include <osg/ref_ptr>

namespace porter::gui {

struct GroundGridDef {
  double halfSize = 10.0;  ///< metres; the grid spans [-halfSize, halfSize] in x and y
  double step = 1.0;       ///< metres between lines
  int majorEvery = 5;      ///< every n-th line is drawn darker
};

/// Unlit grey lines on z = 0 (the x = 0 and y = 0 lines are left to the axes).
osg::ref_ptr<osg::Node> makeGroundGrid(const GroundGridDef& def = {});

/// X (red), Y (green), Z (blue) arrows of `length` metres from the origin, unlit, drawn over the grid.
osg::ref_ptr<osg::Node> makeAxes(double length = 1.0);

}  // namespace porter::gui
