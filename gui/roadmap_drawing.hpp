#pragma once
// Stage I drawn in the 3D view: the roadmap (nodes coloured by kind, every edge as the real curve each body
// follows on its composite local path, §5.1), the found path before and after smoothing, and the reduced model
// (object and locomotion bounds) at one configuration. Everything is batched into a handful of osg::Geometry,
// so that a factory-sized roadmap stays interactive under software rendering.
#include <osg/Geometry>
#include <osg/Group>
#include <osg/MatrixTransform>
#include <osg/ref_ptr>

#include <vector>

#include "planner/path.hpp"
#include "planner/reduced_system.hpp"
#include "planner/roadmap.hpp"

namespace porter::gui {

namespace magic {
/// Points per metre of local path when an edge is drawn as a curve, and the bounds on points per edge.
constexpr double kCurvePointsPerMetre = 8.0;
constexpr int kCurveMinPoints = 2, kCurveMaxPoints = 24;
/// Height above the floor of the characters' base curves, metres (clear of the floor's depth).
constexpr double kBaseCurveHeight = 0.02;
}  // namespace magic

/// RGBA of a roadmap node of this kind.
osg::Vec4 nodeKindColour(porter::planner::NodeKind kind);

class RoadmapDrawing {
public:
  /// sys: the reduced system the roadmap was built in (kept by reference).
  explicit RoadmapDrawing(const porter::planner::ReducedSystem& sys);

  osg::Group* node() const { return root_.get(); }

  /// Draws `roadmap`: appends what was added since the last call (learning only adds), redraws all when
  /// nodes or edges went away (query nodes dropped, failure recovery).
  void update(const porter::planner::Roadmap& roadmap);
  void clear();
  int drawnNodes() const { return nodes_; }
  int drawnEdges() const { return edges_; }

  /// The path before smoothing (raw) and after (smoothed); empty paths hide them.
  void setPaths(const porter::planner::Path& raw, const porter::planner::Path& smoothed);
  /// The reduced model (object and every locomotion bound) at reduced configuration q; empty q hides it.
  void setReducedModel(const porter::VecX& q);

  void setRoadmapVisible(bool on);
  void setPathsVisible(bool on);
  void setReducedModelVisible(bool on);

private:
  struct Lines {
    osg::ref_ptr<osg::Geometry> geometry;
    osg::ref_ptr<osg::Vec3Array> points;
    osg::ref_ptr<osg::Vec4Array> colours;
    osg::ref_ptr<osg::DrawArrays> draw;
  };
  static Lines makeLines(GLenum mode, float width);
  static void commit(Lines& l);
  /// Appends the curves of every body along the local path a→b to `l` (GL_LINES pairs).
  void addCurves(Lines& l, const porter::VecX& a, const porter::VecX& b, const osg::Vec4& objectColour,
                 float baseShade) const;

  const porter::planner::ReducedSystem& sys_;
  osg::ref_ptr<osg::Group> root_, roadmap_, paths_;
  osg::ref_ptr<osg::MatrixTransform> objectBox_;
  std::vector<osg::ref_ptr<osg::MatrixTransform>> bounds_;
  osg::ref_ptr<osg::Group> model_;
  Lines nodePoints_, edgeLines_, rawLines_, smoothLines_;
  int nodes_ = 0, edges_ = 0, liveEdges_ = 0;
};

}  // namespace porter::gui
