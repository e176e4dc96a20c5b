#include "widgets/background_job.hpp"

#include <QtConcurrent>

namespace mvreid {

bool jobCancelled(const std::exception_ptr& error) {
  if (!error) return false;
  try {
    std::rethrow_exception(error);
  } catch (const Cancelled&) {
    return true;
  } catch (...) {
    return false;
  }
}

QString jobErrorText(const std::exception_ptr& error) {
  if (!error) return {};
  try {
    std::rethrow_exception(error);
  } catch (const std::exception& e) {
    return QString::fromStdString(e.what());
  } catch (...) {
    return QStringLiteral("unknown error");
  }
}

BackgroundJob::BackgroundJob(QObject* parent) : QObject(parent) {}

BackgroundJob::~BackgroundJob() {
  cancel();
  future_.waitForFinished();
}

bool BackgroundJob::start(std::function<void(const Progress&)> work, std::function<void()> deliver) {
  if (running_) return false;
  running_ = true;
  const quint64 generation = ++generation_;
  cancel_ = std::make_shared<std::atomic<bool>>(false);
  deliver_ = std::move(deliver);
  Progress progress;
  progress.cancel = cancel_.get();
  // Queued to this object: a report never runs on the worker's thread (nor after its job).
  progress.report = [this, generation](std::size_t done, std::size_t total, const std::string& label) {
    QMetaObject::invokeMethod(
        this,
        [this, generation, done, total, text = QString::fromStdString(label)] {
          if (generation == generation_) emit progressed(qint64(done), qint64(total), text);
        },
        Qt::QueuedConnection);
  };
  emit runningChanged(true);
  // The flag lives as long as the worker, even if another job replaced cancel_ meanwhile.
  future_ = QtConcurrent::run([this, work = std::move(work), progress, flag = cancel_, generation] {
    work(progress);
    QMetaObject::invokeMethod(this, [this, generation] { finish(generation); }, Qt::QueuedConnection);
  });
  return true;
}

void BackgroundJob::cancel() {
  if (cancel_) cancel_->store(true);
}

void BackgroundJob::wait() {
  future_.waitForFinished();
  // The reports still queued come first, as they would have.
  QCoreApplication::sendPostedEvents(this, QEvent::MetaCall);
  finish(generation_);
}

void BackgroundJob::abandon() {
  cancel();
  future_.waitForFinished();
  if (!running_) return;
  running_ = false;
  deliver_ = nullptr;
  ++generation_;  // its queued finish finds another generation
  emit runningChanged(false);
}

void BackgroundJob::finish(quint64 generation) {
  if (generation != generation_ || !running_) return;  // delivered already (wait), or an older job
  future_.waitForFinished();
  running_ = false;
  const std::function<void()> deliver = std::move(deliver_);
  deliver_ = nullptr;
  emit runningChanged(false);
  if (deliver) deliver();
}

}  // namespace mvreid
