// The studio's background-job runner: the job runs on another thread, its reports and its outcome
// (result, error, cancellation) reach the GUI thread in order, one job at a time, and an abandoned
// job's outcome is dropped. The worker is held at a gate the test opens, so nothing depends on time.

#include <condition_variable>
#include <mutex>
#include <stdexcept>

#include <QSignalSpy>
#include <QThread>
#include <QtTest>

#include "widgets/background_job.hpp"

using namespace mvreid;

namespace {

// A worker waits here until the test opens it.
class Gate {
 public:
  void open() {
    std::lock_guard lock(mutex_);
    open_ = true;
    changed_.notify_all();
  }
  void pass() {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [this] { return open_; });
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  bool open_ = false;
};

}  // namespace

class BackgroundJobTest : public QObject {
  Q_OBJECT

private slots:
  void resultAndReportsReachTheGuiThreadInOrder() {
    BackgroundJob job;
    QSignalSpy reports(&job, &BackgroundJob::progressed);
    Gate gate;
    QThread* worker = nullptr;
    QThread* delivered = nullptr;
    std::optional<int> result;
    QVERIFY(job.run<int>(
        [&](const Progress& progress) {
          worker = QThread::currentThread();
          gate.pass();
          for (std::size_t i = 1; i <= 3; ++i) progress(i, 3, "step " + std::to_string(i));
          return 42;
        },
        [&](JobOutcome<int> done) {
          delivered = QThread::currentThread();
          result = done.result;
          QVERIFY(!done.error);
        }));
    QVERIFY(job.running());
    // One job at a time.
    QVERIFY(!job.run<int>([](const Progress&) { return 0; }, [](JobOutcome<int>) { QFAIL("a second job ran"); }));
    gate.open();
    job.wait();
    QVERIFY(!job.running());
    QCOMPARE(result, std::optional<int>(42));
    QCOMPARE(delivered, QThread::currentThread());
    QVERIFY(worker && worker != QThread::currentThread());
    QCOMPARE(reports.size(), 3);
    for (int i = 0; i < 3; ++i) {
      QCOMPARE(reports[i][0].toLongLong(), qint64(i + 1));
      QCOMPARE(reports[i][1].toLongLong(), qint64(3));
      QCOMPARE(reports[i][2].toString(), QString("step %1").arg(i + 1));
    }
  }

  void errorsAndCancellationAreTheOutcome() {
    BackgroundJob job;
    QString message;
    job.run<int>([](const Progress&) -> int { throw Error("f.json", "", "k", "too large"); },
                 [&](JobOutcome<int> done) {
                   QVERIFY(!done.result);
                   QVERIFY(!done.cancelled());
                   message = done.message();
                 });
    job.wait();
    QCOMPARE(message, QString::fromStdString(Error("f.json", "", "k", "too large").what()));

    Gate gate;
    bool cancelled = false;
    job.run<int>(
        [&](const Progress& progress) {
          gate.pass();
          progress.throwIfCancelled();
          return 1;
        },
        [&](JobOutcome<int> done) { cancelled = done.cancelled() && !done.result; });
    job.cancel();
    gate.open();
    job.wait();
    QVERIFY(cancelled);
  }

  void anAbandonedJobDeliversNothing() {
    BackgroundJob job;
    Gate gate;
    bool sawCancel = false;
    job.run<int>(
        [&](const Progress& progress) {
          gate.pass();
          sawCancel = progress.cancelled();
          return 7;
        },
        [](JobOutcome<int>) { QFAIL("an abandoned job's outcome arrived"); });
    job.cancel();  // before the gate opens, so the worker sees it
    gate.open();
    job.abandon();
    QVERIFY(!job.running());
    QVERIFY(sawCancel);
    // Whatever it queued is discarded; the runner takes the next job.
    QCoreApplication::processEvents();
    int next = 0;
    QVERIFY(job.run<int>([](const Progress&) { return 8; }, [&](JobOutcome<int> done) { next = *done.result; }));
    job.wait();
    QCOMPARE(next, 8);
  }

  void theResultArrivesWithoutWaitToo() {
    BackgroundJob job;
    QSignalSpy ended(&job, &BackgroundJob::runningChanged);
    int value = 0;
    job.run<int>([](const Progress&) { return 5; }, [&](JobOutcome<int> done) { value = *done.result; });
    QTRY_COMPARE_WITH_TIMEOUT(value, 5, 60000);
    QCOMPARE(ended.size(), 2);  // running, then not
  }
};

QTEST_MAIN(BackgroundJobTest)
#include "background_job_test.moc"
