#pragma once
// The undoable edits of a SceneDocument. Each command stores the values before and after, so undo and redo
// are plain assignments; commands that only move the current (not saved) configuration say so, which keeps the
// "modified" flag about the file.
#include <QUndoCommand>

#include <optional>

#include "core/scene.hpp"

namespace porter::gui {

class SceneDocument;

/// Base of every scene edit.
class EditCommand : public QUndoCommand {
public:
  EditCommand(SceneDocument& doc, const QString& text) : QUndoCommand(text), doc_(doc) {}
  /// True when the edit changes what the scene file holds.
  virtual bool changesFile() const = 0;

protected:
  SceneDocument& doc_;
};

/// Moves the current configuration (the one shown and edited). Consecutive commands with the same merge key
/// (one slider drag, one dragger drag) become one undo step.
class SetCurrentCommand : public EditCommand {
public:
  static constexpr int kId = 1;
  /// mergeKey < 0: never merged.
  SetCurrentCommand(SceneDocument& doc, porter::SceneConfig before, porter::SceneConfig after, const QString& text,
                    long mergeKey = -1);
  void undo() override;
  void redo() override;
  int id() const override { return mergeKey_ < 0 ? -1 : kId; }
  bool mergeWith(const QUndoCommand* other) override;
  bool changesFile() const override { return false; }

private:
  porter::SceneConfig before_, after_;
  long mergeKey_;
};

/// Replaces the scene's start or goal configuration.
class SetEndpointCommand : public EditCommand {
public:
  enum class Which { Start, Goal };
  SetEndpointCommand(SceneDocument& doc, Which which, porter::SceneConfig after);
  void undo() override;
  void redo() override;
  bool changesFile() const override { return true; }

private:
  Which which_;
  porter::SceneConfig before_, after_;
};

/// Inserts an environment item (its mesh derived) at `index`, or removes the item there.
class EnvironmentItemCommand : public EditCommand {
public:
  /// Adds `item` at the end.
  EnvironmentItemCommand(SceneDocument& doc, porter::EnvironmentItem item);
  /// Removes the item at `index`.
  EnvironmentItemCommand(SceneDocument& doc, int index);
  void undo() override;
  void redo() override;
  bool changesFile() const override { return true; }

private:
  void insert();
  void remove();
  bool adding_;
  int index_;
  porter::EnvironmentItem item_;
};

/// Moves an environment item.
class SetItemPoseCommand : public EditCommand {
public:
  static constexpr int kId = 2;
  SetItemPoseCommand(SceneDocument& doc, int index, porter::Pose after, long mergeKey = -1);
  void undo() override;
  void redo() override;
  int id() const override { return mergeKey_ < 0 ? -1 : kId; }
  bool mergeWith(const QUndoCommand* other) override;
  bool changesFile() const override { return true; }

private:
  int index_;
  porter::Pose before_, after_;
  long mergeKey_;
};

}  // namespace porter::gui
