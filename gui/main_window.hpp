#pragma once
// The studio's main window: the 3D view in the centre, Scene / Properties / Log docks, File, View and Help menus.
#include <QMainWindow>
#include <QString>

#include <memory>

#include "gui/recent_files.hpp"
#include "gui/standard_view.hpp"

class QAction;
class QMenu;

namespace porter {
struct Scene;
}

namespace porter::gui {

class LogPanel;
class SceneDrawing;
class SceneTree;
class SceneView;

class MainWindow : public QMainWindow {
  Q_OBJECT
public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  SceneView* sceneView() const { return view_; }
  LogPanel* logPanel() const { return log_; }
  SceneTree* sceneTree() const { return tree_; }
  /// Absolute path of the open scene, empty for a new one.
  const QString& currentFile() const { return currentFile_; }
  /// The open scene, null when none is.
  const porter::Scene* scene() const { return scene_.get(); }

public slots:
  /// Loads the scene file at `path` (porter::loadScene) and shows it. On failure the reason goes to the log
  /// in red, the current scene stays and false is returned.
  bool openScene(const QString& path);
  /// Writes the open scene to `path` (porter::saveScene), which becomes the current file. Errors go to the
  /// log in red and return false.
  bool saveScene(const QString& path);
  void newScene();
  void openWithDialog();
  void saveWithDialog();
  void showStandardView(porter::gui::StandardView view);

private:
  void createMenus();
  void createDocks();
  void rebuildRecentMenu();
  void notAvailable(const QString& what);
  void updateTitle();

  SceneView* view_ = nullptr;
  LogPanel* log_ = nullptr;
  SceneTree* tree_ = nullptr;
  QMenu* recentMenu_ = nullptr;
  QAction* cutAway_ = nullptr;
  RecentFiles recent_;
  QString currentFile_;
  std::unique_ptr<porter::Scene> scene_;
  std::unique_ptr<SceneDrawing> drawing_;
};

}  // namespace porter::gui
