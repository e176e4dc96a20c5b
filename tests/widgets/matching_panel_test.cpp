// The matching panel's ranking browser and gallery picker on the generated demo: k entries per
// query, frames green exactly where the entry is the query's ground-truth identity, per-joint
// breakdowns that add up to the distances core/reid ranked by, and the per-person gallery
// choice reaching core's gallery selection.

#include <cmath>
#include <set>

#include <QCheckBox>
#include <QComboBox>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTableWidget>
#include <QToolButton>
#include <QtTest>

#include "pipeline/fusion_run.hpp"
#include "synthetic/synthetic_demo.hpp"
#include "widget_test_support.hpp"
#include "widgets/main_window.hpp"
#include "widgets/fusion_runs.hpp"
#include "widgets/matching_panel.hpp"
#include "widgets/ranking_browser.hpp"

using namespace mvreid;

class MatchingPanelTest : public QObject {
  Q_OBJECT
  std::unique_ptr<test::TempDir> temp_;
  std::filesystem::path demo_;

  static bool run(MatchingPanel* panel) {
    QSignalSpy done(panel, &MatchingPanel::finished);
    panel->start();
    return done.wait(120000) && panel->output() && panel->output()->error.isEmpty();
  }

private slots:
  void initTestCase() {
    temp_ = std::make_unique<test::TempDir>();
    demo_ = test::freshSettingsAndDemo(*temp_, 4);
  }

  void rankingBrowserShowsTopKWithRightWrongAndBreakdown() {
    MainWindow w;
    QString error;
    QVERIFY2(test::showWithDataset(w, demo_, &error), qPrintable(error));
    MatchingPanel* panel = w.matchingPanel();
    w.showPanel("matching");
    panel->setDescriptors({DescriptorKind::HistHsv});
    panel->setGallery("0");
    QVERIFY(run(panel));
    const MatchingMethodResult& m = panel->output()->methods.front();
    const ReidEvaluation& ev = m.evaluation;
    const int k = std::min<int>(kRankingTopK, static_cast<int>(ev.galleryIdentities.size()));
    QVERIFY(k >= 2);
    QVERIFY(!ev.queries.empty());
    RankingBrowser* browser = panel->rankingBrowser();
    int right = 0, wrong = 0;
    for (int r = 0; r < static_cast<int>(ev.queries.size()); ++r) {
      panel->rankings()->setCurrentCell(r, 0);
      const ReidQueryResult& q = ev.queries[static_cast<std::size_t>(r)];
      // The query is a person of the demo's ground truth in that frame-set.
      QVERIFY(w.groundTruth().find(q.frameset, q.person));
      QVERIFY(browser->query());
      QCOMPARE(browser->entryCount(), k);
      QVERIFY(!browser->query()->crops.empty());
      for (const QImage& c : browser->query()->crops) QVERIFY(!c.isNull());
      const QImage image = browser->grab().toImage().convertToFormat(QImage::Format_RGB32);
      for (int i = 0; i < k; ++i) {
        const RankingBrowserEntry& e = browser->query()->entries[static_cast<std::size_t>(i)];
        QCOMPARE(e.identity, QString::fromStdString(q.top[static_cast<std::size_t>(i)]));
        const bool isTruth = q.top[static_cast<std::size_t>(i)] == q.person;
        QCOMPARE(e.right, isTruth);
        (isTruth ? right : wrong)++;
        QVERIFY(!e.thumbnail.isNull());
        // The drawn frame has the right/wrong colour on all four sides.
        const QRect f = browser->entryFrame(i);
        const QColor want = isTruth ? RankingBrowser::rightColor() : RankingBrowser::wrongColor();
        const double dpr = image.devicePixelRatio();
        for (const QPoint p : {QPoint(f.center().x(), f.top() + 1), QPoint(f.center().x(), f.bottom() - 1),
                               QPoint(f.left() + 1, f.center().y()), QPoint(f.right() - 1, f.center().y())}) {
          const QRgb px = image.pixel(static_cast<int>(p.x() * dpr), static_cast<int>(p.y() * dpr));
          QVERIFY2(test::colorNear(px, want.red(), want.green(), want.blue(), 2),
                   qPrintable(QString("query %1 entry %2 frame pixel %3").arg(r).arg(i).arg(QColor(px).name())));
        }
        // The per-joint split adds up to the distance core/reid ranked by (float gallery).
        double sum = 0;
        int joints = 0;
        for (double c : e.contribution)
          if (std::isfinite(c)) sum += c, ++joints;
        QVERIFY(joints > 0);
        QVERIFY2(std::abs(sum - q.distances[static_cast<std::size_t>(i)]) < 1e-4,
                 qPrintable(QString("sum %1 vs distance %2").arg(sum).arg(q.distances[static_cast<std::size_t>(i)])));
        QCOMPARE(e.distance, q.distances[static_cast<std::size_t>(i)]);
      }
    }
    QVERIFY(right > 0);
    QVERIFY(wrong > 0);
  }

  void galleryPickerReachesTheGallerySelection() {
    MainWindow w;
    QString error;
    QVERIFY2(test::showWithDataset(w, demo_, &error), qPrintable(error));
    MatchingPanel* panel = w.matchingPanel();
    QTableWidget* picker = panel->galleryPicker();
    const auto& persons = w.dataset()->persons;
    const auto& framesets = w.dataset()->framesets;
    QCOMPARE(picker->rowCount(), static_cast<int>(persons.size()));
    QCOMPARE(picker->columnCount(), static_cast<int>(framesets.size()));
    // "0" for everybody: the first column checked.
    panel->setGallery(QString::number(framesets[0].index));
    for (int r = 0; r < picker->rowCount(); ++r)
      for (int c = 0; c < picker->columnCount(); ++c) QCOMPARE(picker->item(r, c)->checkState() == Qt::Checked, c == 0);

    // The first person's model from the third frame-set instead.
    picker->item(0, 0)->setCheckState(Qt::Unchecked);
    picker->item(0, 2)->setCheckState(Qt::Checked);
    const GallerySelection selection = parseGallerySelection(panel->request().gallery);
    for (std::size_t p = 0; p < persons.size(); ++p) {
      QCOMPARE(selection.contains(framesets[0].index, persons[p].id), p != 0);
      QCOMPARE(selection.contains(framesets[2].index, persons[p].id), p == 0);
      QVERIFY(!selection.contains(framesets[1].index, persons[p].id));
    }
    panel->setDescriptors({DescriptorKind::HistRgb});
    QVERIFY(run(panel));
    const ReidEvaluation& ev = panel->output()->methods.front().evaluation;
    QCOMPARE(ev.galleryFramesets, 2);
    QCOMPARE(ev.galleryIdentities.size(), persons.size());
    for (const ReidQueryResult& q : ev.queries) {
      QVERIFY(q.frameset != framesets[0].index && q.frameset != framesets[2].index);
    }
    // The browser shows the first person's thumbnail from its own model frame-set: the crop of
    // that observation, which the run's crops hold.
    const auto it = std::find(ev.galleryIdentities.begin(), ev.galleryIdentities.end(), persons[0].id);
    QVERIFY(it != ev.galleryIdentities.end());
    const auto& used = ev.galleryObservations[static_cast<std::size_t>(it - ev.galleryIdentities.begin())];
    QCOMPARE(used.size(), std::size_t(1));
  }

  void leaveOneOutQueriesEveryAppearanceOnce() {
    MainWindow w;
    QString error;
    QVERIFY2(test::showWithDataset(w, demo_, &error), qPrintable(error));
    MatchingPanel* panel = w.matchingPanel();
    panel->setGallery("1");
    panel->leaveOneOutButton()->click();
    QCOMPARE(QString::fromStdString(panel->request().gallery), QString(kLeaveOneOutGallery));
    QVERIFY(!panel->galleryPicker()->isEnabled());
    panel->setDescriptors({DescriptorKind::HistRgb});
    QVERIFY(run(panel));
    // Every annotated person of every frame-set is a query once (the demo's people are in all
    // frame-sets, so each has a true match among the other frame-sets).
    std::set<std::pair<int, std::string>> truth, queried;
    for (const PersonPose3D& pose : w.groundTruth().poses) truth.insert({pose.frameset, pose.person});
    const ReidEvaluation& ev = panel->output()->methods.front().evaluation;
    for (const ReidQueryResult& q : ev.queries) QVERIFY(queried.insert({q.frameset, q.person}).second);
    QVERIFY(queried == truth);
    // Off again: the frame-sets typed before.
    panel->leaveOneOutButton()->click();
    QCOMPARE(QString::fromStdString(panel->request().gallery), QString("1"));
    QVERIFY(panel->galleryPicker()->isEnabled());
  }

  // Signatures from the person in the studio: the fused people of the demo, each joint described
  // by its part of the 3D body on the foreground; the crops show what is described at full
  // brightness and the rest dimmed.
  void patchesFromThePersonReidentifyTheDemoAndShowWhatTheySample() {
    MainWindow w;
    QString error;
    QVERIFY2(test::showWithDataset(w, demo_, &error), qPrintable(error));
    MatchingPanel* panel = w.matchingPanel();
    // As `mvreid reid --results` does by default; only for a fusion run's skeletons.
    auto* fromThePerson = panel->findChild<QCheckBox*>("fromThePerson");
    QVERIFY(fromThePerson);
    QVERIFY(fromThePerson->isChecked());
    QVERIFY(!fromThePerson->isEnabled());
    QVERIFY(!panel->request().useFusion);
    fromThePerson->setChecked(false);
    QVERIFY(!panel->request().fromThePerson);
    fromThePerson->setChecked(true);
    QVERIFY(panel->request().fromThePerson);

    const Dataset& dataset = *w.dataset();
    const Annotations annotations = loadAnnotations(dataset.folder / kAnnotationsFileName);
    FusionRunOptions fuse;  // mvreid fuse --detector simulated
    fuse.fusion.method = FusionMethod::MinimumReprojectionError;
    fuse.output = temp_->path() / "matching-fused.json";
    const FusionRun fused = fuseDataset(dataset, fuse);
    const QString fusedFile = QString::fromStdString(fuse.output.string());
    QVERIFY(w.openResults(fusedFile));
    panel->setSkeletonSource(w.runs()->indexOf(fusedFile));
    QVERIFY(fromThePerson->isEnabled());
    QVERIFY(panel->request().useFusion && panel->request().fromThePerson);
    MatchingRunRequest request;
    request.descriptors = {DescriptorKind::HistHsv};
    request.gallery = "leave-one-out";
    request.useFusion = true;
    request.fromThePerson = true;
    const MatchingRunOutput person = runMatching(dataset, annotations, &fused.results, request);
    QVERIFY2(person.error.isEmpty(), qPrintable(person.error));
    request.fromThePerson = false;
    const MatchingRunOutput squares = runMatching(dataset, annotations, &fused.results, request);
    QVERIFY2(squares.error.isEmpty(), qPrintable(squares.error));

    // Every demo person is found again in the other frame-sets (the demo's ground truth).
    const ReidEvaluation& ev = person.methods.front().evaluation;
    QCOMPARE(ev.metrics.queries, static_cast<int>(dataset.framesets.size() * dataset.persons.size()));
    QCOMPARE(ev.metrics.rank1, 1.0);
    for (const ReidQueryResult& q : ev.queries) QVERIFY(w.groundTruth().find(q.frameset, q.person));

    // Same people, same crops, but what the signature does not see is dimmed.
    QCOMPARE(person.crops.size(), squares.crops.size());
    int darker = 0, views = 0;
    for (std::size_t o = 0; o < person.crops.size(); ++o)
      for (std::size_t v = 0; v < person.crops[o].size() && v < squares.crops[o].size(); ++v) {
        const QImage& a = person.crops[o][v];
        const QImage& b = squares.crops[o][v];
        if (a.isNull() || a.size() != b.size()) continue;
        ++views;
        double sumA = 0, sumB = 0;
        for (int y = 0; y < a.height(); ++y)
          for (int x = 0; x < a.width(); ++x) sumA += qGray(a.pixel(x, y)), sumB += qGray(b.pixel(x, y));
        if (sumA < 0.9 * sumB) ++darker;
      }
    QVERIFY(views > 0);
    QCOMPARE(darker, views);
  }

  // Last: it changes the settings the other cases start from (and clears them after).
  void matchingSettingsPersist() {
    {
      MainWindow w;
      MatchingPanel* p = w.matchingPanel();
      p->setDescriptors({DescriptorKind::Sift});
      auto* distance = p->findChild<QComboBox*>("distance");
      auto* strategy = p->findChild<QComboBox*>("strategy");
      QVERIFY(distance && strategy);
      distance->setCurrentIndex(distance->findData(static_cast<int>(DistanceKind::Bhattacharyya)));
      strategy->setCurrentIndex(strategy->findData(static_cast<int>(MatchingStrategy::Fsm)));
      p->leaveOneOutButton()->setChecked(true);
      p->findChild<QCheckBox*>("fromThePerson")->setChecked(false);
    }
    MainWindow again;
    const MatchingRunRequest r = again.matchingPanel()->request();
    QCOMPARE(r.descriptors, std::vector<DescriptorKind>{DescriptorKind::Sift});
    QVERIFY(r.distance && *r.distance == DistanceKind::Bhattacharyya);
    QCOMPARE(r.strategy, MatchingStrategy::Fsm);
    QCOMPARE(r.gallery, std::string(kLeaveOneOutGallery));
    QVERIFY(!r.fromThePerson);
    QSettings().clear();
    MainWindow fresh;
    QCOMPARE(fresh.matchingPanel()->request().strategy, MatchingStrategy::Spm);
  }
};

QTEST_MAIN(MatchingPanelTest)
#include "matching_panel_test.moc"
