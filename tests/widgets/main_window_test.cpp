// The main window on the generated demo: ground-truth overlays drawn where the core projects
// the 3D ground truth, joints placed by synthetic mouse clicks, undo/redo, autosave content,
// and the triangulated proposal at the core's projection.

#include <QChartView>
#include <QCheckBox>
#include <QComboBox>
#include <QLineSeries>
#include <QSettings>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTableWidget>
#include <QStandardPaths>
#include <QtTest>

#include "synthetic/synthetic_demo.hpp"
#include "fusion/fusion_result_io.hpp"
#include "geometry/projection.hpp"
#include "geometry/triangulation.hpp"
#include "widget_test_support.hpp"
#include "evaluation/fusion_evaluation.hpp"
#include "widgets/annotation_session.hpp"
#include "widgets/frameset_browser.hpp"
#include "widgets/fusion_panel.hpp"
#include "widgets/matching_panel.hpp"
#include "widgets/camera_view.hpp"
#include "widgets/chart_view.hpp"
#include "widgets/main_window.hpp"
#include "widgets/scene_builder.hpp"
#include "widgets/scene_view.hpp"

using namespace mvreid;

class MainWindowTest : public QObject {
  Q_OBJECT
  std::unique_ptr<test::TempDir> temp_;
  std::filesystem::path demo_;
  std::filesystem::path blank_;  // the demo without annotations

  static QPointF fitted(const CameraView* v, const Camera& cam, const Eigen::Vector2d& px) {
    // The fit transform, computed here from the widget and image sizes.
    const double s = std::min(v->width() / double(cam.width), v->height() / double(cam.height));
    const QPointF off((v->width() - cam.width * s) / 2.0, (v->height() - cam.height * s) / 2.0);
    return off + QPointF(px.x() + 0.5, px.y() + 0.5) * s;
  }

private slots:
  void initTestCase() {
    temp_ = std::make_unique<test::TempDir>();
    demo_ = test::freshSettingsAndDemo(*temp_, 3);
    blank_ = temp_->path() / "blank";
    std::filesystem::copy(demo_, blank_, std::filesystem::copy_options::recursive);
    std::filesystem::remove(blank_ / kAnnotationsFileName);
  }

  void groundTruthOverlayAtProjectedJoints() {
    MainWindow w;
    QString error;
    QVERIFY2(test::showWithDataset(w, demo_, &error), qPrintable(error));
    // The demo is labelled as synthetic wherever it is named.
    QVERIFY2(w.statusBar()->currentMessage().endsWith(QStringLiteral("(synthetic demo)")), qPrintable(w.statusBar()->currentMessage()));
    QVERIFY(w.windowTitle().contains(QStringLiteral("synthetic demo")));
    QCOMPARE(w.cameraViewCount(), w.rig().cameras.size());
    const int fs = w.dataset()->framesets[1].index;
    w.setCurrentFrameSet(fs);
    w.waitForImages();
    QTest::qWait(50);
    int checked = 0, found = 0;
    for (const PersonPose3D* pose : w.groundTruth().inFrameSet(fs)) {
      const int identity = static_cast<int>(std::find_if(w.dataset()->persons.begin(), w.dataset()->persons.end(),
                                                         [&](const auto& p) { return p.id == pose->person; }) -
                                            w.dataset()->persons.begin());
      const scene::Rgb c = scene::identityColor(identity);
      for (std::size_t v = 0; v < w.cameraViewCount(); ++v) {
        const Camera& cam = w.rig().cameras[v];
        CameraView* view = w.cameraView(v);
        const QImage image = view->grab().toImage();
        const PersonAnnotation* ann = findAnnotation(w.session()->annotations(), fs, cam.id, pose->person);
        for (int j = 0; j < kJointCount; ++j) {
          if (!pose->skeleton.valid[static_cast<std::size_t>(j)] || !ann ||
              ann->joints[static_cast<std::size_t>(j)].visibility != Visibility::Visible)
            continue;
          const auto px = projectPoint(cam, pose->skeleton.joints[static_cast<std::size_t>(j)]);
          if (!px || px->x() < 0 || px->y() < 0 || px->x() >= cam.width || px->y() >= cam.height) continue;
          ++checked;
          const QPointF at = fitted(view, cam, *px);
          // Left joints are rings (the current person's in a lighter tint, 3.5 to 6.5 px out).
          const bool left = jointName(j).starts_with("left_");
          const QColor tint = QColor(c.r, c.g, c.b).lighter(160);
          const auto drawn = [&](QRgb p) {
            return test::colorNear(p, c.r, c.g, c.b, 12) || (left && test::colorNear(p, tint.red(), tint.green(), tint.blue(), 12));
          };
          if (test::countNear(image, at, left ? 6 : 3, drawn) > 0) ++found;
        }
      }
    }
    QVERIFY(checked > 50);
    // Joints can hide under another person's joints drawn later; nearly all must show.
    QVERIFY2(found >= 0.9 * checked, qPrintable(QString("%1 of %2 joints drawn").arg(found).arg(checked)));
  }

  void markJointsUndoRedoAutosaveAndProposals() {
    MainWindow w;
    w.resize(1400, 900);
    w.show();
    w.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&w));
    QString error;
    QVERIFY2(w.openDataset(QString::fromStdString(blank_.string()), &error), qPrintable(error));
    QVERIFY(w.session()->annotations().items.empty());
    const int fs = w.currentFrameSet();
    const std::string person = w.dataset()->persons.front().id;
    w.setCurrentPerson(person);
    w.setSequenceMode(false);
    const int head = static_cast<int>(Joint::Head);
    w.armJoint(head);
    QTest::qWait(20);

    const PersonPose3D* truth = w.groundTruth().find(fs, person);
    QVERIFY(truth);
    const Rig& rig = w.rig();
    QVERIFY(rig.cameras.size() >= 3);
    std::vector<QPointF> placed;
    for (std::size_t v = 0; v < 2; ++v) {
      CameraView* view = w.cameraView(v);
      const auto px = projectPoint(rig.cameras[v], truth->skeleton.joints[static_cast<std::size_t>(head)]);
      QVERIFY(px);
      const QPoint click = fitted(view, rig.cameras[v], *px).toPoint();
      QTest::mouseClick(view, Qt::LeftButton, {}, click);
      // The click places once it cannot be the first of a double click.
      QTRY_VERIFY(findAnnotation(w.session()->annotations(), fs, rig.cameras[v].id, person));
      const PersonAnnotation* a = findAnnotation(w.session()->annotations(), fs, rig.cameras[v].id, person);
      const auto& j = a->joints[static_cast<std::size_t>(head)];
      QCOMPARE(j.visibility, Visibility::Visible);
      // The click lands within one widget pixel of the projected head.
      const double perWidgetPixel = rig.cameras[v].width / (view->width() * 1.0);
      QVERIFY(std::hypot(j.x - px->x(), j.y - px->y()) <= 1.5 * std::max(1.0, perWidgetPixel));
      placed.push_back(QPointF(j.x, j.y));
    }
    QCOMPARE(w.session()->tool().history().size(), std::size_t(2));

    // The proposal in the third view is the core's triangulation projected by the core.
    std::vector<Observation> obs;
    for (std::size_t v = 0; v < 2; ++v) obs.push_back(Observation{v, Eigen::Vector2d(placed[v].x(), placed[v].y()), 1.0});
    const TriangulatedPoint tp = triangulate(rig, obs);
    QVERIFY(tp);
    const auto expected = projectPoint(rig.cameras[2], *tp.point);
    QVERIFY(expected);
    const auto props = w.session()->tool().proposals();
    QCOMPARE(props.size(), rig.cameras.size() - 2);
    QCOMPARE(props.front().camera, std::size_t(2));
    QVERIFY(std::hypot(props.front().pixel.x() - expected->x(), props.front().pixel.y() - expected->y()) < 1e-9);
    QVERIFY(std::abs(props.front().errorPx - tp.meanReprojectionErrorPx()) < 1e-9);

    // Undo removes the second mark (and its proposal); redo restores it.
    w.session()->undo();
    QVERIFY(!findAnnotation(w.session()->annotations(), fs, rig.cameras[1].id, person));
    QVERIFY(w.session()->tool().proposals().empty());
    w.session()->redo();
    QVERIFY(findAnnotation(w.session()->annotations(), fs, rig.cameras[1].id, person));

    // Accept the proposal with the A key.
    w.setCurrentCamera(2);
    QTest::keyClick(&w, Qt::Key_A);
    const PersonAnnotation* third = findAnnotation(w.session()->annotations(), fs, rig.cameras[2].id, person);
    QVERIFY(third);
    QVERIFY(std::hypot(third->joints[0].x - expected->x(), third->joints[0].y - expected->y()) < 1e-9);

    // V marks it occluded, Delete clears it, undo brings it back.
    QTest::keyClick(&w, Qt::Key_V);
    QCOMPARE(findAnnotation(w.session()->annotations(), fs, rig.cameras[2].id, person)->joints[0].visibility,
             Visibility::Occluded);
    QTest::keyClick(&w, Qt::Key_Delete);
    QVERIFY(!findAnnotation(w.session()->annotations(), fs, rig.cameras[2].id, person));
    w.session()->undo();
    QVERIFY(findAnnotation(w.session()->annotations(), fs, rig.cameras[2].id, person));

    // Autosave within two seconds of the last change, with the same content.
    const std::filesystem::path file = blank_ / kAnnotationsFileName;
    QTRY_VERIFY_WITH_TIMEOUT(std::filesystem::exists(file) && !w.session()->hasUnsavedChanges(), 2000);
    const Annotations onDisk = loadAnnotations(file);
    QCOMPARE(onDisk.items.size(), w.session()->annotations().items.size());
    for (const auto& item : w.session()->annotations().items) {
      const PersonAnnotation* d = findAnnotation(onDisk, item.frameset, item.camera, item.person);
      QVERIFY(d);
      for (int j = 0; j < kJointCount; ++j) {
        QCOMPARE(d->joints[static_cast<std::size_t>(j)].visibility, item.joints[static_cast<std::size_t>(j)].visibility);
        QVERIFY(std::abs(d->joints[static_cast<std::size_t>(j)].x - item.joints[static_cast<std::size_t>(j)].x) < 1e-6);
        QVERIFY(std::abs(d->joints[static_cast<std::size_t>(j)].y - item.joints[static_cast<std::size_t>(j)].y) < 1e-6);
      }
    }
  }

  void swapLeftRightAndDrag() {
    MainWindow w;
    w.resize(1200, 800);
    w.show();
    w.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&w));
    const auto dir = temp_->path() / "swap";
    std::filesystem::copy(demo_, dir, std::filesystem::copy_options::recursive);
    QVERIFY(w.openDataset(QString::fromStdString(dir.string())));
    QTest::qWait(50);  // let the new views take their place in the layout
    const int fs = w.currentFrameSet();
    const Camera& cam = w.rig().cameras[0];
    const PersonAnnotation* a = annotationsInView(w.session()->annotations(), fs, cam.id).front();
    const PersonAnnotation before = *a;
    w.setCurrentPerson(before.person);
    w.setCurrentCamera(0);
    QTest::keyClick(&w, Qt::Key_M);
    const PersonAnnotation* after = findAnnotation(w.session()->annotations(), fs, cam.id, before.person);
    for (int j = 0; j < kJointCount; ++j) {
      QCOMPARE(after->joints[static_cast<std::size_t>(j)], before.joints[static_cast<std::size_t>(mirroredJoint(j))]);
    }
    w.session()->undo();
    QCOMPARE(*findAnnotation(w.session()->annotations(), fs, cam.id, before.person), before);

    // Drag the first labelled joint by 20 widget pixels.
    int j0 = 0;
    while (!before.joints[static_cast<std::size_t>(j0)].labelled()) ++j0;
    CameraView* view = w.cameraView(0);
    const auto& bj = before.joints[static_cast<std::size_t>(j0)];
    const QPoint from = fitted(view, cam, Eigen::Vector2d(bj.x, bj.y)).toPoint();
    const QPoint to = from + QPoint(20, 0);
    QTest::mousePress(view, Qt::LeftButton, {}, from);
    QMouseEvent move(QEvent::MouseMove, QPointF(to), view->mapToGlobal(QPointF(to)), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(view, &move);
    QTest::mouseRelease(view, Qt::LeftButton, {}, to);
    const auto& moved = findAnnotation(w.session()->annotations(), fs, cam.id, before.person)->joints[static_cast<std::size_t>(j0)];
    const QPointF expected = view->widgetToImage(QPointF(to));
    QVERIFY(std::hypot(moved.x - expected.x(), moved.y - expected.y()) < 1e-9);
    QVERIFY2(moved.x > bj.x, qPrintable(QString("joint %1 from %2 to %3 (click %4 -> %5)").arg(j0).arg(bj.x).arg(moved.x).arg(from.x()).arg(to.x())));
  }

  void fusionPanelMatchesTheCli() {
    MainWindow w;
    QString error;
    QVERIFY2(test::showWithDataset(w, demo_, &error), qPrintable(error));
    std::vector<int> all;
    for (const auto& fs : w.dataset()->framesets) all.push_back(fs.index);
    w.browser()->selectFrameSets(all);
    FusionPanel* panel = w.fusionPanel();
    panel->setMethod(FusionMethod::MinimumReprojectionError);
    QSignalSpy done(panel, &FusionPanel::finished);
    panel->start();
    QVERIFY(done.wait(60000));
    QVERIFY(panel->output());
    QVERIFY2(panel->output()->error.isEmpty(), qPrintable(panel->output()->error));
    QCOMPARE(panel->table()->rowCount(), static_cast<int>(w.dataset()->framesets.size()));
    // The single-camera baseline names its detector: simulated here, never "PBD".
    QCOMPARE(panel->table()->horizontalHeaderItem(4)->text(), QStringLiteral("Best detection, simulated (px)"));
    // Single camera, fused and MRE reprojection: a dot per picture and a line of frame-set means each.
    QCOMPARE(panel->chart()->data().series.size(), std::size_t(6));
    QCOMPARE(panel->chart()->chart()->series().size(), 6);

    QVERIFY(!panel->runOptions().fusion.robustJoints);
    panel->findChild<QCheckBox*>("robust_joints")->setChecked(true);
    QVERIFY(panel->runOptions().fusion.robustJoints);
    panel->findChild<QCheckBox*>("robust_joints")->setChecked(false);
    // The search defaults to auto, as on the command line.
    QCOMPARE(panel->runOptions().fusion.search, MreSearchMode::Auto);
    auto* search = panel->findChild<QComboBox*>("search");
    search->setCurrentIndex(search->findData(QStringLiteral("fast")));
    QCOMPARE(panel->runOptions().fusion.search, MreSearchMode::Fast);
    search->setCurrentIndex(search->findData(QStringLiteral("auto")));

    const auto out = temp_->path() / "cli_results.json";
    const auto cli = test::runCli({"fuse", "--dataset", demo_.string(), "--method", "mre", "--output", out.string(), "--quiet"});
    QVERIFY2(cli.exitCode == 0, cli.err.c_str());
    const PoseEvaluationReport expected =
        evaluateFusionResults(loadAnnotations(demo_ / kAnnotationsFileName), {loadFusionResults(out)}).evaluation.report();
    const PoseEvaluationReport& got = panel->output()->report;
    QCOMPARE(got.pictures.size(), expected.pictures.size());
    QVERIFY(!got.pictures.empty());
    for (const auto& [name, values] : expected.perPictureErrorPx) {
      const auto it = got.perPictureErrorPx.find(name);
      QVERIFY2(it != got.perPictureErrorPx.end(), name.c_str());
      QCOMPARE(it->second.size(), values.size());
      for (std::size_t i = 0; i < values.size(); ++i) {
        QVERIFY((std::isnan(values[i]) && std::isnan(it->second[i])) || std::abs(values[i] - it->second[i]) < 1e-6);
      }
    }
    // The fused overlay is now drawn in the views.
    QVERIFY(w.cameraView(0)->overlayVisible(OverlayKind::Fused));
    // The 3D scene's grid lies on the floor the CLI finds under the same people (the demo's
    // floor is z = 0, the ankle plane a few centimetres above it).
    const auto cliFloor = loadFusionResults(out).floor;
    QVERIFY(cliFloor);
    const scene::Floor& shown = w.sceneView()->scene().floor();
    QVERIFY((shown.up - cliFloor->normal).norm() < 1e-9);
    QVERIFY(std::abs(cliFloor->height(shown.origin)) < 1e-9);
    QVERIFY(shown.origin.z() > 0.02 && shown.origin.z() < 0.16);
  }

  void matchingDrawsCmc() {
    MainWindow w;
    QString error;
    QVERIFY2(test::showWithDataset(w, demo_, &error), qPrintable(error));
    MatchingPanel* panel = w.matchingPanel();
    panel->setDescriptors({DescriptorKind::HistHsv});
    w.showPanel("matching");
    QSignalSpy done(panel, &MatchingPanel::finished);
    panel->start();
    QVERIFY(done.wait(120000));
    QVERIFY(panel->output());
    QVERIFY2(panel->output()->error.isEmpty(), qPrintable(panel->output()->error));
    QCOMPARE(panel->output()->methods.size(), std::size_t(1));
    const ReidEvaluation& ev = panel->output()->methods.front().evaluation;
    const auto& rate = ev.metrics.cmc.rate;
    QCOMPARE(static_cast<int>(rate.size()), ev.metrics.galleryIdentities);
    QVERIFY(ev.metrics.queries > 0);
    for (std::size_t r = 1; r < rate.size(); ++r) QVERIFY(rate[r] >= rate[r - 1]);
    QVERIFY(std::abs(rate.back() - 1.0) < 1e-12);
    // The chart holds that curve and is drawn: the series colour appears in the panel's image.
    const auto series = panel->chart()->chart()->series();
    QCOMPARE(series.size(), 1);
    auto* line = qobject_cast<QLineSeries*>(series.front());
    QVERIFY(line);
    QCOMPARE(line->count(), static_cast<int>(rate.size()));
    for (int i = 0; i < line->count(); ++i) QVERIFY(std::abs(line->at(i).y() - 100.0 * rate[static_cast<std::size_t>(i)]) < 1e-9);
    QTest::qWait(50);
    const QImage image = panel->chart()->grab().toImage();
    const QColor c = line->color();
    int hits = 0;
    for (int y = 0; y < image.height(); ++y)
      for (int x = 0; x < image.width(); ++x)
        if (test::colorNear(image.pixel(x, y), c.red(), c.green(), c.blue(), 30)) ++hits;
    QVERIFY2(hits > 20, qPrintable(QString("CMC curve pixels: %1").arg(hits)));
    QCOMPARE(panel->summary()->rowCount(), 1);
    QCOMPARE(panel->rankings()->rowCount(), static_cast<int>(ev.queries.size()));
  }
};

QTEST_MAIN(MainWindowTest)
#include "main_window_test.moc"
