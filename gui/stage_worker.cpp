#include "gui/stage_worker.hpp"

#include <QCoreApplication>
#include <QMetaObject>
#include <QThread>

#include <chrono>
#include <exception>

namespace porter::gui {

StageWorker::StageWorker(QObject* parent) : QObject(parent) {}

StageWorker::~StageWorker() {
  cancel_ = true;
  if (thread_.joinable()) thread_.join();
}

bool StageWorker::start(const QString& name, Job job) {
  if (running_) return false;
  if (thread_.joinable()) thread_.join();  // the last job has ended: its finished() was delivered
  running_ = true;
  cancel_ = false;
  thread_ = std::thread([this, name, job = std::move(job)] {
    const auto t0 = std::chrono::steady_clock::now();
    QString message;
    bool ok = false;
    try {
      ok = job([this] { return cancel_.load(); }, [this](double f) { emit progress(f); }, message);
    } catch (const std::exception& e) {
      // porter::Error names the file and field; it must reach the log, not end the program.
      message = QString::fromStdString(e.what());
      ok = false;
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const bool cancelled = cancel_.load();
    // running_ turns false on the GUI thread, right before the receivers hear of the end.
    QMetaObject::invokeMethod(
        this,
        [this, name, ok, cancelled, message, seconds] {
          running_ = false;
          emit finished(name, ok, cancelled, message, seconds);
        },
        Qt::QueuedConnection);
  });
  return true;
}

void StageWorker::wait() {
  while (running_) {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    QThread::msleep(5);
  }
}

}  // namespace porter::gui
