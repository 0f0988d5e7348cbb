#include "gui/scene_file.hpp"

#include <QFile>
#include <QFileInfo>

#include <nlohmann/json.hpp>

namespace porter::gui {

SceneFileResult readSceneFile(const QString& path) {
  SceneFileResult r;
  const QFileInfo info(path);
  r.path = info.absoluteFilePath();
  if (!info.exists()) {
    r.error = r.path + ": no such file";
    return r;
  }
  QFile file(r.path);
  if (!info.isFile() || !file.open(QIODevice::ReadOnly)) {
    r.error = r.path + ": cannot read (" + (info.isFile() ? file.errorString() : QString("not a file")) + ")";
    return r;
  }
  const QByteArray bytes = file.readAll();
  try {
    const nlohmann::json j = nlohmann::json::parse(bytes.constBegin(), bytes.constEnd());
    if (!j.is_object()) r.error = r.path + ": expected a JSON object at the top level";
  } catch (const nlohmann::json::parse_error& e) {
    // e.byte locates the error; nlohmann's message already says what was expected.
    r.error = r.path + ": byte " + QString::number(e.byte) + ": " + QString::fromStdString(e.what());
  }
  return r;
}

}  // namespace porter::gui
