#include "animation/body_world.hpp"

#include "core/kinematics.hpp"

namespace porter::animation {

BodyWorld::BodyWorld(const Scene& scene) : scene_(scene), world_(std::make_unique<CollisionWorld>()) {
  for (const EnvironmentItem& it : scene.environment) world_->addStatic(*it.mesh, it.pose, it.name);
  world_->finalize();
  object_ = world_->addGroup(scene.object.collisionShapes, "object");
  everything_.push_back(object_);
  for (const CharacterInstance& ci : scene.characters) {
    const Character& ch = *ci.character;
    const Model& m = ch.model;
    std::vector<GroupId> gs;
    for (int b = 0; b < m.numBodies(); ++b) {
      const GroupId g = world_->addGroup(m.body(b).collision, ci.name + "/" + m.body(b).name);
      gs.push_back(g);
      everything_.push_back(g);
    }
    // Adjacent links, and pairs already in contact in the rest pose (the shoulder capsule against the thorax,
    // say): these are modelling artefacts, not collisions to tune away. So are the arm against the torso in
    // the neutral pose (every joint at zero, the arms hanging straight): the upper arm's capsule lies in the
    // flank's there, as a real arm rests against the side of the body when it carries low, and no swivel
    // within the limits takes it out (the workout bar, held at the waist).
    Data d(m);
    forwardKinematics(m, d, ch.rest);
    for (int b = 0; b < m.numBodies(); ++b) world_->setPose(gs[b], d.bodyPoses[b]);
    for (int a = 0; a < m.numBodies(); ++a)
      for (int b = a + 1; b < m.numBodies(); ++b)
        if (m.adjacent(a, b) || world_->collides(gs[a], gs[b])) world_->ignorePair(gs[a], gs[b]);
    forwardKinematics(m, d, m.neutral());
    for (int b = 0; b < m.numBodies(); ++b) world_->setPose(gs[b], d.bodyPoses[b]);
    for (int a = 0; a < m.numBodies(); ++a)
      for (int b = 0; b < m.numBodies(); ++b)
        if (m.joint(a).group == DofGroup::Adaptability && m.joint(b).group == DofGroup::Grasp &&
            world_->collides(gs[a], gs[b]))
          world_->ignorePair(gs[a], gs[b]);
    std::vector<std::vector<int>> chains(3);
    for (int b = 0; b < m.numBodies(); ++b) chains[static_cast<int>(m.joint(b).group)].push_back(b);
    chainBodies_.push_back(std::move(chains));
    groups_.push_back(std::move(gs));
  }
  // A grasping hand touches the object by design, and so does the end of its forearm: the forearm's capsule
  // reaches the wrist centre, which sits a hand's half-thickness (1.5 cm) off the held surface, less than the
  // capsule's radius, whatever the arm does short of an extreme wrist bend.
  for (const Grasp& g : scene.object.grasps) {
    const int c = characterIndex(scene, g.character);
    const Arm* arm = c >= 0 ? findArm(*scene.characters[c].character, g.arm) : nullptr;
    if (!arm) continue;
    const Model& m = scene.characters[c].character->model;
    const int hand = m.frames()[arm->effector].body;
    world_->ignorePair(groups_[c][hand], object_);
    const int forearm = m.joint(hand).parent;
    if (scene.characters[c].character->kind == CharacterKind::Mannequin && forearm >= 0)
      world_->ignorePair(groups_[c][forearm], object_);
  }
  world_->resetCount();
}

void BodyWorld::placeCharacter(int c, const VecX& q) {
  const Model& m = scene_.characters[c].character->model;
  Data d(m);
  forwardKinematics(m, d, q);
  for (int b = 0; b < m.numBodies(); ++b) world_->setPose(groups_[c][b], d.bodyPoses[b]);
}

void BodyWorld::placeObject(const Pose& pose) { world_->setPose(object_, pose); }

void BodyWorld::placeFrame(const Animation& anim, int k) {
  placeObject(anim.object[k]);
  for (int c = 0; c < numCharacters(); ++c) placeCharacter(c, anim.characters[c][k]);
}

Chain BodyWorld::chainOf(int c, int b) const { return scene_.characters[c].character->model.joint(b).group; }

const std::vector<int>& BodyWorld::chainBodies(int c, Chain chain) const {
  return chainBodies_[c][static_cast<int>(chain)];
}

bool BodyWorld::chainCollides(int c, Chain chain) {
  std::vector<GroupId> mine;
  for (int b : chainBodies(c, chain)) mine.push_back(groups_[c][b]);
  if (mine.empty()) return false;
  // Against the environment, everything else, and among themselves; ignored pairs are skipped by the world.
  std::vector<GroupId> others;
  for (GroupId g : everything_)
    if (std::find(mine.begin(), mine.end(), g) == mine.end()) others.push_back(g);
  return world_->anyCollision(mine, others, true);
}

bool BodyWorld::bodiesCollide(int c, const std::vector<int>& bodies, const std::vector<int>& except) {
  std::vector<GroupId> mine, skip;
  for (int b : bodies) mine.push_back(groups_[c][b]);
  for (int b : except) skip.push_back(groups_[c][b]);
  if (mine.empty()) return false;
  std::vector<GroupId> others;
  for (GroupId g : everything_)
    if (std::find(mine.begin(), mine.end(), g) == mine.end() && std::find(skip.begin(), skip.end(), g) == skip.end())
      others.push_back(g);
  return world_->anyCollision(mine, others, true);
}

}  // namespace porter::animation
