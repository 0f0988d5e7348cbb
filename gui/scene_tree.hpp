#pragma once
// The "Scene" dock: the parts of a scene as a tree. A placeholder until core has a Scene to list.
#include <QTreeWidget>

namespace porter::gui {

class SceneTree : public QTreeWidget {
  Q_OBJECT
public:
  explicit SceneTree(QWidget* parent = nullptr);
  /// Back to the empty top-level items: Environment, Object, Characters, Start, Goal.
  /// (Not called reset(): that would override QAbstractItemView's virtual slot, which clear() calls.)
  void showPlaceholder();
};

}  // namespace porter::gui
