#include "gui/log_panel.hpp"

#include <QScrollBar>
#include <QTextBlock>
#include <QTextCharFormat>
#include <QTextCursor>
#include <QTime>

namespace porter::gui {

LogPanel::LogPanel(QWidget* parent) : QPlainTextEdit(parent) {
  setObjectName("logPanel");
  setReadOnly(true);
  setMaximumBlockCount(5000);  // a long session must not grow without bound
  setLineWrapMode(QPlainTextEdit::NoWrap);
}

QColor LogPanel::colour(Level level) {
  switch (level) {
    case Level::Info: return QColor(0x20, 0x20, 0x20);
    case Level::Warning: return QColor(0xb0, 0x6a, 0x00);
    case Level::Error: return QColor(0xc0, 0x00, 0x00);
  }
  return {};
}

void LogPanel::append(Level level, const QString& message) {
  if (level == Level::Error) ++errors_;
  QTextCharFormat format;
  format.setForeground(colour(level));
  // A cursor with an explicit format keeps the colour as data, so it survives without HTML parsing.
  QTextCursor cursor(document());
  cursor.movePosition(QTextCursor::End);
  if (!document()->isEmpty()) cursor.insertBlock();
  cursor.insertText(QTime::currentTime().toString("HH:mm:ss  ") + message, format);
  verticalScrollBar()->setValue(verticalScrollBar()->maximum());
}

}  // namespace porter::gui
