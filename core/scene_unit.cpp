#include "core/scene_unit.hpp"

namespace porter {

namespace {

struct Unit {
  const char* name;
  double metres;
};
constexpr Unit kUnits[] = {{"m", 1.0}, {"dm", 0.1}, {"cm", 0.01}, {"mm", 0.001}};

void scalePose(Pose& p, double f) { p.translation() *= f; }

void scalePrimitive(Primitive& p, double f) {
  p.halfExtents *= f;
  p.radius *= f;
  p.innerRadius *= f;
  p.minorRadius *= f;
  p.length *= f;
  for (Vec2& v : p.outline) v *= f;
  if (p.kind == Primitive::Kind::Mesh) p.scale *= f;  // a mesh's own numbers are in the file's unit too
  scalePose(p.offset, f);
  p.step *= f;
}

void scaleConfig(SceneConfig& c, double f) {
  c.object.position *= f;
  for (Vec3& b : c.bases) b.head<2>() *= f;
}

}  // namespace

double metresPerUnit(const std::string& unit) {
  for (const Unit& u : kUnits)
    if (unit == u.name) return u.metres;
  return 0;
}

std::string knownUnits() {
  std::string r;
  for (const Unit& u : kUnits) r += (r.empty() ? "" : ", ") + std::string(u.name);
  return r;
}

void scaleSceneLengths(Scene& s, double f) {
  if (f == 1.0) return;
  for (EnvironmentItem& it : s.environment) {
    scalePose(it.pose, f);
    for (Primitive& p : it.shapes) scalePrimitive(p, f);
  }
  for (Primitive& p : s.object.shapes) scalePrimitive(p, f);
  for (Grasp& g : s.object.grasps) scalePose(g.frame, f);
  for (CharacterInstance& c : s.characters) c.height *= f;
  scaleConfig(s.start, f);
  scaleConfig(s.goal, f);
  if (s.bounds.set) s.bounds.min *= f, s.bounds.max *= f;
}

}  // namespace porter
