#include "gui/main_window.hpp"

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QStatusBar>

#include <exception>
#include <stdexcept>

#include "core/scene.hpp"
#include "core/scene_json.hpp"
#include "gui/log_panel.hpp"
#include "gui/scene_drawing.hpp"
#include "gui/scene_tree.hpp"
#include "gui/scene_view.hpp"

namespace porter::gui {

namespace {
constexpr int kStatusMs = 5000;  // how long transient status-bar messages stay
}

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setObjectName("mainWindow");
  view_ = new SceneView(this);
  setCentralWidget(view_);
  createDocks();
  createMenus();
  statusBar()->showMessage(tr("Ready"));
  resize(1200, 760);
  updateTitle();
  log_->info(tr("Porter studio started."));
}

MainWindow::~MainWindow() = default;

void MainWindow::createDocks() {
  auto dock = [this](const QString& title, const QString& name, QWidget* content, Qt::DockWidgetArea area) {
    auto* d = new QDockWidget(title, this);
    d->setObjectName(name);
    d->setWidget(content);
    addDockWidget(area, d);
    return d;
  };
  tree_ = new SceneTree;
  QDockWidget* sceneDock = dock(tr("Scene"), "sceneDock", tree_, Qt::LeftDockWidgetArea);

  // Placeholder until there is a selection to edit.
  auto* properties = new QWidget;
  properties->setObjectName("propertiesPanel");
  auto* form = new QFormLayout(properties);
  form->addRow(new QLabel(tr("Nothing selected.")));
  dock(tr("Properties"), "propertiesDock", properties, Qt::LeftDockWidgetArea);

  log_ = new LogPanel;
  QDockWidget* logDock = dock(tr("Log"), "logDock", log_, Qt::BottomDockWidgetArea);
  // The 3D view gets most of the window; the docks start narrow.
  resizeDocks({sceneDock}, {300}, Qt::Horizontal);
  resizeDocks({logDock}, {130}, Qt::Vertical);
}

void MainWindow::createMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->setObjectName("menuFile");
  file->addAction(tr("&New"), QKeySequence::New, this, &MainWindow::newScene);
  file->addAction(tr("&Open…"), QKeySequence::Open, this, &MainWindow::openWithDialog)->setObjectName("actionOpen");
  file->addAction(tr("&Save"), QKeySequence::Save, this, [this] {
    if (scene_) saveScene(currentFile_);
    else statusBar()->showMessage(tr("Nothing to save: no scene is open"), kStatusMs);
  });
  file->addAction(tr("Save &As…"), QKeySequence::SaveAs, this, &MainWindow::saveWithDialog);
  recentMenu_ = file->addMenu(tr("&Recent files"));
  connect(recentMenu_, &QMenu::aboutToShow, this, &MainWindow::rebuildRecentMenu);
  rebuildRecentMenu();  // so the menu is enabled or not from the start
  file->addSeparator();
  file->addAction(tr("&Export…"), this, [this] { notAvailable(tr("Export")); });
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

  QMenu* view = menuBar()->addMenu(tr("&View"));
  view->setObjectName("menuView");
  struct Entry {
    StandardView v;
    const char* text;
    const char* name;
    const char* key;
  };
  const Entry entries[] = {{StandardView::Top, QT_TR_NOOP("&Top"), "actionViewTop", "Ctrl+1"},
                           {StandardView::Front, QT_TR_NOOP("&Front"), "actionViewFront", "Ctrl+2"},
                           {StandardView::Side, QT_TR_NOOP("&Side"), "actionViewSide", "Ctrl+3"},
                           {StandardView::Iso, QT_TR_NOOP("&Iso"), "actionViewIso", "Ctrl+4"}};
  for (const Entry& e : entries) {
    QAction* a = view->addAction(tr(e.text), QKeySequence(e.key), this, [this, v = e.v] { showStandardView(v); });
    a->setObjectName(e.name);
  }
  view->addSeparator();
  view->addAction(tr("Frame &all"), QKeySequence("Ctrl+0"), view_, &SceneView::frameAll)
      ->setObjectName("actionFrameAll");
  QAction* grid = view->addAction(tr("&Grid and axes"));
  grid->setObjectName("actionGrid");
  grid->setCheckable(true);
  grid->setChecked(true);
  connect(grid, &QAction::toggled, view_, &SceneView::setDecorationsVisible);
  cutAway_ = view->addAction(tr("&Cut away above the characters"));
  cutAway_->setObjectName("actionCutAway");
  cutAway_->setCheckable(true);
  cutAway_->setChecked(true);
  connect(cutAway_, &QAction::toggled, this, [this](bool on) {
    if (!drawing_) return;
    drawing_->setCutAway(on);
    view_->update();
  });
  view->addSeparator();
  for (QDockWidget* d : findChildren<QDockWidget*>()) view->addAction(d->toggleViewAction());

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&About Porter studio"), this, [this] {
    QMessageBox::about(this, tr("About Porter studio"),
                       tr("<b>Porter studio</b> %1<p>Plans and animates characters that cooperate to carry a bulky "
                          "object through a cluttered environment (Esteves, Arechavaleta, Pettré, Laumond, "
                          "ACM TOG 2006).</p>")
                           .arg(QApplication::applicationVersion()));
  });
  help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);
}

void MainWindow::rebuildRecentMenu() {
  recentMenu_->clear();
  for (const QString& path : recent_.files())
    recentMenu_->addAction(QFileInfo(path).fileName(), this, [this, path] { openScene(path); })->setToolTip(path);
  if (!recent_.files().isEmpty()) {
    recentMenu_->addSeparator();
    recentMenu_->addAction(tr("Clear list"), this, [this] { recent_.clear(); });
  }
  recentMenu_->setEnabled(!recent_.files().isEmpty());
}

void MainWindow::notAvailable(const QString& what) {
  const QString message = tr("%1: not available yet").arg(what);
  statusBar()->showMessage(message, kStatusMs);
  log_->info(message);
}

void MainWindow::updateTitle() {
  const QString name = currentFile_.isEmpty() ? tr("untitled") : QFileInfo(currentFile_).fileName();
  setWindowTitle(tr("%1 — Porter studio").arg(name));
}

void MainWindow::newScene() {
  currentFile_.clear();
  view_->setSceneRoot(nullptr);
  drawing_.reset();
  scene_.reset();
  tree_->showPlaceholder();
  updateTitle();
  statusBar()->showMessage(tr("New scene"), kStatusMs);
}

void MainWindow::openWithDialog() {
  const QString dir = currentFile_.isEmpty() ? QString() : QFileInfo(currentFile_).absolutePath();
  const QString path =
      QFileDialog::getOpenFileName(this, tr("Open scene"), dir, tr("Porter scenes (*.json);;All files (*)"));
  if (!path.isEmpty()) openScene(path);
}

bool MainWindow::openScene(const QString& path) {
  const QString absolute = QFileInfo(path).absoluteFilePath();
  std::unique_ptr<porter::Scene> scene;
  std::unique_ptr<SceneDrawing> drawing;
  try {
    if (!QFileInfo::exists(absolute)) throw std::runtime_error(absolute.toStdString() + ": no such file");
    scene = std::make_unique<porter::Scene>(porter::loadScene(absolute.toStdString()));
    drawing = std::make_unique<SceneDrawing>(*scene);
  } catch (const std::exception& e) {
    // porter::Error already names the file and the JSON path of the culprit.
    log_->error(tr("Cannot open scene: %1").arg(QString::fromStdString(e.what())));
    statusBar()->showMessage(tr("Cannot open %1").arg(QFileInfo(path).fileName()), kStatusMs);
    return false;
  }
  drawing->setCutAway(cutAway_->isChecked());
  view_->setSceneRoot(drawing->node());
  scene_ = std::move(scene);
  drawing_ = std::move(drawing);
  currentFile_ = absolute;
  recent_.add(absolute);
  tree_->showScene(*scene_);
  view_->frameAll();
  updateTitle();
  log_->info(tr("Opened %1: %2 environment items (%3 triangles), %4 characters")
                 .arg(absolute)
                 .arg(scene_->environment.size())
                 .arg(porter::environmentPolygons(*scene_))
                 .arg(scene_->characters.size()));
  log_->info(tr("View > Cut away hides the environment above %1 m.").arg(drawing_->cutHeight(), 0, 'f', 2));
  statusBar()->showMessage(tr("Opened %1").arg(QFileInfo(absolute).fileName()), kStatusMs);
  return true;
}

bool MainWindow::saveScene(const QString& path) {
  if (!scene_) {
    log_->error(tr("Cannot save: no scene is open"));
    return false;
  }
  const QString absolute = QFileInfo(path).absoluteFilePath();
  try {
    porter::saveScene(*scene_, absolute.toStdString());
  } catch (const std::exception& e) {
    log_->error(tr("Cannot save scene: %1").arg(QString::fromStdString(e.what())));
    return false;
  }
  // Relative mesh and character paths now resolve against the new file.
  scene_->sourceFile = absolute.toStdString();
  currentFile_ = absolute;
  recent_.add(absolute);
  updateTitle();
  log_->info(tr("Saved %1").arg(absolute));
  statusBar()->showMessage(tr("Saved %1").arg(QFileInfo(absolute).fileName()), kStatusMs);
  return true;
}

void MainWindow::saveWithDialog() {
  if (!scene_) {
    statusBar()->showMessage(tr("Nothing to save: no scene is open"), kStatusMs);
    return;
  }
  const QString path =
      QFileDialog::getSaveFileName(this, tr("Save scene as"), currentFile_, tr("Porter scenes (*.json)"));
  if (!path.isEmpty()) saveScene(path);
}

void MainWindow::showStandardView(StandardView v) {
  view_->setStandardView(v);
  statusBar()->showMessage(tr("View: %1").arg(QString::fromLatin1(standardViewName(v))), kStatusMs);
}

}  // namespace porter::gui
