#pragma once
// The File > Recent files list, most recent first, kept in the user's QSettings between sessions.
#include <QStringList>

namespace porter::gui {

class RecentFiles {
public:
  static constexpr int kMaxEntries = 8;

  /// Reads the list from QSettings (organisation and application names of the QApplication).
  RecentFiles();

  const QStringList& files() const { return files_; }
  /// Moves `path` (made absolute) to the front, drops the oldest beyond kMaxEntries and saves.
  void add(const QString& path);
  void clear();

private:
  void save() const;
  QStringList files_;
};

}  // namespace porter::gui
