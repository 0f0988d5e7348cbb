#pragma once
// Reading a scene file for the studio. Until core has a scene loader this checks that the file exists and is
// a JSON object, so that Open reports the errors a user can act on.
#include <QString>

namespace porter::gui {

struct SceneFileResult {
  QString path;   ///< absolute path of the file
  QString error;  ///< empty when the file was read; otherwise what went wrong, naming the file
  bool ok() const { return error.isEmpty(); }
};

SceneFileResult readSceneFile(const QString& path);

}  // namespace porter::gui
