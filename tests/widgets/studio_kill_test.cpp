// Crash safety of the studio (issue 7): the real mvreid-studio binary places joints through its
// annotation session and autosaves (hidden --selftest-edit-loop) and is killed with SIGKILL at
// random moments; after every kill the annotation file must parse, hold the last or the one
// next saved state (never a torn file), and miss at most the last two seconds of edits.

#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <chrono>
#include <random>
#include <sstream>

#include <QtTest>

#include "synthetic/synthetic_demo.hpp"
#include "support/kill_check.hpp"
#include "widget_test_support.hpp"
#include "widgets/annotation_session.hpp"
#include "widgets/selftest_edits.hpp"

using namespace mvreid;
namespace fs = std::filesystem;

namespace {

long long steadyNs() {
  return static_cast<long long>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch()).count());
}

// One life of the studio: started with its stdout on a pipe, read line by line.
class StudioChild {
public:
  StudioChild(const fs::path& dataset, long start, int autosaveMs, const fs::path& scratch) {
    int fds[2];
    if (::pipe(fds) != 0) return;
    pid_ = ::fork();
    if (pid_ == 0) {
      ::close(fds[0]);
      ::dup2(fds[1], STDOUT_FILENO);
      const int log = ::open((scratch / "studio.log").c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
      ::dup2(log, STDERR_FILENO);
      ::setenv("QT_QPA_PLATFORM", "offscreen", 1);
      // Recent-dataset settings stay in the test's folder.
      ::setenv("XDG_CONFIG_HOME", (scratch / "config").c_str(), 1);
      const std::string ds = dataset.string(), n = std::to_string(start), ms = std::to_string(autosaveMs);
      ::execl(MVREID_STUDIO_PATH, MVREID_STUDIO_PATH, "--dataset", ds.c_str(), "--selftest-edit-loop", n.c_str(),
              "--selftest-autosave-ms", ms.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    ::close(fds[1]);
    fd_ = fds[0];
  }
  ~StudioChild() {
    if (pid_ > 0 && !reaped_) test::killAndReap(pid_);
    if (fd_ >= 0) ::close(fd_);
  }
  bool started() const { return pid_ > 0 && fd_ >= 0; }

  // Reads what arrives until `deadlineNs` (steady clock) or until a line of `stopAt` kind.
  void pump(long long deadlineNs, const std::string& stopAt = {}) {
    for (;;) {
      const long long left = (deadlineNs - steadyNs()) / 1000000;
      pollfd p{fd_, POLLIN, 0};
      if (::poll(&p, 1, static_cast<int>(std::max(0LL, left))) <= 0) return;
      char buf[4096];
      const ssize_t n = ::read(fd_, buf, sizeof buf);
      if (n <= 0) {
        eof_ = true;
        return;
      }
      pending_.append(buf, static_cast<std::size_t>(n));
      bool stop = false;
      for (std::size_t nl; (nl = pending_.find('\n')) != std::string::npos;) {
        stop = parse(pending_.substr(0, nl)) == stopAt || stop;
        pending_.erase(0, nl + 1);
      }
      if (stop && !stopAt.empty()) return;
    }
  }
  // Kills the child and reads every report that reached the pipe.
  bool kill() {
    const bool signalled = test::killAndReap(pid_);
    reaped_ = true;
    pump(steadyNs() + 200000000LL);
    return signalled;
  }

  bool ready = false, eof_ = false;
  long startEdits = -1, lastEdit = -1, lastSave = -1;
  std::map<long, long long> editTime;  // edit -> steady time in the child

private:
  std::string parse(const std::string& line) {
    std::istringstream in(line);
    std::string kind;
    long n = 0;
    long long t = 0;
    in >> kind >> n >> t;
    if (kind == "ready") ready = true, startEdits = lastEdit = n;
    if (kind == "edit") lastEdit = n, editTime[n] = t;
    if (kind == "saved") lastSave = n;
    return kind;
  }
  pid_t pid_ = -1;
  int fd_ = -1;
  bool reaped_ = false;
  std::string pending_;
};

}  // namespace

class StudioKillTest : public QObject {
  Q_OBJECT
private slots:
  void sigkillNeverLosesMoreThanTwoSeconds() {
    test::TempDir tmp;
    const fs::path dir = tmp / "demo";
    DemoOptions options;
    options.framesets = 3;
    writeDemoDataset(dir, options);
    const Dataset dataset = loadDataset(dir);  // as the studio reads it
    const fs::path file = dir / kAnnotationsFileName;
    fs::remove(file);  // start from no annotations: every state is a replay of the edits

    std::mt19937 rng(7);
    // Most lives autosave after 100 ms so that 100 kills fit in about a minute (start-up
    // dominates); every twentieth uses the studio's own delay and lives up to 3 s, longer
    // than the two seconds a postponed autosave would lose. Kills land anywhere: between
    // edits, inside a save, between a save and its report.
    const int kills = 100;
    long saved = 0;  // edits in the file, as checked after the last kill
    Annotations state;  // the replay of `saved` edits
    int lives = 0, livesWithSave = 0, landedUnreported = 0, maxLostMs = 0;
    for (int k = 0; k < kills; ++k) {
      const bool realDelay = k % 20 == 19;
      const int autosaveMs = realDelay ? AnnotationSession::kAutosaveDelayMs : 100;
      StudioChild child(dir, saved, autosaveMs, tmp.path());
      QVERIFY(child.started());
      child.pump(steadyNs() + 20000000000LL, "ready");
      QVERIFY2(child.ready, qPrintable(QString("kill %1: the studio did not start").arg(k)));
      QCOMPARE(child.startEdits, saved);
      const int maxDelayMs = realDelay ? 3000 : 300;
      const long long killAt = steadyNs() + 1000000LL * std::uniform_int_distribution<int>(0, maxDelayMs)(rng);
      child.pump(killAt);
      QVERIFY2(!child.eof_, qPrintable(QString("kill %1: the studio exited by itself").arg(k)));
      const long long killedNs = steadyNs();
      QVERIFY(child.kill());
      ++lives;

      // Candidates: the state at the last reported save (or at the start of the life), then
      // every later state the child reached, one of which an unreported save may have written.
      const long base = std::max(saved, child.lastSave);
      const long last = std::max(base, child.lastEdit);
      Annotations replay = state;
      for (long e = saved + 1; e <= base; ++e) {
        const SelftestEdit ed = selftestEdit(dataset, e);
        setJoint(replay, ed.frameset, ed.camera, ed.person, ed.joint, JointAnnotation{ed.x, ed.y, Visibility::Visible});
      }
      std::vector<Annotations> candidates{replay};
      for (long e = base + 1; e <= last; ++e) {
        const SelftestEdit ed = selftestEdit(dataset, e);
        setJoint(replay, ed.frameset, ed.camera, ed.person, ed.joint, JointAnnotation{ed.x, ed.y, Visibility::Visible});
        candidates.push_back(replay);
      }
      if (saved == 0 && base == 0 && !fs::exists(file)) {
        QVERIFY(test::removeSaveTemporaries(file) <= 1);
        continue;  // killed before the first save ever: nothing on disk yet, nothing to lose
      }
      const test::SavedStateMatch match = test::matchSavedState(file, candidates);
      QVERIFY2(match.index, qPrintable(QString("kill %1 (saved %2, reported save %3, last edit %4): %5")
                                           .arg(k).arg(saved).arg(child.lastSave).arg(child.lastEdit)
                                           .arg(QString::fromStdString(match.error))));
      const long inFile = base + static_cast<long>(*match.index);
      landedUnreported += *match.index > 0;
      livesWithSave += child.lastSave >= 0 || *match.index > 0;
      // Edits older than two seconds before the kill are all in the file.
      if (inFile < child.lastEdit) {
        const auto first = child.editTime.find(inFile + 1);
        QVERIFY(first != child.editTime.end());
        const double lostMs = (killedNs - first->second) / 1e6;
        maxLostMs = std::max(maxLostMs, static_cast<int>(lostMs));
        QVERIFY2(lostMs <= 2000.0, qPrintable(QString("kill %1: edits from %2 ms before the kill lost (file holds %3 of %4)")
                                                  .arg(k).arg(lostMs).arg(inFile).arg(child.lastEdit)));
      }
      QVERIFY(test::removeSaveTemporaries(file) <= 1);
      state = candidates[*match.index];
      saved = inFile;
    }
    QVERIFY2(livesWithSave >= kills / 3, qPrintable(QString("only %1 lives saved").arg(livesWithSave)));
    QVERIFY(saved > 0);
    qInfo("%d kills, %d lives saved, %ld edits in the file, %d saves landed unreported, at most %d ms of edits lost", lives,
          livesWithSave, saved, landedUnreported, maxLostMs);
  }
};

QTEST_GUILESS_MAIN(StudioKillTest)
#include "studio_kill_test.moc"
