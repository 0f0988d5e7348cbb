#pragma once
// Runs one long job (learning a roadmap, a pipeline stage) on a thread of its own, so that the window stays
// responsive; the job reports progress and ends through queued signals, and Cancel makes its StopFn true.
#include <QObject>
#include <QString>

#include <atomic>
#include <functional>
#include <thread>

namespace porter::gui {

class StageWorker : public QObject {
  Q_OBJECT
public:
  /// The job: returns true on success, or false with `message` set; it must poll `stop` and may call `report`.
  using Job = std::function<bool(const std::function<bool()>& stop, const std::function<void(double)>& report,
                                 QString& message)>;

  explicit StageWorker(QObject* parent = nullptr);
  ~StageWorker() override;  ///< cancels and joins a running job

  /// Starts `job` under `name`; false when a job is already running.
  bool start(const QString& name, Job job);
  bool running() const { return running_; }
  /// Asks the running job to stop (its StopFn turns true); finished() still follows.
  void cancel() { cancel_ = true; }
  bool cancelRequested() const { return cancel_; }
  /// Blocks until the running job has ended and its finished() was delivered (tests, shutdown).
  void wait();

signals:
  /// From the job's thread, delivered queued: fraction done in [0, 1].
  void progress(double fraction);
  /// The job ended (ok: it returned true; cancelled: Cancel was asked for). seconds: wall time.
  void finished(QString name, bool ok, bool cancelled, QString message, double seconds);

private:
  std::thread thread_;
  std::atomic<bool> cancel_{false};
  bool running_ = false;  // GUI thread only
};

}  // namespace porter::gui
