#include "gui/scene_tree.hpp"

#include <QSignalBlocker>

#include "core/scene.hpp"

namespace porter::gui {

namespace {

enum Top { kEnvironment, kObject, kCharacters, kStart, kGoal };
constexpr int kKindRole = Qt::UserRole;
constexpr int kIndexRole = Qt::UserRole + 1;

QTreeWidgetItem* child(QTreeWidgetItem* parent, const QString& text, ScenePart part = {}) {
  auto* item = new QTreeWidgetItem(parent, QStringList{text});
  item->setData(0, kKindRole, static_cast<int>(part.kind));
  item->setData(0, kIndexRole, part.index);
  return item;
}

QString describe(const porter::ObjectConfig& c) {
  return QString("object at (%1, %2, %3) m, yaw %4 rad")
      .arg(c.position.x(), 0, 'f', 2)
      .arg(c.position.y(), 0, 'f', 2)
      .arg(c.position.z(), 0, 'f', 2)
      .arg(c.yaw, 0, 'f', 2);
}

void fillConfig(QTreeWidgetItem* parent, const porter::Scene& scene, const porter::SceneConfig& c, ScenePart::Kind k) {
  child(parent, describe(c.object), {k, -1});
  for (std::size_t i = 0; i < c.bases.size() && i < scene.characters.size(); ++i)
    child(parent, QString("%1 at (%2, %3) m, θ %4 rad")
                      .arg(QString::fromStdString(scene.characters[i].name))
                      .arg(c.bases[i].x(), 0, 'f', 2)
                      .arg(c.bases[i].y(), 0, 'f', 2)
                      .arg(c.bases[i].z(), 0, 'f', 2),
          {k, -1});
}

}  // namespace

SceneTree::SceneTree(QWidget* parent) : QTreeWidget(parent) {
  setObjectName("sceneTree");
  setHeaderHidden(true);
  setColumnCount(1);
  showPlaceholder();
  connect(this, &QTreeWidget::currentItemChanged, this, [this] { emit partSelected(selectedPart()); });
}

void SceneTree::showPlaceholder() {
  clear();
  const ScenePart::Kind kinds[] = {ScenePart::Kind::None, ScenePart::Kind::None, ScenePart::Kind::None,
                                   ScenePart::Kind::Start, ScenePart::Kind::Goal};
  int i = 0;
  for (const char* name : {"Environment", "Object", "Characters", "Start", "Goal"}) {
    auto* item = new QTreeWidgetItem(QStringList{QString::fromLatin1(name)});
    item->setData(0, kKindRole, static_cast<int>(kinds[i++]));
    item->setData(0, kIndexRole, -1);
    addTopLevelItem(item);
  }
}

void SceneTree::showScene(const porter::Scene& scene) {
  const ScenePart keep = selectedPart();
  {
    const QSignalBlocker block(this);  // rebuilding is not a new selection
    showPlaceholder();
    int i = 0;
    for (const porter::EnvironmentItem& item : scene.environment)
      child(top(kEnvironment),
            QString("%1 (%2 triangles)").arg(QString::fromStdString(item.name)).arg(item.mesh ? item.mesh->polygonCount() : 0),
            {ScenePart::Kind::EnvironmentItem, i++});
    child(top(kObject), QString::fromStdString(scene.object.name) +
                            (scene.object.keepHorizontal ? QString(" (kept horizontal)") : QString()),
          {ScenePart::Kind::Object, -1});
    i = 0;
    for (const porter::CharacterInstance& ci : scene.characters)
      child(top(kCharacters), QString("%1 (%2)").arg(QString::fromStdString(ci.name), QString::fromStdString(ci.type)),
            {ScenePart::Kind::Character, i++});
    fillConfig(top(kStart), scene, scene.start, ScenePart::Kind::Start);
    fillConfig(top(kGoal), scene, scene.goal, ScenePart::Kind::Goal);
    // The environment can hold hundreds of items; the rest is short.
    for (int t : {kObject, kCharacters, kStart, kGoal}) top(t)->setExpanded(true);
    if (QTreeWidgetItem* it = itemOf(keep)) setCurrentItem(it);
  }
  if (selectedPart() != keep) emit partSelected(selectedPart());
}

ScenePart SceneTree::selectedPart() const {
  const QTreeWidgetItem* item = currentItem();
  if (!item) return {};
  return {static_cast<ScenePart::Kind>(item->data(0, kKindRole).toInt()), item->data(0, kIndexRole).toInt()};
}

QTreeWidgetItem* SceneTree::itemOf(const ScenePart& part) const {
  if (part.kind == ScenePart::Kind::None) return nullptr;
  for (int t = 0; t < topLevelItemCount(); ++t) {
    QTreeWidgetItem* parent = top(t);
    for (int c = -1; c < parent->childCount(); ++c) {
      QTreeWidgetItem* item = c < 0 ? parent : parent->child(c);
      if (item->data(0, kKindRole).toInt() == static_cast<int>(part.kind) && item->data(0, kIndexRole).toInt() == part.index)
        return item;
    }
  }
  return nullptr;
}

bool SceneTree::select(const ScenePart& part) {
  QTreeWidgetItem* item = itemOf(part);
  if (!item) return false;
  setCurrentItem(item);
  return true;
}

}  // namespace porter::gui
