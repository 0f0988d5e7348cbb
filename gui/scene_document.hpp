#pragma once
// The scene being edited: the porter::Scene, the current configuration (the one shown, moved by sliders and
// draggers, not saved), the file it belongs to and the undo stack every edit goes through.
#include <QObject>
#include <QString>
#include <QUndoStack>

#include <memory>

#include "core/scene.hpp"

namespace porter::gui {

class SceneDocument : public QObject {
  Q_OBJECT
public:
  /// `scene` with its assets loaded; `file` is where Save writes (empty: untitled). The current configuration
  /// starts at scene->start.
  SceneDocument(std::unique_ptr<porter::Scene> scene, QString file, QObject* parent = nullptr);
  ~SceneDocument() override;

  const porter::Scene& scene() const { return *scene_; }
  const porter::SceneConfig& current() const { return current_; }
  QUndoStack* undoStack() { return &stack_; }
  const QString& file() const { return file_; }

  /// True when an edit since the last save (or the opening) changes what the file would hold. Moving the
  /// current configuration alone does not.
  bool isModified() const;
  /// Records that the scene was written to `path` (absolute): it becomes the file, and the state the clean one.
  void markSaved(const QString& path);
  /// Marks a document read back from a recovery file: modified until saved, whatever the undo stack says.
  void markRecovered();

  /// Reduced coordinate i (toReducedVector's order) of the current configuration.
  double currentDof(int i) const;
  /// Edits: each pushes one undoable command.
  /// Sets reduced coordinate i of the current configuration. Calls between two endMerge() merge into one step.
  void setCurrentDof(int i, double value);
  /// Moves the current configuration (a dragger, the tree); merged like setCurrentDof when `merge`.
  void setCurrent(const porter::SceneConfig& c, const QString& text, bool merge = false);
  /// Ends a run of merged edits (slider released, dragger let go).
  void endMerge() { ++mergeSession_; }
  void setStartFromCurrent();
  void setGoalFromCurrent();
  /// Adds an environment item (its mesh is derived here). Throws porter::Error when a shape cannot be
  /// tessellated or its file read; nothing is pushed then.
  void addEnvironmentItem(porter::EnvironmentItem item);
  void removeEnvironmentItem(int index);
  void setItemPose(int index, const porter::Pose& pose, bool merge = false);

  /// Used by the commands: change the state and notify, without touching the undo stack.
  void applyCurrent(const porter::SceneConfig& c);
  void applyStart(const porter::SceneConfig& c);
  void applyGoal(const porter::SceneConfig& c);
  void applyInsertItem(int index, porter::EnvironmentItem item);
  porter::EnvironmentItem applyRemoveItem(int index);
  void applyItemPose(int index, const porter::Pose& pose);

signals:
  void currentChanged();
  /// Start or goal changed.
  void endpointsChanged();
  /// Items were added, removed or moved: drawings and collision worlds must be rebuilt.
  void environmentChanged();
  void modifiedChanged(bool modified);

private:
  void updateModified();

  std::unique_ptr<porter::Scene> scene_;
  porter::SceneConfig current_;
  QString file_;
  QUndoStack stack_;
  long mergeSession_ = 0;
  bool modified_ = false;
  bool recovered_ = false;
};

/// The mesh of an environment item: every shape tessellated in the item frame, files resolved against
/// `baseFile`. Throws porter::Error as primitiveMesh does.
porter::MeshPtr environmentItemMesh(const porter::EnvironmentItem& item, const std::string& baseFile);

}  // namespace porter::gui
