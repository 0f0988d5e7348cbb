#include "gui/scene_tree.hpp"

#include "core/scene.hpp"

namespace porter::gui {

namespace {

enum Top { kEnvironment, kObject, kCharacters, kStart, kGoal };

QTreeWidgetItem* child(QTreeWidgetItem* parent, const QString& text) {
  return new QTreeWidgetItem(parent, QStringList{text});
}

QString describe(const porter::ObjectConfig& c) {
  return QString("object at (%1, %2, %3) m, yaw %4 rad")
      .arg(c.position.x(), 0, 'f', 2)
      .arg(c.position.y(), 0, 'f', 2)
      .arg(c.position.z(), 0, 'f', 2)
      .arg(c.yaw, 0, 'f', 2);
}

void fillConfig(QTreeWidgetItem* parent, const porter::Scene& scene, const porter::SceneConfig& c) {
  child(parent, describe(c.object));
  for (std::size_t i = 0; i < c.bases.size() && i < scene.characters.size(); ++i)
    child(parent, QString("%1 at (%2, %3) m, θ %4 rad")
                      .arg(QString::fromStdString(scene.characters[i].name))
                      .arg(c.bases[i].x(), 0, 'f', 2)
                      .arg(c.bases[i].y(), 0, 'f', 2)
                      .arg(c.bases[i].z(), 0, 'f', 2));
}

}  // namespace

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

void SceneTree::showScene(const porter::Scene& scene) {
  showPlaceholder();
  for (const porter::EnvironmentItem& item : scene.environment)
    child(top(kEnvironment), QString("%1 (%2 triangles)")
                                 .arg(QString::fromStdString(item.name))
                                 .arg(item.mesh ? item.mesh->polygonCount() : 0));
  child(top(kObject), QString::fromStdString(scene.object.name) +
                          (scene.object.keepHorizontal ? QString(" (kept horizontal)") : QString()));
  for (const porter::CharacterInstance& ci : scene.characters)
    child(top(kCharacters), QString("%1 (%2)").arg(QString::fromStdString(ci.name), QString::fromStdString(ci.type)));
  fillConfig(top(kStart), scene, scene.start);
  fillConfig(top(kGoal), scene, scene.goal);
  // The environment can hold hundreds of items; the rest is short.
  for (int i : {kObject, kCharacters, kStart, kGoal}) top(i)->setExpanded(true);
}

}  // namespace porter::gui
