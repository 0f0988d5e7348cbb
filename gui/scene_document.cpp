#include "gui/scene_document.hpp"

#include <algorithm>
#include <utility>

#include "core/error.hpp"
#include "gui/edit_commands.hpp"

namespace porter::gui {

porter::MeshPtr environmentItemMesh(const porter::EnvironmentItem& item, const std::string& baseFile) {
  auto mesh = std::make_shared<porter::TriangleMesh>();
  for (const porter::Primitive& p : item.shapes) mesh->append(porter::primitiveMesh(p, baseFile));
  return mesh;
}

SceneDocument::SceneDocument(std::unique_ptr<porter::Scene> scene, QString file, QObject* parent)
    : QObject(parent), scene_(std::move(scene)), current_(scene_->start), file_(std::move(file)) {
  connect(&stack_, &QUndoStack::indexChanged, this, &SceneDocument::updateModified);
  connect(&stack_, &QUndoStack::cleanChanged, this, &SceneDocument::updateModified);
}

SceneDocument::~SceneDocument() {
  // The commands refer to this document; drop them first.
  stack_.clear();
}

bool SceneDocument::isModified() const {
  if (recovered_) return true;
  const int clean = stack_.cleanIndex();
  if (clean < 0) return true;  // the saved state was undone past and replaced
  const int lo = std::min(clean, stack_.index()), hi = std::max(clean, stack_.index());
  for (int i = lo; i < hi; ++i)
    if (static_cast<const EditCommand*>(stack_.command(i))->changesFile()) return true;
  return false;
}

void SceneDocument::updateModified() {
  const bool m = isModified();
  if (m == modified_) return;
  modified_ = m;
  emit modifiedChanged(m);
}

void SceneDocument::markSaved(const QString& path) {
  file_ = path;
  scene_->sourceFile = path.toStdString();
  recovered_ = false;
  stack_.setClean();
  updateModified();
}

void SceneDocument::markRecovered() {
  recovered_ = true;
  updateModified();
}

double SceneDocument::currentDof(int i) const { return porter::toReducedVector(*scene_, current_)[i]; }

void SceneDocument::setCurrentDof(int i, double value) {
  porter::VecX q = porter::toReducedVector(*scene_, current_);
  if (i < 0 || i >= q.size())
    throw porter::Error("", "coordinate " + std::to_string(i), "outside [0, " + std::to_string(q.size()) + ")");
  if (q[i] == value) return;
  q[i] = value;
  // One merge key per coordinate and drag: dragging x then y gives two steps.
  stack_.push(new SetCurrentCommand(*this, current_, porter::fromReducedVector(*scene_, q), tr("Move coordinate"),
                                    mergeSession_ * 1024 + i));
}

void SceneDocument::setCurrent(const porter::SceneConfig& c, const QString& text, bool merge) {
  stack_.push(new SetCurrentCommand(*this, current_, c, text, merge ? mergeSession_ * 1024 + 1023 : -1));
}

void SceneDocument::setStartFromCurrent() {
  stack_.push(new SetEndpointCommand(*this, SetEndpointCommand::Which::Start, current_));
}

void SceneDocument::setGoalFromCurrent() {
  stack_.push(new SetEndpointCommand(*this, SetEndpointCommand::Which::Goal, current_));
}

void SceneDocument::addEnvironmentItem(porter::EnvironmentItem item) {
  item.mesh = environmentItemMesh(item, scene_->sourceFile);
  stack_.push(new EnvironmentItemCommand(*this, std::move(item)));
}

void SceneDocument::removeEnvironmentItem(int index) {
  if (index < 0 || index >= static_cast<int>(scene_->environment.size())) return;
  stack_.push(new EnvironmentItemCommand(*this, index));
}

void SceneDocument::setItemPose(int index, const porter::Pose& pose, bool merge) {
  if (index < 0 || index >= static_cast<int>(scene_->environment.size())) return;
  stack_.push(new SetItemPoseCommand(*this, index, pose, merge ? mergeSession_ : -1));
}

void SceneDocument::applyCurrent(const porter::SceneConfig& c) {
  current_ = c;
  emit currentChanged();
}

void SceneDocument::applyStart(const porter::SceneConfig& c) {
  scene_->start = c;
  emit endpointsChanged();
}

void SceneDocument::applyGoal(const porter::SceneConfig& c) {
  scene_->goal = c;
  emit endpointsChanged();
}

void SceneDocument::applyInsertItem(int index, porter::EnvironmentItem item) {
  scene_->environment.insert(scene_->environment.begin() + index, std::move(item));
  emit environmentChanged();
}

porter::EnvironmentItem SceneDocument::applyRemoveItem(int index) {
  porter::EnvironmentItem item = std::move(scene_->environment[index]);
  scene_->environment.erase(scene_->environment.begin() + index);
  emit environmentChanged();
  return item;
}

void SceneDocument::applyItemPose(int index, const porter::Pose& pose) {
  scene_->environment[index].pose = pose;
  emit environmentChanged();
}

}  // namespace porter::gui
