#pragma once
// The "Scene" dock: the parts of a scene as a tree (Environment, Object, Characters, Start, Goal). Selecting
// an item names the part the property panel edits.
#include <QTreeWidget>

namespace porter {
struct Scene;
}

namespace porter::gui {

/// A selectable part of a scene.
struct ScenePart {
  enum class Kind { None, EnvironmentItem, Object, Character, Start, Goal };
  Kind kind = Kind::None;
  int index = -1;  ///< EnvironmentItem, Character: index in the scene's list
  bool operator==(const ScenePart&) const = default;
};

class SceneTree : public QTreeWidget {
  Q_OBJECT
public:
  explicit SceneTree(QWidget* parent = nullptr);
  /// The five top-level items, empty.
  /// (Not called reset(): that would override QAbstractItemView's virtual slot, which clear() calls.)
  void showPlaceholder();
  /// The five top-level items filled from `scene`; the selection is kept when the part still exists.
  void showScene(const porter::Scene& scene);
  /// Selects the item of `part` (emits partSelected); false when there is none.
  bool select(const porter::gui::ScenePart& part);
  ScenePart selectedPart() const;

signals:
  void partSelected(porter::gui::ScenePart part);

private:
  QTreeWidgetItem* top(int i) const { return topLevelItem(i); }
  QTreeWidgetItem* itemOf(const ScenePart& part) const;
};

}  // namespace porter::gui
