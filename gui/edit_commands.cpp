#include "gui/edit_commands.hpp"

#include <QObject>

#include "gui/scene_document.hpp"

namespace porter::gui {

SetCurrentCommand::SetCurrentCommand(SceneDocument& doc, porter::SceneConfig before, porter::SceneConfig after,
                                     const QString& text, long mergeKey)
    : EditCommand(doc, text), before_(std::move(before)), after_(std::move(after)), mergeKey_(mergeKey) {}

void SetCurrentCommand::undo() { doc_.applyCurrent(before_); }
void SetCurrentCommand::redo() { doc_.applyCurrent(after_); }

bool SetCurrentCommand::mergeWith(const QUndoCommand* other) {
  const auto* o = static_cast<const SetCurrentCommand*>(other);
  if (o->mergeKey_ != mergeKey_) return false;
  after_ = o->after_;
  return true;
}

SetEndpointCommand::SetEndpointCommand(SceneDocument& doc, Which which, porter::SceneConfig after)
    : EditCommand(doc, which == Which::Start ? QObject::tr("Set start") : QObject::tr("Set goal")),
      which_(which),
      before_(which == Which::Start ? doc.scene().start : doc.scene().goal),
      after_(std::move(after)) {}

void SetEndpointCommand::undo() {
  if (which_ == Which::Start) doc_.applyStart(before_);
  else doc_.applyGoal(before_);
}

void SetEndpointCommand::redo() {
  if (which_ == Which::Start) doc_.applyStart(after_);
  else doc_.applyGoal(after_);
}

EnvironmentItemCommand::EnvironmentItemCommand(SceneDocument& doc, porter::EnvironmentItem item)
    : EditCommand(doc, QObject::tr("Add %1").arg(QString::fromStdString(item.name))),
      adding_(true),
      index_(static_cast<int>(doc.scene().environment.size())),
      item_(std::move(item)) {}

EnvironmentItemCommand::EnvironmentItemCommand(SceneDocument& doc, int index)
    : EditCommand(doc, QObject::tr("Remove %1").arg(QString::fromStdString(doc.scene().environment[index].name))),
      adding_(false),
      index_(index) {}

void EnvironmentItemCommand::insert() { doc_.applyInsertItem(index_, item_); }
void EnvironmentItemCommand::remove() { item_ = doc_.applyRemoveItem(index_); }
void EnvironmentItemCommand::undo() { adding_ ? remove() : insert(); }
void EnvironmentItemCommand::redo() { adding_ ? insert() : remove(); }

SetItemPoseCommand::SetItemPoseCommand(SceneDocument& doc, int index, porter::Pose after, long mergeKey)
    : EditCommand(doc, QObject::tr("Move %1").arg(QString::fromStdString(doc.scene().environment[index].name))),
      index_(index),
      before_(doc.scene().environment[index].pose),
      after_(after),
      mergeKey_(mergeKey) {}

void SetItemPoseCommand::undo() { doc_.applyItemPose(index_, before_); }
void SetItemPoseCommand::redo() { doc_.applyItemPose(index_, after_); }

bool SetItemPoseCommand::mergeWith(const QUndoCommand* other) {
  const auto* o = static_cast<const SetItemPoseCommand*>(other);
  if (o->mergeKey_ != mergeKey_ || o->index_ != index_) return false;
  after_ = o->after_;
  return true;
}

}  // namespace porter::gui
