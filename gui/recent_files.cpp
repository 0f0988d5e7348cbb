#include "gui/recent_files.hpp"

#include <QFileInfo>
#include <QSettings>

namespace porter::gui {

namespace {
const char* const kKey = "recentFiles";
}

RecentFiles::RecentFiles() { files_ = QSettings().value(kKey).toStringList(); }

void RecentFiles::add(const QString& path) {
  const QString absolute = QFileInfo(path).absoluteFilePath();
  files_.removeAll(absolute);
  files_.prepend(absolute);
  while (files_.size() > kMaxEntries) files_.removeLast();
  save();
}

void RecentFiles::clear() {
  files_.clear();
  save();
}

void RecentFiles::save() const { QSettings().setValue(kKey, files_); }

}  // namespace porter::gui
