#pragma once
// The "Scene" dock: the parts of a scene as a tree (Environment, Object, Characters, Start, Goal).
#include <QTreeWidget>

namespace porter {
struct Scene;
}

namespace porter::gui {

class SceneTree : public QTreeWidget {
  Q_OBJECT
public:
  explicit SceneTree(QWidget* parent = nullptr);
  /// The five top-level items, empty.
  /// (Not called reset(): that would override QAbstractItemView's virtual slot, which clear() calls.)
  void showPlaceholder();
  /// The five top-level items filled from `scene`.
  void showScene(const porter::Scene& scene);

private:
  QTreeWidgetItem* top(int i) const { return topLevelItem(i); }
};

}  // namespace porter::gui
