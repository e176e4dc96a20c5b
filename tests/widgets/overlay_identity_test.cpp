// Camera views on the generated demo: the "all candidates" overlay draws every candidate of the
// simulated detector (core's simulateViewCandidates) at its joints and nothing elsewhere (and
// the parts-based detector's own candidates), and identity assignment (shortcut I, button,
// every view, a detection picked with Shift+click) is one undoable edit.

#include <QAction>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QComboBox>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QtTest>

#include "detection/detection_source.hpp"
#include "detection/detection_source_io.hpp"
#include "detection/simulated_detector.hpp"
#include "synthetic/synthetic_demo.hpp"
#include "pose/parts_detector.hpp"
#include "pipeline/frameset_detection.hpp"
#include "pose/parts_model.hpp"
#include "widget_test_support.hpp"
#include "widgets/annotation_session.hpp"
#include "widgets/camera_view.hpp"
#include "widgets/fusion_panel.hpp"
#include "widgets/main_window.hpp"

using namespace mvreid;

namespace {

QAction* overlayAction(MainWindow& w, const QString& text) {
  for (QAction* a : w.findChildren<QAction*>())
    if (a->text() == text) return a;
  return nullptr;
}

// The "All candidates" overlay of view v.
std::vector<Skeleton2D> drawnCandidates(MainWindow& w, std::size_t v) {
  std::vector<Skeleton2D> out;
  for (const OverlaySkeleton& o : w.cameraView(v)->overlays())
    if (o.kind == OverlayKind::Candidates) out.push_back(o.skeleton);
  return out;
}

// Same annotations, in any order (undo puts a removed one back at the end).
bool sameAnnotations(const Annotations& a, const Annotations& b) {
  if (a.items.size() != b.items.size()) return false;
  for (const PersonAnnotation& item : a.items) {
    const PersonAnnotation* other = findAnnotation(b, item.frameset, item.camera, item.person);
    if (!other || !(*other == item)) return false;
  }
  return true;
}

int difference(QRgb a, QRgb b) {
  return std::abs(qRed(a) - qRed(b)) + std::abs(qGreen(a) - qGreen(b)) + std::abs(qBlue(a) - qBlue(b));
}

}  // namespace

class OverlayIdentityTest : public QObject {
  Q_OBJECT
  std::unique_ptr<test::TempDir> temp_;
  std::filesystem::path demo_;

private slots:
  void initTestCase() {
    temp_ = std::make_unique<test::TempDir>();
    demo_ = test::freshSettingsAndDemo(*temp_, 2);
  }
  // The fusion panel keeps its detector between sessions: every test starts from the defaults.
  void init() { QSettings().clear(); }

  void allCandidatesDrawnAtCandidatePositions() {
    MainWindow w;
    QString error;
    QVERIFY2(test::showWithDataset(w, demo_, &error), qPrintable(error));
    w.waitForImages();
    QAction* candidates = overlayAction(w, "All candidates");
    QAction* truth = overlayAction(w, "Ground truth");
    QVERIFY(candidates && truth);
    QVERIFY(!candidates->isChecked());  // off by default
    truth->setChecked(false);
    w.setCurrentPerson("nobody");  // no editable annotation on top either
    QTest::qWait(30);
    const int fs = w.currentFrameSet();
    CameraView* view = w.cameraView(0);
    const Camera& cam = w.rig().cameras[0];
    const QImage off = view->grab().toImage().convertToFormat(QImage::Format_RGB32);
    candidates->setChecked(true);
    QVERIFY(view->overlayVisible(OverlayKind::Candidates));
    QTest::qWait(30);
    const QImage on = view->grab().toImage().convertToFormat(QImage::Format_RGB32);
    QCOMPARE(on.size(), off.size());

    // The fusion panel's detector: simulated with its k.
    SimulatedDetectorOptions options;
    options.k = w.fusionPanel()->runOptions().fusion.k;
    const ViewCandidates expected = simulateViewCandidates(w.session()->annotations(), fs, cam.id, options);
    QVERIFY(expected.size() >= 10);
    int checked = 0, changed = 0;
    QRectF drawn;
    for (const PoseCandidate& c : expected) {
      for (int j = 0; j < kJointCount; ++j) {
        if (!c.skeleton.valid[static_cast<std::size_t>(j)]) continue;
        const auto& q = c.skeleton.joints[static_cast<std::size_t>(j)];
        const QPointF at = view->imageToWidget(QPointF(q.x(), q.y()));
        drawn |= QRectF(at - QPointF(1, 1), at + QPointF(1, 1));
        if (q.x() < 0 || q.y() < 0 || q.x() >= cam.width || q.y() >= cam.height) continue;
        ++checked;
        if (test::countNear(on, at, 1, [&](QRgb) { return true; }) > 0) {
          const QPoint p = at.toPoint();
          if (difference(on.pixel(p), off.pixel(p)) > 20) ++changed;
        }
      }
    }
    QVERIFY(checked > 100);
    QVERIFY2(changed >= 0.95 * checked, qPrintable(QString("%1 of %2 candidate joints drawn").arg(changed).arg(checked)));
    // Nothing drawn away from the candidates (beyond the bounds of their joints).
    const QRect outside = drawn.adjusted(-4, -4, 4, 4).toAlignedRect();
    int strays = 0;
    for (int y = 30; y < on.height(); y += 3)
      for (int x = 0; x < on.width(); x += 3)
        if (!outside.contains(x, y) && difference(on.pixel(x, y), off.pixel(x, y)) > 0) ++strays;
    QCOMPARE(strays, 0);
    // Off again: the view is as before.
    candidates->setChecked(false);
    QTest::qWait(30);
    QCOMPARE(view->grab().toImage().convertToFormat(QImage::Format_RGB32), off);
  }

  void partsDetectorCandidatesComeFromTheDetector() {
    MVREID_QT_SHARED_FILE(model, "models/PARSE_model.mat");
    MainWindow w;
    QString error;
    QVERIFY2(test::showWithDataset(w, demo_, &error, {1200, 800}), qPrintable(error));
    // The fusion panel set to the parts-based detector with the shared model.
    QComboBox* detector = nullptr;
    for (QComboBox* box : w.fusionPanel()->findChildren<QComboBox*>())
      if (box->findText("Parts-based detector (PBD)") >= 0) detector = box;
    QVERIFY(detector);
    detector->setCurrentIndex(detector->findText("Parts-based detector (PBD)"));
    auto* path = w.fusionPanel()->findChild<QLineEdit*>("model");  // the declared option's editor
    QVERIFY(path);
    path->setText(QString::fromStdString(model.string()));
    QCOMPARE(w.fusionPanel()->runOptions().detector, FusionDetector::Pbd);
    // The panel's detection options reach the detector.
    // 200x200 on the demo's 640x480 views: f = max(200/640, 200/480), so both sizes count.
    auto* width = w.fusionPanel()->findChild<QDoubleSpinBox*>("target_width");
    auto* height = w.fusionPanel()->findChild<QDoubleSpinBox*>("target_height");
    auto* nms = w.fusionPanel()->findChild<QDoubleSpinBox*>("nms");
    auto* count = w.fusionPanel()->findChild<QSpinBox*>("candidates");
    QVERIFY(width && height && nms && count);
    QVERIFY(width->isEnabled() && height->isEnabled() && nms->isEnabled() && count->isEnabled());
    width->setValue(200);
    height->setValue(200);
    nms->setValue(0.1);
    count->setValue(1);  // NMS leaves 2 in the first view: the cap binds

    overlayAction(w, "All candidates")->setChecked(true);
    auto candidatesIn = [&w](std::size_t v) { return drawnCandidates(w, v); };
    // Detected in the background, then drawn.
    QTRY_VERIFY_WITH_TIMEOUT(!candidatesIn(0).empty(), 60000);
    const FrameSet* fs = w.dataset()->findFrameSet(w.currentFrameSet());
    DetectOptions options;
    options.targetWidth = 200;
    options.targetHeight = 200;
    options.nms = true;
    options.nmsOverlap = 0.1;
    options.topK = 1;
    for (std::size_t v = 0; v < w.cameraViewCount(); ++v) {
      const ViewCandidates expected =
          PartsDetector(readPartsModel(model.string())).detect(loadDatasetImage(*w.dataset(), *fs, w.rig().cameras[v].id), options);
      const auto drawn = candidatesIn(v);
      QCOMPARE(drawn.size(), expected.size());
      // The overlay lists them in reverse (the best drawn last, on top).
      for (std::size_t i = 0; i < expected.size(); ++i) {
        const Skeleton2D& d = drawn[drawn.size() - 1 - i];
        for (int j = 0; j < kJointCount; ++j) {
          QCOMPARE(d.valid[static_cast<std::size_t>(j)], expected[i].skeleton.valid[static_cast<std::size_t>(j)]);
          QVERIFY((d.joints[static_cast<std::size_t>(j)] - expected[i].skeleton.joints[static_cast<std::size_t>(j)]).norm() < 1e-9);
        }
      }
    }
  }

  void importedDetectionsAreADetectorOfThePanelAndTheOverlay() {
    // The demo with one imported source: every annotated person as a detection, confidence
    // 0.9, one joint of the first view at 0.1 (under the fusion's floor).
    const auto dir = temp_->path() / "imported";
    std::filesystem::copy(demo_, dir, std::filesystem::copy_options::recursive);
    const Dataset d = loadDataset(dir);
    const Annotations ann = loadAnnotations(dir / kAnnotationsFileName);
    DetectionSource source;
    source.name = "tool-coco_17";
    source.format = "coco";
    source.layout = "coco_17";
    source.cameras = d.cameras;
    for (const auto& f : d.framesets) {
      std::vector<ViewCandidates> views(d.cameras.size());
      for (std::size_t v = 0; v < d.cameras.size(); ++v)
        for (const PersonAnnotation* a : annotationsInView(ann, f.index, d.cameras[v])) {
          PoseCandidate c;
          c.skeleton = a->skeleton();
          c.skeleton.confidence.fill(0.9);
          c.score = 0.9;
          views[v].push_back(c);
        }
      if (!views[0].empty()) views[0][0].skeleton.confidence[0] = 0.1;
      source.framesets[f.index] = views;
    }
    saveDetectionSource(source, detectionSourcePath(d, source.name));

    MainWindow w;
    w.resize(1200, 800);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.openDataset(QString::fromStdString(dir.string())));
    auto* detector = w.fusionPanel()->findChild<QComboBox*>("detector");
    QVERIFY(detector);
    const int item = detector->findData("imported");
    QVERIFY(item >= 0);
    detector->setCurrentIndex(item);
    auto* sources = w.fusionPanel()->findChild<QComboBox*>("source");
    QVERIFY(sources && sources->isEnabled());
    sources->setCurrentIndex(sources->findData("tool-coco_17"));
    QCOMPARE(w.fusionPanel()->runOptions().detector, FusionDetector::Imported);
    QCOMPARE(w.fusionPanel()->runOptions().source, std::string("tool-coco_17"));

    overlayAction(w, "All candidates")->setChecked(true);
    auto candidatesIn = [&w](std::size_t v) { return drawnCandidates(w, v); };
    QTRY_VERIFY_WITH_TIMEOUT(!candidatesIn(0).empty(), 20000);
    const FrameSetDetections expected =
        detectFrameSet(d, *d.findFrameSet(w.currentFrameSet()), FrameSetDetector(d, w.fusionPanel()->runOptions()));
    for (std::size_t v = 0; v < w.cameraViewCount(); ++v) {
      const auto drawn = candidatesIn(v);
      QCOMPARE(drawn.size(), expected.views[v].size());
      for (std::size_t i = 0; i < drawn.size(); ++i)
        QCOMPARE(drawn[drawn.size() - 1 - i].valid, expected.views[v][i].skeleton.valid);
    }
    // The unsure head of the first view's best detection is not drawn.
    QVERIFY(!candidatesIn(0).back().valid[0]);
  }

  void pickedDetectionBecomesAnAnnotation() {
    const auto dir = temp_->path() / "pick";
    std::filesystem::copy(demo_, dir, std::filesystem::copy_options::recursive);
    MainWindow w;
    w.resize(1400, 900);
    w.show();
    w.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&w));
    QVERIFY(w.openDataset(QString::fromStdString(dir.string())));
    const int fs = w.currentFrameSet();
    const std::string cam0 = w.rig().cameras[0].id;
    // Person x loses its annotation in the first view; another person's candidates are shown.
    const std::string x = annotationsInView(w.session()->annotations(), fs, cam0).front()->person;
    for (int j = 0; j < kJointCount; ++j) w.session()->clearJoint(fs, cam0, x, j);
    QVERIFY(!findAnnotation(w.session()->annotations(), fs, cam0, x));
    overlayAction(w, "All candidates")->setChecked(true);
    overlayAction(w, "Ground truth")->setChecked(false);
    w.setCurrentPerson("nobody");
    QTest::qWait(30);
    CameraView* view = w.cameraView(0);
    const OverlaySkeleton* target = nullptr;
    for (const OverlaySkeleton& o : view->overlays())
      if (o.kind == OverlayKind::Candidates) target = &o;
    QVERIFY(target);
    int j0 = 0;
    while (!target->skeleton.valid[static_cast<std::size_t>(j0)]) ++j0;
    const auto& q = target->skeleton.joints[static_cast<std::size_t>(j0)];
    const QPoint click = view->imageToWidget(QPointF(q.x(), q.y())).toPoint();

    QSignalSpy picked(view, &CameraView::detectionPicked);
    const std::size_t before = w.session()->annotations().items.size();
    QTest::mouseClick(view, Qt::LeftButton, Qt::ShiftModifier, click);
    QCOMPARE(picked.count(), 1);
    QCOMPARE(w.session()->annotations().items.size(), before);  // picking edits nothing
    QVERIFY(view->pickedOverlay() >= 0);
    const Skeleton2D chosen = view->overlays()[static_cast<std::size_t>(view->pickedOverlay())].skeleton;
    QCOMPARE(view->overlays()[static_cast<std::size_t>(view->pickedOverlay())].kind, OverlayKind::Candidates);
    // The picked candidate has a joint under the click.
    double nearest = 1e9;
    for (int j = 0; j < kJointCount; ++j)
      if (chosen.valid[static_cast<std::size_t>(j)]) {
        const auto& c = chosen.joints[static_cast<std::size_t>(j)];
        const QPointF d = view->imageToWidget(QPointF(c.x(), c.y())) - QPointF(click);
        nearest = std::min(nearest, std::hypot(d.x(), d.y()));
      }
    QVERIFY(nearest <= 8.0);

    auto* box = w.findChild<QComboBox*>("assignIdentity");
    box->setCurrentIndex(box->findData(QString::fromStdString(x)));
    const std::size_t steps = w.session()->tool().history().size();
    QTest::keyClick(&w, Qt::Key_I);
    const PersonAnnotation* made = findAnnotation(w.session()->annotations(), fs, cam0, x);
    QVERIFY(made);
    const Camera& camera = w.rig().cameras[0];
    for (int j = 0; j < kJointCount; ++j) {
      const auto& ja = made->joints[static_cast<std::size_t>(j)];
      // A detection's joints off the image are left out, never written.
      const auto& c = chosen.joints[static_cast<std::size_t>(j)];
      QCOMPARE(ja.labelled(), chosen.valid[static_cast<std::size_t>(j)] && insideImage(camera, c.x(), c.y()));
      if (!ja.labelled()) continue;
      QCOMPARE(ja.visibility, Visibility::Visible);
      QCOMPARE(ja.x, chosen.joints[static_cast<std::size_t>(j)].x());
      QCOMPARE(ja.y, chosen.joints[static_cast<std::size_t>(j)].y());
    }
    QCOMPARE(w.currentPerson(), x);
    QCOMPARE(w.session()->tool().history().size(), steps + 1);
    QCOMPARE(view->pickedOverlay(), -1);
    w.session()->undo();
    QVERIFY(!findAnnotation(w.session()->annotations(), fs, cam0, x));
  }

  void identityAssignmentIsOneUndoableEdit() {
    const auto dir = temp_->path() / "assign";
    std::filesystem::copy(demo_, dir, std::filesystem::copy_options::recursive);
    std::filesystem::remove(dir / kAnnotationsFileName);
    MainWindow w;
    w.resize(1400, 900);
    w.show();
    w.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&w));
    QVERIFY(w.openDataset(QString::fromStdString(dir.string())));
    const int fs = w.currentFrameSet();
    const auto& persons = w.dataset()->persons;
    QVERIFY(persons.size() >= 3);
    const std::string a = persons[0].id, b = persons[1].id, c = persons[2].id;
    const std::string cam0 = w.rig().cameras[0].id, cam1 = w.rig().cameras[1].id;
    // Joints of `a` in two views, of `c` in the second.
    w.session()->setJoint(fs, cam0, a, 0, QPointF(100, 80));
    w.session()->setJoint(fs, cam0, a, 1, QPointF(102, 110));
    w.session()->setJoint(fs, cam1, a, 0, QPointF(300, 90));
    w.session()->setJoint(fs, cam1, c, 0, QPointF(400, 90));
    const Annotations before = w.session()->annotations();
    const std::size_t steps = w.session()->tool().history().size();

    // Shortcut I: the current view only.
    w.setCurrentPerson(a);
    w.setCurrentCamera(0);
    auto* box = w.findChild<QComboBox*>("assignIdentity");
    QVERIFY(box);
    box->setCurrentIndex(box->findData(QString::fromStdString(b)));
    QTest::keyClick(&w, Qt::Key_I);
    const Annotations& ann = w.session()->annotations();
    QVERIFY(!findAnnotation(ann, fs, cam0, a));
    const PersonAnnotation* moved = findAnnotation(ann, fs, cam0, b);
    QVERIFY(moved);
    QCOMPARE(moved->joints, findAnnotation(before, fs, cam0, a)->joints);
    QVERIFY(findAnnotation(ann, fs, cam1, a));  // the other view keeps its identity
    QCOMPARE(w.currentPerson(), b);
    QCOMPARE(w.session()->tool().history().size(), steps + 1);
    w.session()->undo();
    QVERIFY(sameAnnotations(w.session()->annotations(), before));
    w.session()->redo();
    QVERIFY(findAnnotation(w.session()->annotations(), fs, cam0, b));
    w.session()->undo();

    // The button, in every view: refused while `c` is annotated in the second view...
    w.setCurrentPerson(a);
    box->setCurrentIndex(box->findData(QString::fromStdString(c)));
    QString error;
    QVERIFY(!w.assignIdentity(c, true, &error));
    QVERIFY(error.contains(QString::fromStdString(c)));
    QVERIFY(sameAnnotations(w.session()->annotations(), before));
    // ...and done in both views with `b`, as one step.
    box->setCurrentIndex(box->findData(QString::fromStdString(b)));
    for (QCheckBox* check : w.findChildren<QCheckBox*>())
      if (check->text() == "in every view") check->setChecked(true);
    auto* button = w.findChild<QPushButton*>("assignButton");
    QVERIFY(button);
    QTest::mouseClick(button, Qt::LeftButton);
    QVERIFY(!findAnnotation(w.session()->annotations(), fs, cam0, a));
    QVERIFY(!findAnnotation(w.session()->annotations(), fs, cam1, a));
    QCOMPARE(findAnnotation(w.session()->annotations(), fs, cam1, b)->joints, findAnnotation(before, fs, cam1, a)->joints);
    QCOMPARE(w.session()->tool().history().size(), steps + 1);
    w.session()->undo();
    QVERIFY(sameAnnotations(w.session()->annotations(), before));
  }

  // A skeleton reprojected beside a camera's image is not drawn in the letterbox around it;
  // the same skeleton moved into the image is.
  void skeletonsOutsideTheImageAreNotDrawnInTheLetterbox() {
    CameraView view(0, "c0");
    view.resize(400, 200);  // a 100x100 image fits at scale 2 with 100 px of letterbox each side
    QImage image(100, 100, QImage::Format_RGB32);
    image.fill(QColor(128, 128, 128));
    view.setImage(image);
    view.fit();
    auto drawnPixels = [&view](double dx, int x0, int x1) {
      Skeleton2D s;
      for (int j = 0; j < kJointCount; ++j) {
        s.joints[static_cast<std::size_t>(j)] = Eigen::Vector2d(dx + 3.0 * (j % 4), 15.0 + 5.0 * j);
        s.valid[static_cast<std::size_t>(j)] = true;
      }
      OverlaySkeleton o;
      o.kind = OverlayKind::Fused;
      o.skeleton = s;
      o.identity = 0;  // the first identity's colour, a red
      view.setOverlays({o});
      view.setOverlayVisible(OverlayKind::Fused, true);
      const QImage shot = view.grab().toImage().convertToFormat(QImage::Format_RGB32);
      int red = 0;
      for (int y = 20; y < 180; ++y)
        for (int x = x0; x < x1; ++x)
          if (qRed(shot.pixel(x, y)) > 150 && qGreen(shot.pixel(x, y)) < 100) ++red;
      return red;
    };
    // Image x -40..-31 is widget x 21..40, in the left letterbox (widget x 0..99).
    QCOMPARE(drawnPixels(-40.0, 2, 98), 0);
    // Image x 40..49 is widget x 181..200, inside the image (widget x 100..299).
    QVERIFY(drawnPixels(40.0, 102, 298) > 50);
  }
};

QTEST_MAIN(OverlayIdentityTest)
#include "overlay_identity_test.moc"
