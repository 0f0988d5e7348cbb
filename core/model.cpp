#include "core/model.hpp"

#include <cassert>
#include <limits>

#include "core/error.hpp"

namespace porter {

int Model::jointIndex(const std::string& n) const {
  for (int i = 0; i < numJoints(); ++i)
    if (joints_[i].name == n) return i;
  return -1;
}

int Model::bodyIndex(const std::string& n) const {
  for (int i = 0; i < numBodies(); ++i)
    if (bodies_[i].name == n) return i;
  return -1;
}

int Model::frameIndex(const std::string& n) const {
  for (int i = 0; i < static_cast<int>(frames_.size()); ++i)
    if (frames_[i].name == n) return i;
  return -1;
}

DofGroup Model::groupOfDof(int iv) const { return joints_.at(dofJoint_.at(iv)).group; }

int Model::jointOfDof(int iv) const { return dofJoint_.at(iv); }

std::vector<int> Model::dofsInGroup(DofGroup g) const {
  std::vector<int> r;
  for (int iv = 0; iv < nv_; ++iv)
    if (groupOfDof(iv) == g) r.push_back(iv);
  return r;
}

std::vector<int> Model::jointsInGroup(DofGroup g) const {
  std::vector<int> r;
  for (int j = 0; j < numJoints(); ++j)
    if (joints_[j].group == g) r.push_back(j);
  return r;
}

bool Model::adjacent(int a, int b) const {
  return joints_.at(a).parent == b || joints_.at(b).parent == a;
}

std::vector<int> Model::chainTo(int j) const {
  std::vector<int> chain;
  for (int k = j; k >= 0; k = joints_[k].parent) chain.insert(chain.begin(), k);
  return chain;
}

VecX Model::neutral() const {
  VecX q(nq_);
  for (const Joint& j : joints_) q.segment(j.idxQ, j.nq) = j.neutral();
  return q;
}

VecX Model::integrate(const VecX& q, const VecX& v) const {
  VecX r(nq_);
  for (const Joint& j : joints_) r.segment(j.idxQ, j.nq) = j.integrate(q.segment(j.idxQ, j.nq), v.segment(j.idxV, j.nv));
  return r;
}

VecX Model::difference(const VecX& q0, const VecX& q1) const {
  VecX v(nv_);
  for (const Joint& j : joints_)
    v.segment(j.idxV, j.nv) = j.difference(q0.segment(j.idxQ, j.nq), q1.segment(j.idxQ, j.nq));
  return v;
}

VecX Model::interpolate(const VecX& q0, const VecX& q1, double t) const {
  VecX r(nq_);
  for (const Joint& j : joints_)
    r.segment(j.idxQ, j.nq) = j.interpolate(q0.segment(j.idxQ, j.nq), q1.segment(j.idxQ, j.nq), t);
  return r;
}

double Model::distance(const VecX& q0, const VecX& q1) const {
  double d = 0;
  for (const Joint& j : joints_) d += j.distance(q0.segment(j.idxQ, j.nq), q1.segment(j.idxQ, j.nq));
  return d;
}

VecX Model::sample(Rng& rng) const {
  VecX q(nq_);
  for (const Joint& j : joints_) q.segment(j.idxQ, j.nq) = j.sample(rng);
  return q;
}

bool Model::withinLimits(const VecX& q, double eps) const {
  if (q.size() != nq_) return false;
  for (const Joint& j : joints_)
    if (!j.withinLimits(q.segment(j.idxQ, j.nq), eps)) return false;
  return true;
}

VecX Model::clamp(const VecX& q) const {
  VecX r(nq_);
  for (const Joint& j : joints_) r.segment(j.idxQ, j.nq) = j.clamp(q.segment(j.idxQ, j.nq));
  return r;
}

ModelBuilder::ModelBuilder(std::string name) { m_.name_ = std::move(name); }

int ModelBuilder::addJoint(Joint j, Body b) {
  if (j.parent < -1 || j.parent >= m_.numBodies())
    throw Error("joint '" + j.name + "': parent body index " + std::to_string(j.parent) + " does not exist yet");
  if (m_.bodyIndex(b.name) >= 0) throw Error("body '" + b.name + "' is defined twice");
  if (m_.jointIndex(j.name) >= 0) throw Error("joint '" + j.name + "' is defined twice");
  j.nq = jointNq(j.type);
  j.nv = jointNv(j.type);
  j.idxQ = m_.nq_;
  j.idxV = m_.nv_;
  const double inf = std::numeric_limits<double>::infinity();
  if (j.lower.size() == 0) j.lower = VecX::Constant(j.nq, -inf);
  if (j.upper.size() == 0) j.upper = VecX::Constant(j.nq, inf);
  if (j.lower.size() != j.nq || j.upper.size() != j.nq)
    throw Error("joint '" + j.name + "': limits must have " + std::to_string(j.nq) + " values");
  for (int i = 0; i < j.nq; ++i)
    if (j.lower[i] > j.upper[i]) throw Error("joint '" + j.name + "': lower limit above upper limit");
  if (j.type == JointType::Revolute || j.type == JointType::Prismatic) {
    if (j.axis.norm() < 1e-12) throw Error("joint '" + j.name + "': zero axis");
    j.axis.normalize();
  }
  m_.nq_ += j.nq;
  m_.nv_ += j.nv;
  for (int k = 0; k < j.nv; ++k) m_.dofJoint_.push_back(m_.numJoints());
  m_.joints_.push_back(std::move(j));
  m_.bodies_.push_back(std::move(b));
  return m_.numBodies() - 1;
}

void ModelBuilder::addFrame(Frame f) {
  if (f.body < 0 || f.body >= m_.numBodies()) throw Error("frame '" + f.name + "': unknown body");
  m_.frames_.push_back(std::move(f));
}

int ModelBuilder::bodyIndex(const std::string& name) const { return m_.bodyIndex(name); }

Model ModelBuilder::build() && { return std::move(m_); }

Data::Data(const Model& model)
    : jointFrames(model.numJoints(), Pose::Identity()), bodyPoses(model.numBodies(), Pose::Identity()) {}

}  // namespace porter
