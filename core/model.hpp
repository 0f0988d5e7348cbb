#pragma once
// Model: the immutable kinematic tree of one character (Pinocchio-style Model/Data split).
// Joint k moves body k; bodies are ordered so that a parent comes before its children.
#include <string>
#include <vector>

#include "core/joint.hpp"
#include "core/mesh.hpp"

namespace porter {

struct Body {
  std::string name;
  std::vector<Shape> collision;  ///< collision geometry in the body frame
  std::vector<Shape> visual;     ///< drawing geometry (defaults to the collision shapes)
};

/// A named frame fixed on a body: hand grasp frames, the robot's tool frame, the head's eye point.
struct Frame {
  std::string name;
  int body = -1;
  Pose placement = Pose::Identity();  ///< in the body frame
};

class ModelBuilder;

class Model {
public:
  const std::string& name() const { return name_; }
  int nq() const { return nq_; }
  int nv() const { return nv_; }
  int numJoints() const { return static_cast<int>(joints_.size()); }
  int numBodies() const { return static_cast<int>(bodies_.size()); }
  const std::vector<Joint>& joints() const { return joints_; }
  const std::vector<Body>& bodies() const { return bodies_; }
  const std::vector<Frame>& frames() const { return frames_; }
  const Joint& joint(int i) const { return joints_.at(i); }
  const Body& body(int i) const { return bodies_.at(i); }

  /// Index by name, -1 when absent.
  int jointIndex(const std::string& name) const;
  int bodyIndex(const std::string& name) const;
  int frameIndex(const std::string& name) const;

  /// Group of velocity coordinate iv (0 <= iv < nv).
  DofGroup groupOfDof(int iv) const;
  /// Velocity indices of every DOF in group g, in order.
  std::vector<int> dofsInGroup(DofGroup g) const;
  /// Joint indices of every joint in group g, in order.
  std::vector<int> jointsInGroup(DofGroup g) const;
  /// Joint that owns velocity coordinate iv.
  int jointOfDof(int iv) const;

  /// True when body a is the parent of body b or b of a (their pair is never collision-checked).
  bool adjacent(int a, int b) const;
  /// Chain of joint indices from the root to joint j (inclusive), root first.
  std::vector<int> chainTo(int j) const;

  VecX neutral() const;
  VecX integrate(const VecX& q, const VecX& v) const;
  VecX difference(const VecX& q0, const VecX& q1) const;
  VecX interpolate(const VecX& q0, const VecX& q1, double t) const;
  double distance(const VecX& q0, const VecX& q1) const;
  VecX sample(Rng& rng) const;
  bool withinLimits(const VecX& q, double eps = 1e-9) const;
  VecX clamp(const VecX& q) const;

private:
  friend class ModelBuilder;
  std::string name_;
  std::vector<Joint> joints_;
  std::vector<Body> bodies_;
  std::vector<Frame> frames_;
  std::vector<int> dofJoint_;  ///< velocity index -> joint index
  int nq_ = 0, nv_ = 0;
};

/// Builds a Model joint by joint; each joint brings its child body.
class ModelBuilder {
public:
  explicit ModelBuilder(std::string name);
  /// Adds joint j moving a new body; j.parent must name an existing body (or -1). Returns the body index.
  int addJoint(Joint j, Body b);
  void addFrame(Frame f);
  int bodyIndex(const std::string& name) const;
  Model build() &&;

private:
  Model m_;
};

/// Per-thread working buffers of the kinematic algorithms.
struct Data {
  explicit Data(const Model& model);
  std::vector<Pose> jointFrames;  ///< world pose of each joint frame (before its motion)
  std::vector<Pose> bodyPoses;    ///< world pose of each body
};

}  // namespace porter
