#pragma once
// The "Log" dock's text: one line per message, warnings in amber, errors in red.
#include <QColor>
#include <QPlainTextEdit>

namespace porter::gui {

class LogPanel : public QPlainTextEdit {
  Q_OBJECT
public:
  enum class Level { Info, Warning, Error };

  explicit LogPanel(QWidget* parent = nullptr);

  /// The colour lines of `level` are written in.
  static QColor colour(Level level);

  int errorCount() const { return errors_; }

public slots:
  void append(porter::gui::LogPanel::Level level, const QString& message);
  void info(const QString& message) { append(Level::Info, message); }
  void warning(const QString& message) { append(Level::Warning, message); }
  void error(const QString& message) { append(Level::Error, message); }

private:
  int errors_ = 0;
};

}  // namespace porter::gui
