#include "gui/roadmap_drawing.hpp"

#include <osg/BlendFunc>
#include <osg/Depth>
#include <osg/Geode>
#include <osg/LineWidth>
#include <osg/Point>
#include <osg/PolygonMode>

#include <algorithm>
#include <cmath>
#include <tuple>

#include "gui/osg_convert.hpp"

namespace porter::gui {

namespace pl = porter::planner;

namespace {

// Object curves are drawn strong, the bases' fainter: the object is what the reader follows.
const osg::Vec4 kEdgeColour(0.25f, 0.30f, 0.45f, 0.9f);
const osg::Vec4 kRawColour(0.85f, 0.20f, 0.60f, 1.f);     // before smoothing
const osg::Vec4 kSmoothColour(0.10f, 0.70f, 0.25f, 1.f);  // after
const osg::Vec4 kBoundColour(0.95f, 0.85f, 0.20f, 0.35f);
const osg::Vec4 kObjectBoxColour(0.95f, 0.55f, 0.10f, 0.35f);

void unlit(osg::StateSet* ss) {
  ss->setMode(GL_LIGHTING, osg::StateAttribute::OFF | osg::StateAttribute::PROTECTED);
}

osg::ref_ptr<osg::MatrixTransform> translucent(const porter::TriangleMesh& mesh, const osg::Vec4& colour) {
  osg::ref_ptr<osg::Geode> geode = new osg::Geode;
  geode->addDrawable(toGeometry(mesh, colour));
  // Faces of the box and its outline; the depth buffer stays untouched so the characters inside show.
  geode->getOrCreateStateSet()->setAttributeAndModes(new osg::Depth(osg::Depth::LESS, 0, 1, false));
  osg::ref_ptr<osg::MatrixTransform> t = new osg::MatrixTransform;
  t->addChild(geode);
  return t;
}

}  // namespace

osg::Vec4 nodeKindColour(pl::NodeKind kind) {
  switch (kind) {
    case pl::NodeKind::Guard: return {0.10f, 0.35f, 0.95f, 1.f};      // blue
    case pl::NodeKind::Connector: return {0.95f, 0.45f, 0.05f, 1.f};  // orange
    case pl::NodeKind::Guide: return {0.55f, 0.20f, 0.75f, 1.f};      // purple
    case pl::NodeKind::Query: return {0.05f, 0.65f, 0.20f, 1.f};      // green
  }
  return {0, 0, 0, 1};
}

RoadmapDrawing::Lines RoadmapDrawing::makeLines(GLenum mode, float width) {
  Lines l;
  l.geometry = new osg::Geometry;
  l.points = new osg::Vec3Array;
  l.colours = new osg::Vec4Array;
  l.draw = new osg::DrawArrays(mode, 0, 0);
  l.geometry->setUseDisplayList(false);
  l.geometry->setUseVertexBufferObjects(true);
  l.geometry->setDataVariance(osg::Object::DYNAMIC);
  l.geometry->setVertexArray(l.points.get());
  l.geometry->setColorArray(l.colours.get(), osg::Array::BIND_PER_VERTEX);
  l.geometry->addPrimitiveSet(l.draw.get());
  osg::StateSet* ss = l.geometry->getOrCreateStateSet();
  unlit(ss);
  if (mode == GL_POINTS) ss->setAttributeAndModes(new osg::Point(width));
  else ss->setAttributeAndModes(new osg::LineWidth(width));
  return l;
}

void RoadmapDrawing::commit(Lines& l) {
  l.draw->setCount(static_cast<GLsizei>(l.points->size()));
  l.points->dirty();
  l.colours->dirty();
  l.geometry->dirtyBound();
}

RoadmapDrawing::RoadmapDrawing(const pl::ReducedSystem& sys)
    : sys_(sys), root_(new osg::Group), roadmap_(new osg::Group), paths_(new osg::Group), model_(new osg::Group) {
  root_->setName("inspection");
  roadmap_->setName("roadmap");
  paths_->setName("paths");
  model_->setName("reduced model");
  nodePoints_ = makeLines(GL_POINTS, 4.f);
  edgeLines_ = makeLines(GL_LINES, 1.f);
  rawLines_ = makeLines(GL_LINES, 2.f);
  smoothLines_ = makeLines(GL_LINES, 3.5f);
  osg::ref_ptr<osg::Geode> r = new osg::Geode;
  r->addDrawable(edgeLines_.geometry);
  r->addDrawable(nodePoints_.geometry);
  roadmap_->addChild(r);
  osg::ref_ptr<osg::Geode> p = new osg::Geode;
  p->addDrawable(rawLines_.geometry);
  p->addDrawable(smoothLines_.geometry);
  // The path must read through the roadmap and floor clutter.
  p->getOrCreateStateSet()->setRenderBinDetails(20, "RenderBin");
  paths_->addChild(p);

  const porter::Scene& scene = sys.scene();
  if (scene.object.mesh) {
    objectBox_ = translucent(*scene.object.mesh, kObjectBoxColour);
    model_->addChild(objectBox_);
  }
  for (const porter::CharacterInstance& ci : scene.characters) {
    const porter::Shape& b = ci.character->locomotionBound;
    osg::ref_ptr<osg::MatrixTransform> outer = new osg::MatrixTransform;  // one per character, drawn or not
    if (b.mesh) {
      osg::ref_ptr<osg::MatrixTransform> inner = translucent(*b.mesh, kBoundColour);
      inner->setMatrix(toMatrix(b.offset));
      outer->addChild(inner);
    }
    bounds_.push_back(outer);
    model_->addChild(outer);
  }
  model_->setNodeMask(0);
  root_->addChild(roadmap_);
  root_->addChild(paths_);
  root_->addChild(model_);
}

void RoadmapDrawing::addCurves(Lines& l, const porter::VecX& a, const porter::VecX& b, const osg::Vec4& objectColour,
                               float baseShade) const {
  const pl::CompositePath path = sys_.steer(a, b);
  const int n = std::clamp(static_cast<int>(std::ceil(path.length() * magic::kCurvePointsPerMetre)) + 1,
                           magic::kCurveMinPoints, magic::kCurveMaxPoints);
  const int bodies = 1 + sys_.numCharacters();
  std::vector<osg::Vec3> previous(bodies);
  const osg::Vec4 baseColour(objectColour.r() * baseShade + (1 - baseShade), objectColour.g() * baseShade + (1 - baseShade),
                             objectColour.b() * baseShade + (1 - baseShade), objectColour.a());
  for (int i = 0; i < n; ++i) {
    const porter::VecX q = i == 0 ? a : i == n - 1 ? b : path.eval(double(i) / (n - 1));
    for (int k = 0; k < bodies; ++k) {
      osg::Vec3 p;
      if (k == 0) p.set(q[0], q[1], q[2]);
      else {
        const porter::Vec3 base = sys_.base(q, k - 1);
        p.set(base.x(), base.y(), magic::kBaseCurveHeight);
      }
      if (i > 0) {
        l.points->push_back(previous[k]);
        l.points->push_back(p);
        l.colours->push_back(k == 0 ? objectColour : baseColour);
        l.colours->push_back(k == 0 ? objectColour : baseColour);
      }
      previous[k] = p;
    }
  }
}

void RoadmapDrawing::clear() {
  for (Lines* l : {&nodePoints_, &edgeLines_}) {
    l->points->clear();
    l->colours->clear();
    commit(*l);
  }
  nodes_ = edges_ = liveEdges_ = 0;
}

void RoadmapDrawing::update(const pl::Roadmap& roadmap) {
  const int live = roadmap.numEdges();
  const int total = static_cast<int>(roadmap.edges().size());
  // Learning appends nodes and edges; anything else (fewer nodes, an edge removed) needs a fresh drawing.
  if (roadmap.numNodes() < nodes_ || total < edges_ || live - liveEdges_ != total - edges_) clear();
  for (int i = nodes_; i < roadmap.numNodes(); ++i) {
    const pl::RoadmapNode& n = roadmap.node(i);
    nodePoints_.points->push_back(osg::Vec3(n.q[0], n.q[1], n.q[2]));
    nodePoints_.colours->push_back(nodeKindColour(n.kind));
  }
  for (int e = edges_; e < total; ++e) {
    const pl::RoadmapEdge& edge = roadmap.edges()[e];
    if (edge.removed) continue;
    addCurves(edgeLines_, roadmap.node(edge.a).q, roadmap.node(edge.b).q, kEdgeColour, 0.35f);
  }
  nodes_ = roadmap.numNodes();
  edges_ = total;
  liveEdges_ = live;
  commit(nodePoints_);
  commit(edgeLines_);
}

void RoadmapDrawing::setPaths(const pl::Path& raw, const pl::Path& smoothed) {
  for (auto [lines, path, colour] : {std::tuple{&rawLines_, &raw, kRawColour}, std::tuple{&smoothLines_, &smoothed, kSmoothColour}}) {
    lines->points->clear();
    lines->colours->clear();
    for (std::size_t i = 1; i < path->waypoints.size(); ++i)
      addCurves(*lines, path->waypoints[i - 1], path->waypoints[i], colour, 0.6f);
    commit(*lines);
  }
}

void RoadmapDrawing::setReducedModel(const porter::VecX& q) {
  if (q.size() != sys_.dimension()) {
    model_->setNodeMask(0);
    return;
  }
  model_->setNodeMask(~0u);
  if (objectBox_) objectBox_->setMatrix(toMatrix(sys_.objectPose(q)));
  for (std::size_t c = 0; c < bounds_.size(); ++c)
    bounds_[c]->setMatrix(toMatrix(porter::basePose(sys_.base(q, static_cast<int>(c)))));
}

void RoadmapDrawing::setRoadmapVisible(bool on) { roadmap_->setNodeMask(on ? ~0u : 0u); }
void RoadmapDrawing::setPathsVisible(bool on) { paths_->setNodeMask(on ? ~0u : 0u); }
void RoadmapDrawing::setReducedModelVisible(bool on) {
  // Keeps its own mask when hidden for want of a configuration.
  for (unsigned i = 0; i < model_->getNumChildren(); ++i) model_->getChild(i)->setNodeMask(on ? ~0u : 0u);
}

}  // namespace porter::gui
