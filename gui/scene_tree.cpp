#include "gui/scene_tree.hpp"

#include <QHeaderView>

namespace porter::gui {

SceneTree::SceneTree(QWidget* parent) : QTreeWidget(parent) {
  setObjectName("sceneTree");
  setHeaderHidden(true);
  setColumnCount(1);
  showPlaceholder();
}

void SceneTree::showPlaceholder() {
  clear();
  for (const char* name : {"Environment", "Object", "Characters", "Start", "Goal"})
    addTopLevelItem(new QTreeWidgetItem(QStringList{QString::fromLatin1(name)}));
}

}  // namespace porter::gui
