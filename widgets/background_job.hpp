#pragma once
// The studio's one runner of background work, as COLMAP's ThreadControlWidget runs any job: the
// job runs on a worker thread with a Progress (its reports, the cancel flag); what it returns or
// throws reaches the GUI thread through a queued call, and its reports through the queued
// progressed() signal, so the worker never touches a widget. Every panel that computes in the
// background (fusion, matching, the candidates overlay) owns one and runs its jobs through it.

#include <atomic>
#include <exception>
#include <functional>
#include <memory>
#include <optional>

#include <QFuture>
#include <QObject>
#include <QString>

#include "util/progress.hpp"

namespace mvreid {

// What a job ended with: its result, or what it threw instead.
template <class Result>
struct JobOutcome {
  std::optional<Result> result;
  std::exception_ptr error;  // Cancelled when the job saw its cancel flag

  bool cancelled() const;
  // The error's what() ("" without one).
  QString message() const;
};

bool jobCancelled(const std::exception_ptr& error);
QString jobErrorText(const std::exception_ptr& error);

class BackgroundJob : public QObject {
  Q_OBJECT
 public:
  explicit BackgroundJob(QObject* parent = nullptr);
  // Cancels the job and waits for it: a job never outlives its runner.
  ~BackgroundJob() override;

  // Runs `work` on a worker thread, then `done` with its outcome on this object's thread (the
  // GUI's). One job at a time: returns false, running nothing, while another runs.
  template <class Result>
  bool run(std::function<Result(const Progress&)> work, std::function<void(JobOutcome<Result>)> done) {
    auto outcome = std::make_shared<JobOutcome<Result>>();
    return start(
        [work = std::move(work), outcome](const Progress& progress) {
          try {
            outcome->result.emplace(work(progress));
          } catch (...) {
            outcome->error = std::current_exception();
          }
        },
        [outcome, done = std::move(done)] { done(std::move(*outcome)); });
  }

  bool running() const { return running_; }
  // The job's Progress says cancelled from now on (core's long work stops at its next check).
  void cancel();
  // Blocks until the job ended and its `done` ran (tests, closing).
  void wait();
  // Cancels the job, waits for its worker and drops its outcome: what it was for is gone (a
  // dataset replaced, other options).
  void abandon();

 signals:
  // The job's Progress reports, in order, on this object's thread.
  void progressed(qint64 done, qint64 total, const QString& label);
  void runningChanged(bool running);

 private:
  bool start(std::function<void(const Progress&)> work, std::function<void()> deliver);
  void finish(quint64 generation);

  bool running_ = false;
  quint64 generation_ = 0;
  std::shared_ptr<std::atomic<bool>> cancel_;
  std::function<void()> deliver_;
  QFuture<void> future_;
};

template <class Result>
bool JobOutcome<Result>::cancelled() const {
  return jobCancelled(error);
}

template <class Result>
QString JobOutcome<Result>::message() const {
  return jobErrorText(error);
}

}  // namespace mvreid
