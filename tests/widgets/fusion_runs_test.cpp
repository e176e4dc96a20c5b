// Fusion results as documents in the studio, on the generated demo: a results file of
// `mvreid fuse` opened in the studio is drawn at the file's reprojections; a studio run is
// saved in the dataset's runs/ folder and reopened with the same table; a file of another
// recording is refused with core's message; Cancel leaves the table and the views on the same
// run; two runs compared give the per-frame-set difference of `mvreid eval-pose`; the matching
// panel matches any run's skeletons as `mvreid reid --results` does.

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QFileInfo>
#include <QLabel>
#include <QProcess>
#include <QProgressBar>
#include <QSpinBox>
#include <QSettings>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTableWidget>
#include <QtTest>

#include "fusion/fusion_result_io.hpp"
#include "support/test_option.hpp"
#include "util/error.hpp"
#include "widget_test_support.hpp"
#include "widgets/camera_view.hpp"
#include "widgets/chart_view.hpp"
#include "widgets/frameset_browser.hpp"
#include "widgets/fusion_panel.hpp"
#include "widgets/fusion_runs.hpp"
#include "widgets/main_window.hpp"
#include "widgets/matching_panel.hpp"
#include "widgets/option_form.hpp"
#include "widgets/run_comparison_panel.hpp"
#include "widgets/scene_builder.hpp"

using namespace mvreid;

namespace {

QAction* action(MainWindow& w, const QString& text) {
  for (QAction* a : w.findChildren<QAction*>())
    if (a->text() == text) return a;
  return nullptr;
}

QStringList tableText(const QTableWidget* t) {
  QStringList out;
  for (int c = 0; c < t->columnCount(); ++c) out << t->horizontalHeaderItem(c)->text();
  for (int r = 0; r < t->rowCount(); ++r)
    for (int c = 0; c < t->columnCount(); ++c) out << (t->item(r, c) ? t->item(r, c)->text() : QString());
  return out;
}

// Per frame-set mean of one column of eval-pose's per-picture CSV (empty cells skipped).
std::map<int, double> csvFrameSetMeans(const std::string& csv, const std::string& column) {
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream hs(line);
  for (std::string h; std::getline(hs, h, ',');) header.push_back(h);
  const auto col = std::find(header.begin(), header.end(), column) - header.begin();
  std::map<int, std::pair<double, int>> sums;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ls(line);
    for (std::string c; std::getline(ls, c, ',');) cells.push_back(c);
    if (col >= static_cast<long>(cells.size()) || cells[static_cast<std::size_t>(col)].empty()) continue;
    auto& [sum, n] = sums[std::stoi(cells[0])];
    sum += std::stod(cells[static_cast<std::size_t>(col)]);
    ++n;
  }
  std::map<int, double> out;
  for (const auto& [fs, s] : sums) out[fs] = s.first / s.second;
  return out;
}

std::string readFile(const std::filesystem::path& p) {
  std::ifstream f(p);
  return {std::istreambuf_iterator<char>(f), {}};
}

bool runFusion(MainWindow& w, FusionMethod method) {
  std::vector<int> all;
  for (const auto& fs : w.dataset()->framesets) all.push_back(fs.index);
  w.browser()->selectFrameSets(all);
  w.fusionPanel()->setMethod(method);
  QSignalSpy done(w.fusionPanel(), &FusionPanel::finished);
  w.fusionPanel()->start();
  if (!done.wait(120000) || !w.fusionPanel()->output()) return false;
  if (!w.fusionPanel()->output()->error.isEmpty()) qWarning("fusion failed: %s", qPrintable(w.fusionPanel()->output()->error));
  return w.fusionPanel()->output()->error.isEmpty();
}

}  // namespace

class FusionRunsTest : public QObject {
  Q_OBJECT
  std::unique_ptr<test::TempDir> temp_;
  std::filesystem::path demo_;

  std::filesystem::path copyOfDemo(const std::string& name) {
    const auto dir = temp_->path() / name;
    std::filesystem::copy(demo_, dir, std::filesystem::copy_options::recursive);
    return dir;
  }

  static std::filesystem::path cliFuse(const std::filesystem::path& dataset, const std::filesystem::path& out,
                                       std::vector<std::string> extra) {
    std::vector<std::string> args{"fuse", "--dataset", dataset.string(), "--output", out.string(), "--quiet"};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = test::runCli(args);
    if (r.exitCode != 0) qWarning("%s", r.err.c_str());
    return r.exitCode == 0 ? out : std::filesystem::path();
  }

private slots:
  void initTestCase() {
    temp_ = std::make_unique<test::TempDir>();
    demo_ = test::freshSettingsAndDemo(*temp_, 4);
  }

  void cliResultsAreDrawnAtTheirReprojections() {
    const auto dir = copyOfDemo("cli");
    const auto file = cliFuse(dir, temp_->path() / "cli-mre.json", {"--method", "mre", "--flip"});
    QVERIFY(!file.empty());
    MainWindow w;
    QString error;
    QVERIFY2(test::showWithDataset(w, dir, &error), qPrintable(error));
    QCOMPARE(w.runs()->count(), 0);  // nothing in runs/ yet
    QVERIFY2(w.openResults(QString::fromStdString(file.string()), &error), qPrintable(error));
    QCOMPARE(w.runs()->count(), 1);
    QCOMPARE(w.runs()->currentRun()->path, QFileInfo(QString::fromStdString(file.string())).canonicalFilePath());
    // The fused overlay alone, no editable annotation on top.
    action(w, "Best detection (PBD)")->setChecked(false);
    action(w, "Ground truth")->setChecked(false);
    w.setCurrentPerson("nobody");
    const FusionResults results = loadFusionResults(file);
    const int fs = w.dataset()->framesets[1].index;
    w.setCurrentFrameSet(fs);
    w.waitForImages();
    QTest::qWait(50);
    const FrameSetFusionRecord* record = results.find(fs);
    QVERIFY(record && !record->people.empty());
    int checked = 0, found = 0;
    for (std::size_t v = 0; v < w.cameraViewCount(); ++v) {
      const Camera& cam = w.rig().cameras[v];
      const QImage image = w.cameraView(v)->grab().toImage();
      for (const auto& p : record->people) {
        const std::string& src = p.sourcePerson[v];
        const auto it = std::find_if(w.dataset()->persons.begin(), w.dataset()->persons.end(), [&](const auto& d) { return d.id == src; });
        QVERIFY(it != w.dataset()->persons.end());
        const scene::Rgb c = scene::identityColor(static_cast<int>(it - w.dataset()->persons.begin()));
        const Skeleton2D& rp = p.pose.reprojected[v];
        for (int j = 0; j < kJointCount; ++j) {
          if (!rp.valid[j] || rp.joints[j].x() < 0 || rp.joints[j].y() < 0 || rp.joints[j].x() >= cam.width || rp.joints[j].y() >= cam.height)
            continue;
          ++checked;
          const QPointF at = test::fittedPoint(w.cameraView(v), cam.width, cam.height, rp.joints[j].x(), rp.joints[j].y());
          if (test::countNear(image, at, 2, [&](QRgb px) { return test::colorNear(px, c.r, c.g, c.b, 12); }) > 0) ++found;
        }
      }
    }
    QVERIFY(checked > 40);
    QVERIFY2(found >= 0.9 * checked, qPrintable(QString("%1 of %2 reprojected joints drawn").arg(found).arg(checked)));
  }

  // A tracked run of `mvreid fuse --track`: every fused person is labelled with the file's track
  // id in every view, in every frame-set.
  void trackedPeopleAreLabelledWithTheirTrack() {
    const auto dir = copyOfDemo("tracked");
    const auto file = cliFuse(dir, temp_->path() / "tracked.json", {"--method", "mre", "--flip", "--track"});
    QVERIFY(!file.empty());
    MainWindow w;
    QString error;
    QVERIFY2(test::showWithDataset(w, dir, &error), qPrintable(error));
    QVERIFY2(w.openResults(QString::fromStdString(file.string()), &error), qPrintable(error));
    const FusionResults results = loadFusionResults(file);
    QVERIFY(!results.tracks.empty());
    int labelled = 0;
    for (const FrameSetFusionRecord& record : results.framesets) {
      w.setCurrentFrameSet(record.frameset);
      for (std::size_t v = 0; v < w.cameraViewCount(); ++v)
        for (const OverlaySkeleton& o : w.cameraView(v)->overlays()) {
          if (o.kind != OverlayKind::Fused) continue;
          QVERIFY(o.source >= 0 && o.source < static_cast<int>(record.people.size()));
          const FusedPersonRecord& person = record.people[static_cast<std::size_t>(o.source)];
          QVERIFY(person.track);
          QCOMPARE(CameraView::label(o), QString("T%1").arg(*person.track));
          ++labelled;
        }
    }
    QVERIFY(labelled >= static_cast<int>(results.framesets.size() * w.cameraViewCount()));
  }

  // Tracking from the panel: the same tracks and skeletons as `mvreid fuse --track` with the same
  // options, said in the run's description, and every person labelled with its track.
  void studioTracksAsTheCliDoes() {
    const auto dir = copyOfDemo("studio-tracked");
    const auto file = cliFuse(dir, temp_->path() / "cli-tracked.json", {"--method", "mre", "--flip", "--track", "--bone-prior"});
    QVERIFY(!file.empty());
    const FusionResults cli = loadFusionResults(file);
    MainWindow w;
    QString error;
    QVERIFY2(test::showWithDataset(w, dir, &error), qPrintable(error));
    FusionPanel* panel = w.fusionPanel();
    auto* bonePrior = panel->findChild<QCheckBox*>("bone_prior");
    QVERIFY(!bonePrior->isEnabled());  // a tracking option, without tracking
    panel->findChild<QCheckBox*>("track")->setChecked(true);
    QVERIFY(bonePrior->isEnabled());
    bonePrior->setChecked(true);
    panel->findChild<QCheckBox*>("flip_aware")->setChecked(true);
    QVERIFY(runFusion(w, FusionMethod::MinimumReprojectionError));
    const FusionRunEntry* run = w.runs()->currentRun();
    QVERIFY(run);
    QVERIFY2(run->description.contains(" tracked bone prior"), qPrintable(run->description));
    const FusionResults studio = loadFusionResults(run->path.toStdString());
    QVERIFY(studio.tracking.is_object());
    QCOMPARE(studio.tracks.size(), cli.tracks.size());
    QVERIFY(!cli.tracks.empty());
    QCOMPARE(studio.framesets.size(), cli.framesets.size());
    for (std::size_t f = 0; f < cli.framesets.size(); ++f) {
      const auto& a = cli.framesets[f].people;
      const auto& b = studio.framesets[f].people;
      QCOMPARE(b.size(), a.size());
      for (std::size_t p = 0; p < a.size(); ++p) {
        QCOMPARE(b[p].track, a[p].track);
        for (int j = 0; j < kJointCount; ++j) {
          QCOMPARE(b[p].pose.skeleton.valid[j], a[p].pose.skeleton.valid[j]);
          if (a[p].pose.skeleton.valid[j]) QVERIFY((b[p].pose.skeleton.joints[j] - a[p].pose.skeleton.joints[j]).norm() < 1e-9);
        }
      }
    }
    const FrameSetFusionRecord& shown = studio.framesets.back();
    w.setCurrentFrameSet(shown.frameset);
    int labelled = 0;
    for (const OverlaySkeleton& o : w.cameraView(0)->overlays())
      if (o.kind == OverlayKind::Fused) {
        QCOMPARE(CameraView::label(o), QString("T%1").arg(*shown.people[static_cast<std::size_t>(o.source)].track));
        ++labelled;
      }
    QVERIFY(labelled > 0);
    // The panel keeps its settings when the window closes: none for the next window.
    panel->findChild<QCheckBox*>("track")->setChecked(false);
    panel->findChild<QCheckBox*>("flip_aware")->setChecked(false);
    bonePrior->setChecked(false);
  }

  void studioRunIsSavedAndReopenedWithTheSameTable() {
    const auto dir = copyOfDemo("saved");
    QStringList table;
    QString summary, path;
    {
      MainWindow w;
      QString error;
      QVERIFY2(test::showWithDataset(w, dir, &error), qPrintable(error));
      QVERIFY(runFusion(w, FusionMethod::MinimumReprojectionError));
      const FusionRunEntry* run = w.runs()->currentRun();
      QVERIFY(run);
      path = run->path;
      // In the dataset's runs/ folder, complete, named after method and detector.
      QCOMPARE(QFileInfo(path).dir().canonicalPath(), QFileInfo(QString::fromStdString((dir / "runs").string())).canonicalFilePath());
      QVERIFY2(QFileInfo(path).fileName().endsWith("-mre-simulated.json"), qPrintable(path));
      const FusionResults onDisk = loadFusionResults(path.toStdString());
      QVERIFY(onDisk.complete);
      QCOMPARE(onDisk.framesets.size(), w.dataset()->framesets.size());
      table = tableText(w.fusionPanel()->table());
      summary = w.fusionPanel()->summary()->text();
      QCOMPARE(w.fusionPanel()->table()->rowCount(), static_cast<int>(w.dataset()->framesets.size()));
    }
    MainWindow again;
    QString error;
    QVERIFY2(test::showWithDataset(again, dir, &error), qPrintable(error));
    QCOMPARE(again.runs()->count(), 1);
    QCOMPARE(again.runs()->currentRun()->path, path);
    QCOMPARE(tableText(again.fusionPanel()->table()), table);
    QCOMPARE(again.fusionPanel()->summary()->text(), summary);
  }

  void resultsOfAnotherRecordingAreRefused() {
    const auto dir = copyOfDemo("foreign");
    const auto file = cliFuse(dir, temp_->path() / "foreign-src.json", {"--method", "best"});
    QVERIFY(!file.empty());
    // The same results with the second frame-set taken a second later: another recording.
    Json j = readJsonFile(file);
    j["framesets"][1]["timestamp"] = j["framesets"][1]["timestamp"].get<double>() + 1.0;
    const auto foreign = temp_->path() / "foreign.json";
    writeJsonFileAtomic(foreign, j);
    std::string expected;
    try {
      DatasetLoadOptions load;
      load.checkImageSizes = false;
      checkFusionResultsMatchDataset(loadFusionResults(foreign), loadDataset(dir, load), foreign.string());
    } catch (const Error& e) {
      expected = e.what();
    }
    QVERIFY(expected.find("timestamp") != std::string::npos);

    MainWindow w;
    QString error;
    QVERIFY2(test::showWithDataset(w, dir, &error), qPrintable(error));
    QVERIFY(w.openResults(QString::fromStdString(file.string())));
    const int before = w.runs()->current();
    QVERIFY(!w.openResults(QString::fromStdString(foreign.string()), &error));
    QCOMPARE(error.toStdString(), expected);
    QCOMPARE(w.statusBar()->currentMessage().toStdString(), expected);
    QCOMPARE(w.runs()->count(), 1);
    QCOMPARE(w.runs()->current(), before);

    // The studio's command line says the same and fails.
    QProcess studio;
    studio.setProcessChannelMode(QProcess::SeparateChannels);
    studio.start(MVREID_STUDIO_PATH, {"--dataset", QString::fromStdString(dir.string()), "--results", QString::fromStdString(foreign.string()),
                                      "--screenshot", QString::fromStdString((temp_->path() / "no.png").string())});
    QVERIFY(studio.waitForFinished(60000));
    QCOMPARE(studio.exitCode(), 1);
    QVERIFY2(QString::fromLocal8Bit(studio.readAllStandardError()).contains(QString::fromStdString(expected)),
             qPrintable(QString::fromStdString(expected)));
  }

  void cancelKeepsTableAndViewsOnTheSameRun() {
    const auto dir = copyOfDemo("cancel");
    MainWindow w;
    QString error;
    QVERIFY2(test::showWithDataset(w, dir, &error), qPrintable(error));
    QVERIFY(runFusion(w, FusionMethod::BestDetections));
    const int shown = w.runs()->current();
    const QStringList table = tableText(w.fusionPanel()->table());
    // A slow run (MRE over 40 flip-aware candidates per view), cancelled once a frame-set is done.
    FusionPanel* panel = w.fusionPanel();
    panel->setMethod(FusionMethod::MinimumReprojectionError);
    panel->findChild<QSpinBox*>()->setValue(40);  // k, the form's first spin box
    auto* progress = panel->findChild<QProgressBar*>();
    connect(progress, &QProgressBar::valueChanged, panel, [panel](int v) {
      if (v >= 1) panel->cancel();
    });
    QSignalSpy done(panel, &FusionPanel::finished);
    panel->start();
    QVERIFY(done.wait(120000));
    QVERIFY(panel->output()->cancelled);
    const std::size_t finished = panel->output()->results.framesets.size();
    QVERIFY2(finished >= 1 && finished < w.dataset()->framesets.size(), qPrintable(QString::number(finished)));
    // Listed as an incomplete run, its file valid and incomplete; the shown run unchanged.
    QCOMPARE(w.runs()->count(), 2);
    QVERIFY(w.runs()->at(1).cancelled);
    QVERIFY(!loadFusionResults(w.runs()->at(1).path.toStdString()).complete);
    QCOMPARE(w.runs()->current(), shown);
    QCOMPARE(tableText(panel->table()), table);
    // The views draw the shown run: as many fused overlays per view as it has people.
    const FrameSetFusionRecord* record = w.runs()->currentRun()->results.find(w.currentFrameSet());
    QVERIFY(record);
    for (std::size_t v = 0; v < w.cameraViewCount(); ++v) {
      int fused = 0;
      for (const auto& o : w.cameraView(v)->overlays()) fused += o.kind == OverlayKind::Fused;
      QCOMPARE(fused, static_cast<int>(record->people.size()));
    }
    QVERIFY(w.findChild<QLabel*>("fusionStatus")->text().contains("Cancelled after"));
  }

  void comparedRunsGiveTheDifferenceOfEvalPose() {
    const auto dir = copyOfDemo("compare");
    const auto a = cliFuse(dir, temp_->path() / "cmp-best.json", {"--method", "best"});
    const auto b = cliFuse(dir, temp_->path() / "cmp-mre.json", {"--method", "mre", "--flip"});
    QVERIFY(!a.empty() && !b.empty());
    const auto csv = temp_->path() / "series.csv";
    const auto eval = test::runCli({"eval-pose", "--dataset", dir.string(), "--results", a.string(), b.string(), "--csv", csv.string(), "--quiet"});
    QVERIFY2(eval.exitCode == 0, eval.err.c_str());
    const auto meansA = csvFrameSetMeans(readFile(csv), "best_total_error_px");
    const auto meansB = csvFrameSetMeans(readFile(csv), "mre+flip_total_error_px");
    QVERIFY(!meansA.empty() && !meansB.empty());

    MainWindow w;
    QString error;
    QVERIFY2(test::showWithDataset(w, dir, &error), qPrintable(error));
    QVERIFY(w.openResults(QString::fromStdString(a.string())));
    QVERIFY(w.openResults(QString::fromStdString(b.string())));
    RunComparisonPanel* panel = w.comparisonPanel();
    panel->compare(w.runs()->indexOf(QString::fromStdString(a.string())), w.runs()->indexOf(QString::fromStdString(b.string())));
    QVERIFY(panel->comparison());
    QTableWidget* t = panel->table();
    QCOMPARE(t->rowCount(), static_cast<int>(w.dataset()->framesets.size()));
    QCOMPARE(t->horizontalHeaderItem(t->columnCount() - 1)->text(), QStringLiteral("B - A (px)"));
    int compared = 0;
    for (int r = 0; r < t->rowCount(); ++r) {
      const int fs = t->item(r, 0)->data(Qt::UserRole).toInt();
      if (!meansA.count(fs) || !meansB.count(fs)) continue;
      const double change = meansB.at(fs) - meansA.at(fs);
      const auto got = panel->comparison()->framesets[static_cast<std::size_t>(r)].poseErrorChangePx();
      QVERIFY(got);
      // eval-pose writes 4 decimals per picture.
      QVERIFY2(std::abs(*got - change) < 1e-3, qPrintable(QString("frame-set %1: %2 vs %3").arg(fs).arg(*got).arg(change)));
      QVERIFY(std::abs(t->item(r, t->columnCount() - 1)->text().toDouble() - change) <= 0.051);
      ++compared;
    }
    QCOMPARE(compared, static_cast<int>(w.dataset()->framesets.size()));
    // The per-picture chart holds both runs' series (Figs. 4.3/4.4).
    QVERIFY(panel->pictureChart()->data().series.size() >= 3);
  }

  void withoutGroundTruthTheSummaryShowsWhatIsKnown() {
    const auto dir = copyOfDemo("blind");
    const auto file = temp_->path() / "blind-mre.json";
    const auto cli = test::runCli({"fuse", "--dataset", dir.string(), "--method", "mre", "--output", file.string(), "--quiet"});
    QVERIFY2(cli.exitCode == 0, cli.err.c_str());
    const Json fuse = Json::parse(cli.out);
    std::filesystem::remove(dir / kAnnotationsFileName);
    MainWindow w;
    QString error;
    QVERIFY2(test::showWithDataset(w, dir, &error), qPrintable(error));
    QVERIFY(w.openResults(QString::fromStdString(file.string()), &error));
    const QString summary = w.fusionPanel()->summary()->text();
    // The CLI's summary: statures above the floor, people who do not stand on it; no 0.0 px.
    const auto& stature = fuse["floor"]["stature_m"];
    QVERIFY2(summary.contains(QString("statures %1 / %2 / %3 m").arg(stature["min"].get<double>(), 0, 'f', 2)
                                  .arg(stature["median"].get<double>(), 0, 'f', 2).arg(stature["max"].get<double>(), 0, 'f', 2)),
             qPrintable(summary));
    QVERIFY(summary.contains(fuse["floor"]["implausible_people"].empty() ? "everybody stands on it" : "implausible"));
    QVERIFY(summary.contains("mean reprojection error"));
    QVERIFY2(!summary.contains("0.0 px"), qPrintable(summary));
    QCOMPARE(w.fusionPanel()->table()->columnCount(), 4);  // frame-set, people, reprojection, implausible
    const FusionResults results = loadFusionResults(file);
    for (int r = 0; r < w.fusionPanel()->table()->rowCount(); ++r)
      QCOMPARE(w.fusionPanel()->table()->item(r, 1)->text().toInt(), static_cast<int>(results.framesets[static_cast<std::size_t>(r)].people.size()));
    QCOMPARE(w.fusionPanel()->chart()->data().title, QStringLiteral("Reprojection error per person"));
  }

  void detectorSettingsPersist() {
    MVREID_QT_SHARED_FILE(model, "models/PARSE_model.mat");
    {
      MainWindow w;
      FusionPanel* p = w.fusionPanel();
      p->findChild<QComboBox*>("detector")->setCurrentIndex(1);
      p->findChild<QLineEdit*>("model")->setText(QString::fromStdString(model.string()));
      p->findChild<QDoubleSpinBox*>("target_width")->setValue(426);
      p->findChild<QDoubleSpinBox*>("nms")->setValue(0.1);
      p->findChild<QLineEdit*>("scales")->setText(QStringLiteral("1, 1.5,2"));
      p->findChild<QCheckBox*>("robust_joints")->setChecked(true);
    }
    MainWindow again;
    const FusionRunOptions o = again.fusionPanel()->runOptions();
    QCOMPARE(o.detector, FusionDetector::Pbd);
    QCOMPARE(o.model, model);
    QCOMPARE(o.pbd.targetWidth, 426.0);
    QVERIFY(o.pbd.nms);
    QCOMPARE(o.pbd.nmsOverlap, 0.1);
    QVERIFY(o.pbd.scales == std::vector<double>({1.0, 1.5, 2.0}));
    QVERIFY(o.fusion.robustJoints);
    QSettings().clear();
  }

  void matchingReadsTheSkeletonsOfAnyRun() {
    const auto dir = copyOfDemo("match");
    const auto b = cliFuse(dir, temp_->path() / "match-mre.json", {"--method", "mre"});
    const auto a = cliFuse(dir, temp_->path() / "match-best.json", {"--method", "best"});
    QVERIFY(!a.empty() && !b.empty());
    const auto cli = test::runCli({"reid", "--dataset", dir.string(), "--gallery", "0", "--descriptor", "hist-hsv", "--strategy", "spm",
                                   "--results", b.string(), "--patches", "squares", "--keep-occluded"});
    QVERIFY2(cli.exitCode == 0, cli.err.c_str());
    const Json expected = Json::parse(cli.out);

    MainWindow w;
    QString error;
    QVERIFY2(test::showWithDataset(w, dir, &error), qPrintable(error));
    QVERIFY(w.openResults(QString::fromStdString(b.string())));
    QVERIFY(w.openResults(QString::fromStdString(a.string())));
    MatchingPanel* panel = w.matchingPanel();
    panel->setSkeletonSource(w.runs()->indexOf(QString::fromStdString(b.string())));  // not the current run
    panel->setDescriptors({DescriptorKind::HistHsv});
    panel->setGallery("0");
    // The declared sampling options, in the panel's form as on the command line.
    auto* sampling = panel->findChild<OptionForm*>("samplingOptions");
    QVERIFY(sampling);
    QVERIFY(sampling->field("patches") && sampling->field("keep_occluded") && sampling->field("foreground_threshold"));
    QVERIFY(!sampling->field("gallery"));  // the panel's own editor
    sampling->setValues({{"patches", std::string("squares")}, {"keep_occluded", true}});
    QSignalSpy done(panel, &MatchingPanel::finished);
    panel->start();
    QVERIFY(done.wait(120000));
    QVERIFY2(panel->output()->error.isEmpty(), qPrintable(panel->output()->error));
    const ReidEvaluation& ev = panel->output()->methods.front().evaluation;
    QCOMPARE(ev.metrics.queries, expected["queries"].get<int>());
    const auto cmc = expected["cmc"].get<std::vector<double>>();
    QCOMPARE(ev.metrics.cmc.rate.size(), cmc.size());
    for (std::size_t r = 0; r < cmc.size(); ++r) QVERIFY(std::abs(ev.metrics.cmc.rate[r] - cmc[r]) < 1e-9);
  }

  // Last: the option it declares stays declared for the rest of the process.
  void aDeclaredOptionReachesThePanelTheSettingsAndTheResults() {
    const OptionInfo& declared = test::declareTestMargin();  // one declaration, nothing else
    const auto dir = copyOfDemo("declared");
    QSettings().remove("fusion");  // the declared defaults, not the detector an earlier test saved
    QString path;
    {
      MainWindow w;
      QString error;
      QVERIFY2(test::showWithDataset(w, dir, &error), qPrintable(error));
      auto* margin = w.fusionPanel()->findChild<QDoubleSpinBox*>("test_margin");
      QVERIFY(margin);
      QCOMPARE(margin->value(), 0.25);  // the declared default
      QCOMPARE(margin->maximum(), 5.0);  // and range
      QVERIFY(margin->suffix().contains("m"));
      margin->setValue(1.5);
      QVERIFY(runFusion(w, FusionMethod::BestDetections));
      path = w.fusionPanel()->output()->path;
    }  // the panel saves its settings as it closes
    const Json results = readJsonFile(path.toStdString());
    QCOMPARE(results["fusion"]["test_margin"].get<double>(), 1.5);
    QSettings settings;
    QCOMPARE(settings.value("fusion/" + QString::fromStdString(declared.settingsName())).toString(), QString("1.5"));
    MainWindow again;
    QCOMPARE(again.fusionPanel()->findChild<QDoubleSpinBox*>("test_margin")->value(), 1.5);
  }
};

QTEST_MAIN(FusionRunsTest)
#include "fusion_runs_test.moc"
