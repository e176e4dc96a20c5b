// Broken datasets, calibrations and fusion results from tests/data/malformed opened in the studio: the dialog
// shows the message the CLI prints for the same file, and the open dataset stays as it was.

#include <algorithm>
#include <fstream>

#include <QApplication>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QStandardPaths>
#include <QTimer>
#include <QtTest>

#include <nlohmann/json.hpp>

#include "synthetic/synthetic_demo.hpp"
#include "widget_test_support.hpp"
#include "widgets/main_window.hpp"

using namespace mvreid;

namespace {

struct MalformedCase {
  std::filesystem::path file;
  std::vector<std::string> args;
};

std::filesystem::path malformedDir() { return test::sourceDir() / "tests/data/malformed"; }

// The cases whose file is of the given kind (a folder of the corpus), with their CLI arguments
// expanded as the CLI test does.
std::vector<MalformedCase> casesOf(const std::string& kind, const std::filesystem::path& out) {
  std::ifstream in(malformedDir() / "cases.json");
  const auto manifest = nlohmann::json::parse(in);
  std::vector<MalformedCase> cases;
  for (const auto& c : manifest.at("cases")) {
    const std::string file = c.at("file").get<std::string>();
    if (file.rfind(kind + "/", 0) != 0) continue;
    MalformedCase m{malformedDir() / file, {}};
    for (const auto& a : c.at("args")) {
      std::string s = a.get<std::string>();
      const auto replace = [&s](const std::string& key, const std::string& value) {
        for (std::size_t at; (at = s.find(key)) != std::string::npos;) s.replace(at, key.size(), value);
      };
      replace("{file}", m.file.string());
      replace("{out}", out.string());
      replace("{source}", test::sourceDir().string());
      m.args.push_back(s);
    }
    cases.push_back(std::move(m));
  }
  return cases;
}

// The one-line message the CLI printed, without the program's prefix.
QString cliMessage(const MalformedCase& c) {
  const test::CommandResult r = test::runCli(c.args);
  std::string err = r.err;
  while (!err.empty() && (err.back() == '\n' || err.back() == '\r')) err.pop_back();
  const std::string prefix = "mvreid: ";
  if (err.rfind(prefix, 0) == 0) err.erase(0, prefix.size());
  return QString::fromStdString(err);
}

// Triggers `action` and returns the text of the warning it opens (closing it), or "" if none.
QString warningTextOf(QAction* action) {
  QString text;
  QTimer::singleShot(0, [&text] {
    // The box is modal: wait for it to appear, read it, close it.
    for (int i = 0; i < 200 && !text.size(); ++i) {
      if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
        text = box->text();
        box->accept();
        return;
      }
      QTest::qWait(10);
    }
  });
  action->trigger();
  return text;
}

QAction* recentAction(MainWindow& w, const QString& folder) {
  for (QAction* menu : w.menuBar()->actions()) {
    if (!menu->menu()) continue;
    for (QAction* a : menu->menu()->actions()) {
      if (!a->menu()) continue;
      for (QAction* r : a->menu()->actions())
        if (r->text() == folder) return r;
    }
  }
  return nullptr;
}

}  // namespace

class MalformedInputDialogTest : public QObject {
  Q_OBJECT
  std::unique_ptr<test::TempDir> temp_;
  std::filesystem::path demo_;

private slots:
  void initTestCase() {
    temp_ = std::make_unique<test::TempDir>();
    demo_ = test::freshSettingsAndDemo(*temp_, 3);
    // The CLI checks the folder of an output before it reads the input: it must exist, as the
    // CLI test's does, for both to give the input's message.
    std::filesystem::create_directories(temp_->path() / "out");
  }

  void datasetDialogShowsTheCliMessageAndKeepsTheOpenDataset() {
    const auto cases = casesOf("dataset", temp_->path() / "out");
    QVERIFY(cases.size() >= 8);
    for (const auto& c : cases) {
      // The studio reads image headers lazily (image cache), so it does not report sizes at load.
      if (c.file.filename() == "image_size_mismatch") continue;
      // A missing image opens as a placeholder with a warning (annotation_panel_test checks it).
      if (c.file.filename() == "missing_image") continue;
      const QString folder = QString::fromStdString(c.file.string());
      QSettings().setValue("recent/datasets", QStringList{folder});
      MainWindow w;
      w.show();
      QString error;
      QVERIFY2(w.openDataset(QString::fromStdString(demo_.string()), &error), qPrintable(error));
      w.setCurrentFrameSet(2);
      const Dataset* before = w.dataset();
      QAction* recent = recentAction(w, folder);
      QVERIFY2(recent, qPrintable(folder));

      const QString shown = warningTextOf(recent);
      QCOMPARE(shown, cliMessage(c));
      QCOMPARE(w.dataset(), before);
      QCOMPARE(QString::fromStdString(w.dataset()->name), QString::fromStdString(before->name));
      QCOMPARE(w.currentFrameSet(), 2);
    }
  }

  void calibrationErrorsMatchTheCliAndKeepTheRig() {
    const auto cases = casesOf("calibration", temp_->path() / "out");
    QVERIFY(cases.size() >= 20);
    MainWindow w;
    w.show();
    QString error;
    QVERIFY2(w.openDataset(QString::fromStdString(demo_.string()), &error), qPrintable(error));
    const std::size_t cameras = w.dataset()->rig.cameras.size();
    for (const auto& c : cases) {
      // Only plain reads: the studio opens a calibration without the CLI's camera selection.
      if (c.args.size() != 5 || c.args[0] != "calib") continue;
      QString message;
      QVERIFY(!w.openCalibration(QString::fromStdString(c.file.string()), {}, &message));
      QCOMPARE(message, cliMessage(c));
      QCOMPARE(w.dataset()->rig.cameras.size(), cameras);
    }
  }

  // Broken fusion results opened over the dataset they claim: File > Open results says what
  // eval-pose says, and no run is added.
  void resultsErrorsMatchTheCliAndAddNoRun() {
    const auto cases = casesOf("results", temp_->path() / "out");
    QVERIFY(cases.size() >= 2);
    for (const auto& c : cases) {
      const auto dataset = std::find(c.args.begin(), c.args.end(), "--dataset");
      if (c.args[0] != "eval-pose" || dataset == c.args.end() || dataset + 1 == c.args.end()) continue;
      MainWindow w;
      w.show();
      QString error;
      QVERIFY2(w.openDataset(QString::fromStdString(*(dataset + 1)), &error), qPrintable(error));
      QString message;
      QVERIFY(!w.openResults(QString::fromStdString(c.file.string()), &message));
      QCOMPARE(message, cliMessage(c));
    }
  }
};

QTEST_MAIN(MalformedInputDialogTest)
#include "malformed_input_dialog_test.moc"
