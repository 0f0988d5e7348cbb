#include "gui/edit_overlay.hpp"

#include <osg/Depth>
#include <osg/Geode>
#include <osg/LightModel>
#include <osg/Material>

#include <algorithm>
#include <cmath>

#include "gui/osg_convert.hpp"

namespace porter::gui {

namespace {
constexpr double kFullSphere = porter::kPi - 1e-6;  // half-angles above this need no cone side
constexpr float kShellAlpha = 0.18f;
const osg::Vec4 kShellColours[] = {{0.30f, 0.60f, 1.00f, kShellAlpha},
                                   {1.00f, 0.80f, 0.20f, kShellAlpha},
                                   {0.70f, 0.40f, 1.00f, kShellAlpha},
                                   {0.30f, 0.90f, 0.80f, kShellAlpha}};
const char* const kTintName = "porter collision tint";
}  // namespace

osg::Vec4 collisionTintColour() { return {0.95f, 0.12f, 0.10f, 1.f}; }

void setCollisionTint(osg::Node* node, bool on) {
  if (!node || hasCollisionTint(node) == on) return;
  osg::StateSet* ss = node->getOrCreateStateSet();
  if (!on) {
    ss->removeAttribute(osg::StateAttribute::MATERIAL);
    return;
  }
  // The meshes carry their colour as a colour array that the default material follows; an overriding
  // material that ignores it paints every child red.
  osg::ref_ptr<osg::Material> m = new osg::Material;
  m->setName(kTintName);
  m->setColorMode(osg::Material::OFF);
  const osg::Vec4 c = collisionTintColour();
  m->setDiffuse(osg::Material::FRONT_AND_BACK, c);
  m->setAmbient(osg::Material::FRONT_AND_BACK, osg::Vec4(c.r() * 0.5f, c.g() * 0.5f, c.b() * 0.5f, 1.f));
  ss->setAttributeAndModes(m, osg::StateAttribute::ON | osg::StateAttribute::OVERRIDE);
}

bool hasCollisionTint(const osg::Node* node) {
  const osg::StateSet* ss = node ? node->getStateSet() : nullptr;
  const osg::StateAttribute* a = ss ? ss->getAttribute(osg::StateAttribute::MATERIAL) : nullptr;
  return a && a->getName() == kTintName;
}

porter::TriangleMesh shellMesh(const porter::planner::WorldShell& s, int segments) {
  porter::TriangleMesh m;
  segments = std::max(segments, 6);
  const int bands = std::max(2, segments / 3);
  const porter::Vec3 axis = s.axis.norm() > 1e-12 ? porter::Vec3(s.axis.normalized()) : porter::Vec3::UnitX();
  const porter::Vec3 u = axis.unitOrthogonal(), v = axis.cross(u);
  const double half = std::clamp(s.halfAngle, 0.0, porter::kPi);
  const auto point = [&](double r, double phi, double psi) {
    return porter::Vec3(s.centre + r * (std::cos(phi) * axis + std::sin(phi) * (std::cos(psi) * u + std::sin(psi) * v)));
  };
  // One cap: a (bands + 1) x segments grid over polar angle and azimuth; `outward` picks the winding.
  const auto cap = [&](double r, bool outward) {
    const int base = static_cast<int>(m.vertices.size());
    for (int i = 0; i <= bands; ++i)
      for (int j = 0; j < segments; ++j) m.vertices.push_back(point(r, half * i / bands, 2 * porter::kPi * j / segments));
    for (int i = 0; i < bands; ++i)
      for (int j = 0; j < segments; ++j) {
        const int a = base + i * segments + j, b = base + i * segments + (j + 1) % segments;
        const int c = a + segments, d = b + segments;
        if (outward) m.triangles.push_back({a, c, d}), m.triangles.push_back({a, d, b});
        else m.triangles.push_back({a, d, c}), m.triangles.push_back({a, b, d});
      }
    return base + bands * segments;  // first vertex of the rim
  };
  const int outerRim = cap(s.maxRadius, true);
  if (s.minRadius > 1e-6) {
    const int innerRim = cap(s.minRadius, false);
    if (half < kFullSphere)
      for (int j = 0; j < segments; ++j) {
        const int a = outerRim + j, b = outerRim + (j + 1) % segments;
        const int c = innerRim + j, d = innerRim + (j + 1) % segments;
        m.triangles.push_back({a, b, d});
        m.triangles.push_back({a, d, c});
      }
  } else if (half < kFullSphere) {
    // A solid cone-capped sphere sector: close it at the centre.
    const int apex = static_cast<int>(m.vertices.size());
    m.vertices.push_back(s.centre);
    for (int j = 0; j < segments; ++j) m.triangles.push_back({outerRim + j, outerRim + (j + 1) % segments, apex});
  }
  return m;
}

osg::ref_ptr<osg::Group> shellsNode(const std::vector<porter::planner::WorldShell>& shells) {
  osg::ref_ptr<osg::Group> g = new osg::Group;
  g->setName("reachable shells");
  osg::ref_ptr<osg::Geode> geode = new osg::Geode;
  for (const porter::planner::WorldShell& s : shells) {
    const osg::Vec4& colour = kShellColours[std::max(0, s.character) % std::size(kShellColours)];
    geode->addDrawable(toGeometry(shellMesh(s), colour));
  }
  osg::StateSet* ss = geode->getOrCreateStateSet();
  // Seen through: no depth writes, and both sides lit.
  ss->setAttributeAndModes(new osg::Depth(osg::Depth::LESS, 0, 1, false));
  osg::ref_ptr<osg::LightModel> lm = new osg::LightModel;
  lm->setTwoSided(true);
  ss->setAttributeAndModes(lm);
  g->addChild(geode);
  return g;
}

}  // namespace porter::gui
