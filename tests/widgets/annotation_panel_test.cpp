// Annotating a real recording (the Panoptic demo imported as a user would) through synthetic
// mouse and key events only: people added from the panel, joints clicked in two views,
// proposals accepted in the other three, undo and redo across frame-sets; the file on disk is
// checked against the core's own triangulation and projection. Misplaced clicks (a double
// click, the margin, a drag off the image) leave the file as the rules say, a dataset with a
// missing and a truncated image opens with both views marked, and the clicks a researcher
// needs for three people in five views are counted.

#include <cmath>
#include <numeric>

#include <QCursor>
#include <QGuiApplication>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QStatusBar>
#include <QStyleHints>
#include <QTableWidget>
#include <QtTest>

#include "annotation/annotation_progress.hpp"
#include "dataset/persons.hpp"
#include "geometry/projection.hpp"
#include "geometry/triangulation.hpp"
#include "widget_test_support.hpp"
#include "widgets/annotation_panel.hpp"
#include "widgets/annotation_session.hpp"
#include "widgets/camera_view.hpp"
#include "widgets/main_window.hpp"

using namespace mvreid;
namespace fs = std::filesystem;

namespace {

constexpr const char* kCameras = "00_03,00_06,00_12,00_13,00_23";

// A standing person in the Panoptic world (metres, y down, the floor at y = 0) at (x, z),
// turned by `angle` about the vertical: the three places below are seen whole by all five
// cameras (found once from the calibration, 50 px or more from every image border).
Skeleton3D panopticPerson(double x, double z, double angle) {
  static const double joints[kJointCount][3] = {  // lateral (right < 0), height (up < 0), forward
      {0, -1.72, 0},     {0, -1.50, 0},     {-0.18, -1.43, 0},  {-0.22, -1.15, 0.03}, {-0.24, -0.90, 0.08},
      {0.18, -1.43, 0},  {0.22, -1.15, 0.03}, {0.24, -0.90, 0.08}, {-0.10, -0.92, 0},  {-0.11, -0.50, 0.03},
      {-0.12, -0.08, 0}, {0.10, -0.92, 0},  {0.11, -0.50, 0.03}, {0.12, -0.08, 0}};
  Skeleton3D s;
  const double c = std::cos(angle), sn = std::sin(angle);
  for (int j = 0; j < kJointCount; ++j) {
    const double l = joints[j][0], f = joints[j][2];
    s.joints[static_cast<std::size_t>(j)] = Eigen::Vector3d(x + l * c - f * sn, joints[j][1], z + l * sn + f * c);
    s.valid[static_cast<std::size_t>(j)] = true;
  }
  return s;
}

const Skeleton3D& person(int i) {
  static const Skeleton3D people[3] = {panopticPerson(-0.55, -0.25, 1.6), panopticPerson(-0.30, -0.15, 2.4),
                                       panopticPerson(-0.35, -0.40, 0.8)};
  return people[i];
}

Eigen::Vector2d toEigen(QPointF p) { return {p.x(), p.y()}; }

}  // namespace

class AnnotationPanelTest : public QObject {
  Q_OBJECT
  std::unique_ptr<test::TempDir> temp_;
  fs::path imported_;
  int actions_ = 0;  // clicks and key presses of the user

  fs::path copyOfImport(const std::string& name) {
    const fs::path to = temp_->path() / name;
    fs::copy(imported_, to, fs::copy_options::recursive | fs::copy_options::copy_symlinks);
    return to;
  }

  [[nodiscard]] bool open(MainWindow& w, const fs::path& dataset, QString* error) {
    w.resize(1500, 950);
    w.show();
    w.activateWindow();
    if (!QTest::qWaitForWindowActive(&w)) {
      *error = "the window did not become active";
      return false;
    }
    QCursor::setPos(w.mapToGlobal(QPoint(-50, -50)));  // the pointer is over no view until a test moves it
    if (!w.openDataset(QString::fromStdString(dataset.string()), error)) return false;
    QTest::qWait(50);  // the views take their place in the layout
    w.waitForImages();
    return true;
  }

  // A click where the camera sees `pixel` (rounded to the widget pixel a hand would hit).
  void click(CameraView* v, const Eigen::Vector2d& pixel) {
    QTest::mouseClick(v, Qt::LeftButton, {}, v->imageToWidget(QPointF(pixel.x(), pixel.y())).toPoint());
    ++actions_;
  }
  void key(MainWindow& w, Qt::Key k, Qt::KeyboardModifiers m = {}) {
    QTest::keyClick(&w, k, m);
    ++actions_;
  }
  void clickButton(MainWindow& w, const char* name) {
    auto* b = w.findChild<QPushButton*>(name);
    QVERIFY2(b, name);
    QTest::mouseClick(b, Qt::LeftButton);
    ++actions_;
  }
  void clickJointRow(MainWindow& w, int joint) {
    QTableWidget* table = w.annotationPanel()->jointTable();
    const QRect cell = table->visualRect(table->model()->index(joint, 0));
    QTest::mouseClick(table->viewport(), Qt::LeftButton, {}, cell.center());
    ++actions_;
  }
  // A click waits out the double-click interval before it places: let it (a loaded machine
  // may fire the timer late).
  static void settle(const MainWindow& w) {
    QTest::qWait(QGuiApplication::styleHints()->mouseDoubleClickInterval() + 20);
    const auto waiting = [&w] {
      for (std::size_t c = 0; c < w.cameraViewCount(); ++c)
        if (w.cameraView(c)->hasPendingClick()) return true;
      return false;
    };
    QTRY_VERIFY_WITH_TIMEOUT(!waiting(), 10000);
  }

  static const JointAnnotation* joint(const Annotations& a, int frameset, const std::string& cam, const std::string& who, int j) {
    const PersonAnnotation* p = findAnnotation(a, frameset, cam, who);
    return p && p->joints[static_cast<std::size_t>(j)].labelled() ? &p->joints[static_cast<std::size_t>(j)] : nullptr;
  }
  // The pointer points into `a`: a temporary would leave it dangling.
  static const JointAnnotation* joint(const Annotations&& a, int, const std::string&, const std::string&, int) = delete;

  // Every joint of `who` in the views that were not clicked is the core's triangulation of
  // the clicked ones, projected by the core.
  static void checkAgainstCore(const Annotations& onDisk, const Rig& rig, int frameset, const std::string& who,
                               const std::vector<int>& joints, const std::vector<std::size_t>& clicked) {
    for (int j : joints) {
      std::vector<Observation> marks;
      for (std::size_t c : clicked) {
        const JointAnnotation* m = joint(onDisk, frameset, rig.cameras[c].id, who, j);
        QVERIFY2(m, qPrintable(QString("joint %1 not clicked in %2").arg(j).arg(QString::fromStdString(rig.cameras[c].id))));
        marks.push_back({c, Eigen::Vector2d(m->x, m->y), 1.0});
      }
      const TriangulatedPoint point = triangulate(rig, marks);
      QVERIFY(point);
      for (std::size_t c = 0; c < rig.cameras.size(); ++c) {
        if (std::find(clicked.begin(), clicked.end(), c) != clicked.end()) continue;
        const JointAnnotation* got = joint(onDisk, frameset, rig.cameras[c].id, who, j);
        QVERIFY2(got, qPrintable(QString("joint %1 missing in %2").arg(j).arg(QString::fromStdString(rig.cameras[c].id))));
        const auto expected = projectPoint(rig.cameras[c], *point.point);
        QVERIFY(expected);
        QVERIFY2(std::hypot(got->x - expected->x(), got->y - expected->y()) < 1e-6,
                 qPrintable(QString("joint %1 in %2: (%3, %4) vs (%5, %6)").arg(j).arg(QString::fromStdString(rig.cameras[c].id))
                                .arg(got->x).arg(got->y).arg(expected->x()).arg(expected->y())));
        QCOMPARE(got->visibility, Visibility::Visible);
      }
    }
  }

private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QSettings().clear();
    // Real clicks wait out the double-click interval; a short one keeps the test quick.
    QGuiApplication::styleHints()->setMouseDoubleClickInterval(150);
    temp_ = std::make_unique<test::TempDir>();
    MVREID_QT_SHARED_FILE(calibration, "data/panoptic-demo/camera_parameters.json");
    imported_ = temp_->path() / "panoptic";
    const auto r = test::runCli({"import", "panoptic", calibration.parent_path().string(), "--cameras", kCameras,
                                 "--output", imported_.string(), "-q"});
    QVERIFY2(r.exitCode == 0, r.err.c_str());
  }

  void onePersonOnTwoFrameSetsWithUndoAndRedo() {
    const fs::path dir = copyOfImport("one");
    MainWindow w;
    QString error;
    QVERIFY2(open(w, dir, &error), qPrintable(error));
    const Rig& rig = w.rig();
    QCOMPARE(rig.cameras.size(), std::size_t(5));
    QVERIFY(w.dataset()->persons.empty());
    const int fs0 = w.dataset()->framesets[0].index, fs1 = w.dataset()->framesets[1].index;

    // Nobody listed: a click places nothing and says why.
    click(w.cameraView(0), {900, 500});
    settle(w);
    QVERIFY(w.session()->annotations().items.empty());
    QVERIFY2(w.statusBar()->currentMessage().contains("Add a person"), qPrintable(w.statusBar()->currentMessage()));

    clickButton(w, "addPerson");
    QCOMPARE(w.currentPerson(), std::string("A"));
    QCOMPARE(w.dataset()->persons.size(), std::size_t(1));

    // Head, neck, shoulders and hips in the first two views; the joint list arms each.
    const std::vector<int> marked = {0, 1, 2, 5, 8, 11};
    const Skeleton3D& s = person(0);
    for (std::size_t c : {0u, 1u}) {
      for (int j : marked) {
        clickJointRow(w, j);
        QCOMPARE(w.armedJoint(), j);
        click(w.cameraView(c), *projectPoint(rig.cameras[c], s.joints[static_cast<std::size_t>(j)]));
      }
    }
    settle(w);
    QCOMPARE(w.session()->tool().history().size(), 2 * marked.size() + 1);
    // Proposed in the other three views at once, each drawn there.
    for (std::size_t c = 2; c < 5; ++c) QCOMPARE(w.cameraView(c)->proposals().size(), marked.size());
    QCOMPARE(w.annotationPanel()->jointTable()->item(0, 3)->text(), QString("\u25cb"));  // proposed

    // The view under the mouse takes Ctrl+A; Shift+A takes the rest.
    QTest::mouseMove(w.cameraView(2), w.cameraView(2)->rect().center());
    QTRY_COMPARE(w.currentCamera(), 2);
    key(w, Qt::Key_A, Qt::ControlModifier);
    QCOMPARE(annotationsOfPerson(w.session()->annotations(), fs0, "A").size(), std::size_t(3));
    key(w, Qt::Key_A, Qt::ShiftModifier);
    QCOMPARE(frameSetProgress(*w.dataset(), w.session()->annotations(), fs0).joints, static_cast<int>(5 * marked.size()));
    QCOMPARE(w.annotationPanel()->jointTable()->item(0, 5)->text(), QString("\u25cf"));  // placed

    // The next frame-set: head and neck in two other views, accepted everywhere.
    QCursor::setPos(w.mapToGlobal(QPoint(-50, -50)));
    key(w, Qt::Key_PageDown);
    QCOMPARE(w.currentFrameSet(), fs1);
    w.waitForImages();
    const Skeleton3D s1 = panopticPerson(-0.50, -0.20, 1.5);
    for (std::size_t c : {1u, 3u}) {
      for (int j : {0, 1}) {
        clickJointRow(w, j);
        click(w.cameraView(c), *projectPoint(rig.cameras[c], s1.joints[static_cast<std::size_t>(j)]));
      }
    }
    settle(w);
    key(w, Qt::Key_A, Qt::ShiftModifier);
    key(w, Qt::Key_S, Qt::ControlModifier);
    const fs::path file = dir / kAnnotationsFileName;
    const Annotations saved = loadAnnotations(file);
    checkAgainstCore(saved, rig, fs0, "A", marked, {0, 1});
    checkAgainstCore(saved, rig, fs1, "A", {0, 1}, {1, 3});
    QCOMPARE(loadDataset(dir).persons, (Persons{{"A", "", ""}}));

    // Undo walks back across frame-sets, each time to where the edit was made, and says so.
    const std::size_t edits = w.session()->tool().history().size();
    key(w, Qt::Key_Z, Qt::ControlModifier);  // the acceptance in frame-set 1
    QCOMPARE(w.currentFrameSet(), fs1);
    QVERIFY2(w.statusBar()->currentMessage().startsWith(QString("Undone: frame-set %1, person A: accept 6 proposed joint(s) in every view").arg(fs1)),
             qPrintable(w.statusBar()->currentMessage()));
    for (int i = 0; i < 4; ++i) key(w, Qt::Key_Z, Qt::ControlModifier);  // the four clicks there
    QCOMPARE(w.currentFrameSet(), fs1);
    QCOMPARE(w.currentCamera(), 1);
    key(w, Qt::Key_Z, Qt::ControlModifier);  // Shift+A in frame-set 0: back there
    QCOMPARE(w.currentFrameSet(), fs0);
    key(w, Qt::Key_Z, Qt::ControlModifier);  // Ctrl+A in view 2 of frame-set 0
    QCOMPARE(w.currentCamera(), 2);
    QVERIFY2(w.statusBar()->currentMessage() == QString("Undone: frame-set %1, 00_12, person A: accept 6 proposed joint(s)").arg(fs0),
             qPrintable(w.statusBar()->currentMessage()));
    key(w, Qt::Key_Z, Qt::ControlModifier);  // the left hip in view 1
    QCOMPARE(w.currentCamera(), 1);
    QCOMPARE(w.armedJoint(), static_cast<int>(Joint::LeftHip));
    QVERIFY2(w.statusBar()->currentMessage() == QString("Undone: frame-set %1, 00_06, person A: place left hip").arg(fs0),
             qPrintable(w.statusBar()->currentMessage()));
    QVERIFY(!joint(w.session()->annotations(), fs0, "00_06", "A", static_cast<int>(Joint::LeftHip)));
    // The History lists where and what.
    auto* history = w.findChild<QListWidget*>("history");
    QVERIFY(history);
    QCOMPARE(history->count(), static_cast<int>(edits) + 1);
    QCOMPARE(history->item(static_cast<int>(edits))->text(), QString("frame-set %1, person A: accept 6 proposed joint(s) in every view").arg(fs1));

    // Redo: Ctrl+Y and Ctrl+Shift+Z, forward again to frame-set 1.
    for (std::size_t i = 0; i < 4; ++i) key(w, Qt::Key_Y, Qt::ControlModifier);
    for (std::size_t i = 0; i < 4; ++i) key(w, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QCOMPARE(w.currentFrameSet(), fs1);
    QCOMPARE(w.session()->tool().history().position(), edits);
    key(w, Qt::Key_S, Qt::ControlModifier);
    const Annotations again = loadAnnotations(file);
    checkAgainstCore(again, rig, fs0, "A", marked, {0, 1});
    checkAgainstCore(again, rig, fs1, "A", {0, 1}, {1, 3});
    QCOMPARE(again.items.size(), saved.items.size());
  }

  void misplacedClicksFollowTheRules() {
    const fs::path dir = copyOfImport("misplaced");
    MainWindow w;
    QString error;
    QVERIFY2(open(w, dir, &error), qPrintable(error));
    key(w, Qt::Key_P);
    QCOMPARE(w.currentPerson(), std::string("A"));
    const int fs0 = w.currentFrameSet();
    CameraView* view = w.cameraView(1);
    const Camera& cam = w.rig().cameras[1];
    const Eigen::Vector2d head = *projectPoint(cam, person(0).joints[0]);

    // A double click (the window system's own sequence: press, release, press, double click,
    // release) enlarges the view and places nothing.
    const QPoint at = view->mapTo(&w, view->imageToWidget(QPointF(head.x(), head.y())).toPoint());
    QTest::mouseDClick(w.windowHandle(), Qt::LeftButton, {}, at);
    settle(w);
    QVERIFY(w.session()->annotations().items.empty());
    QVERIFY(w.cameraView(0)->isHidden());
    QTest::qWait(100);  // the enlarged view takes its place

    // The margin beside the image (the enlarged view is not 16:9): nothing placed, and the
    // status bar says where.
    const QPointF topLeft = view->imageToWidget(QPointF(-0.5, -0.5));
    const QPointF bottomRight = view->imageToWidget(QPointF(cam.width - 0.5, cam.height - 0.5));
    QVERIFY2(topLeft.y() > 6 || topLeft.x() > 6, "the view shows no margin at this size");
    const QPoint margin = topLeft.y() > 6 ? QPoint(static_cast<int>((topLeft.x() + bottomRight.x()) / 2), static_cast<int>(topLeft.y() / 2))
                                          : QPoint(static_cast<int>(topLeft.x() / 2), static_cast<int>((topLeft.y() + bottomRight.y()) / 2));
    QTest::mouseClick(view, Qt::LeftButton, {}, margin);
    settle(w);
    QVERIFY(w.session()->annotations().items.empty());
    QVERIFY2(w.statusBar()->currentMessage().contains("outside the image of 00_06"), qPrintable(w.statusBar()->currentMessage()));

    // A joint dragged off the image stays on its border, in one "move".
    click(view, head);
    settle(w);
    QVERIFY(joint(w.session()->annotations(), fs0, cam.id, "A", 0));
    const std::size_t edits = w.session()->tool().history().size();
    const QPoint from = view->imageToWidget(QPointF(head.x(), head.y())).toPoint();
    QTest::mousePress(view, Qt::LeftButton, {}, from);
    for (int step = 1; step <= 5; ++step) {
      const QPoint to = from + (margin - from) * step / 5;
      QMouseEvent move(QEvent::MouseMove, QPointF(to), view->mapToGlobal(QPointF(to)), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
      QApplication::sendEvent(view, &move);
    }
    QTest::mouseRelease(view, Qt::LeftButton, {}, margin);
    QCOMPARE(w.session()->tool().history().size(), edits + 1);
    QCOMPARE(w.session()->tool().history().edits().back().action, EditAction::Move);
    key(w, Qt::Key_S, Qt::ControlModifier);
    const Annotations afterDrag = loadAnnotations(dir / kAnnotationsFileName);
    const JointAnnotation* moved = joint(afterDrag, fs0, cam.id, "A", 0);
    QVERIFY(moved);
    QVERIFY(insideImage(cam, moved->x, moved->y));
    const QPointF dropped = view->widgetToImage(QPointF(margin));
    if (topLeft.y() > 6) {
      QCOMPARE(moved->y, -0.5);
      QVERIFY(std::abs(moved->x - dropped.x()) < 1e-9);
    } else {
      QCOMPARE(moved->x, -0.5);
      QVERIFY(std::abs(moved->y - dropped.y()) < 1e-9);
    }
    QVERIFY(w.session()->tool().history().edits().size() == edits + 1);

    // A double click on the enlarged view returns to the grid and places nothing.
    const std::vector<PersonAnnotation> before = w.session()->annotations().items;
    QTest::mouseDClick(w.windowHandle(), Qt::LeftButton, {}, view->mapTo(&w, view->rect().center()));
    settle(w);
    QTRY_VERIFY(!w.cameraView(0)->isHidden());
    QVERIFY(w.session()->annotations().items == before);
    QVERIFY(w.session()->tool().history().edits().size() == edits + 1);
  }

  void missingAndTruncatedImagesAreMarked() {
    const fs::path dir = copyOfImport("broken");
    Dataset d = loadDataset(dir);
    const FrameSet& f = d.framesets.front();
    const fs::path missing = d.imagePath(f, "00_12");
    fs::remove(missing);
    // A JPEG cut in half: OpenCV alone would show it grey.
    const fs::path cut = d.imagePath(f, "00_13");
    const std::string bytes = readFileBytes(fs::canonical(cut));
    fs::remove(cut);
    writeFileAtomic(cut, bytes.substr(0, bytes.size() / 2));

    MainWindow w;
    w.resize(1500, 950);
    w.show();
    w.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&w));
    QString error;
    QVERIFY2(w.openDataset(QString::fromStdString(dir.string()), &error), qPrintable(error));
    // Missing: known at open, said at once; truncated: found when it is decoded, said then.
    QVERIFY2(w.statusBar()->currentMessage().contains("1 image(s) missing, first: " + QString::fromStdString(missing.string())),
             qPrintable(w.statusBar()->currentMessage()));
    QVERIFY(w.cameraView(2)->imageProblem().contains("missing"));
    w.waitForImages();
    QTRY_VERIFY(w.cameraView(3)->imageProblem().contains("truncated"));
    QVERIFY2(w.statusBar()->currentMessage().contains("JPEG data is truncated"), qPrintable(w.statusBar()->currentMessage()));
    QVERIFY(w.cameraView(0)->imageProblem().isEmpty());
    QVERIFY(!w.cameraView(0)->image().isNull());
    // The placeholder is drawn in its warning colour.
    const QImage shown = w.cameraView(2)->grab().toImage();
    int amber = 0;
    for (int y = 0; y < shown.height(); y += 2)
      for (int x = 0; x < shown.width(); x += 2) amber += test::colorNear(shown.pixel(x, y), 255, 190, 90, 30);
    QVERIFY2(amber > 20, qPrintable(QString("%1 warning pixels").arg(amber)));

    key(w, Qt::Key_P);
    click(w.cameraView(2), {900, 500});
    settle(w);
    QVERIFY(w.session()->annotations().items.empty());
    QVERIFY2(w.statusBar()->currentMessage().contains("cannot be shown"), qPrintable(w.statusBar()->currentMessage()));
    QCOMPARE(w.annotationPanel()->jointTable()->item(0, 3)->text(), QString("\u2715"));
    QCOMPARE(w.annotationPanel()->jointTable()->item(0, 4)->text(), QString("\u2715"));
    click(w.cameraView(0), {900, 500});
    settle(w);
    QCOMPARE(w.session()->annotations().items.size(), std::size_t(1));
    // The other frame-sets are whole.
    key(w, Qt::Key_PageDown);
    w.waitForImages();
    QTRY_VERIFY(!w.cameraView(2)->image().isNull());
    QVERIFY(w.cameraView(2)->imageProblem().isEmpty());
  }

  // The done-when of the annotation tool: three people, 14 joints, five views, with the
  // proposals doing the work; the clicks and keys are counted.
  // The CLI edits the dataset the studio has open: the studio's next save keeps both edits (on
  // disk and in the People list); an edit of what the CLI removed is refused and stays unsaved.
  void anotherProcesssEditsJoinTheOpenDataset() {
    const fs::path dir = copyOfImport("shared");
    MainWindow w;
    QString error;
    QVERIFY2(open(w, dir, &error), qPrintable(error));
    w.session()->setAutosaveDelay(3600 * 1000);  // saved by Ctrl+S only, whatever the machine's load
    key(w, Qt::Key_P);
    QCOMPARE(w.currentPerson(), std::string("A"));
    const int fs0 = w.currentFrameSet();
    const std::string cam0 = w.rig().cameras[0].id;
    auto place = [&](int j) {
      clickJointRow(w, j);
      click(w.cameraView(0), *projectPoint(w.rig().cameras[0], person(0).joints[static_cast<std::size_t>(j)]));
      settle(w);
      QVERIFY(joint(w.session()->annotations(), fs0, cam0, "A", j));
    };
    place(0);
    key(w, Qt::Key_S, Qt::ControlModifier);
    place(1);  // unsaved while the CLI edits
    auto cli = [&](std::vector<std::string> args) {
      args.insert(args.begin(), "persons");
      args.insert(args.begin() + 2, {"--dataset", dir.string()});
      const auto r = test::runCli(args);
      QVERIFY2(r.exitCode == 0, r.err.c_str());
    };
    cli({"add", "--name", "Zoe"});
    cli({"describe", "--person", "A", "--description", "red coat"});
    key(w, Qt::Key_S, Qt::ControlModifier);
    QVERIFY(!w.session()->hasUnsavedChanges());
    const Persons both{{"A", "", "red coat"}, {"B", "Zoe", ""}};
    QCOMPARE(loadDataset(dir).persons, both);
    QCOMPARE(w.dataset()->persons, both);
    const Annotations onDisk = loadAnnotations(dir / kAnnotationsFileName);
    QVERIFY(joint(onDisk, fs0, cam0, "A", 0) && joint(onDisk, fs0, cam0, "A", 1));
    QListWidget* people = w.annotationPanel()->personList();
    QCOMPARE(people->count(), 2);
    QCOMPARE(people->item(0)->text(), QString("A \u2014 red coat"));
    QCOMPARE(people->item(1)->text(), QString("B  Zoe"));

    // A's right shoulder placed here while the CLI removes A with their views.
    place(2);
    cli({"remove", "--person", "A", "--with-annotations"});
    key(w, Qt::Key_S, Qt::ControlModifier);
    const QString expected = QString::fromStdString(dir.string() + ": frame-set " + std::to_string(fs0) + ", camera \"" + cam0 +
                                                    "\", person \"A\": joints.right_shoulder: changed here, removed by another process");
    QVERIFY2(w.statusBar()->currentMessage().contains(expected), qPrintable(w.statusBar()->currentMessage()));
    QVERIFY(w.session()->hasUnsavedChanges());
    QCOMPARE(loadDataset(dir).persons, (Persons{{"B", "Zoe", ""}}));
    QVERIFY(loadAnnotations(dir / kAnnotationsFileName).items.empty());
    QVERIFY(joint(w.session()->annotations(), fs0, cam0, "A", 2));
  }

  void threePeopleInFiveViewsUnderThreeClicksPerJoint() {
    const fs::path dir = copyOfImport("three");
    MainWindow w;
    QString error;
    QVERIFY2(open(w, dir, &error), qPrintable(error));
    const Rig& rig = w.rig();
    const int fs0 = w.currentFrameSet();
    actions_ = 0;
    for (int p = 0; p < 3; ++p) {
      key(w, Qt::Key_P);  // a new person, current, the head armed; sequence mode arms the rest
      for (std::size_t c : {0u, 1u}) {
        for (int j = 0; j < kJointCount; ++j) click(w.cameraView(c), *projectPoint(rig.cameras[c], person(p).joints[static_cast<std::size_t>(j)]));
      }
      settle(w);
      key(w, Qt::Key_A, Qt::ShiftModifier);
    }
    key(w, Qt::Key_S, Qt::ControlModifier);
    const int joints = 3 * kJointCount;
    const double perJoint = (actions_ - 1) / static_cast<double>(joints);  // Ctrl+S not counted
    qInfo("%d clicks and keys for 3 people x 14 joints x 5 views: %.2f per joint per person", actions_ - 1, perJoint);
    QVERIFY(perJoint < 3.0);

    Dataset d = loadDataset(dir);
    QCOMPARE(d.persons.size(), std::size_t(3));
    const Annotations onDisk = loadAnnotations(dir / kAnnotationsFileName);
    const FrameSetProgress progress = frameSetProgress(d, onDisk, fs0);
    QCOMPARE(progress.persons, 3);
    QCOMPARE(progress.joints, 3 * 5 * kJointCount);
    QVERIFY(progress.complete());
    validateAnnotations(onDisk, d, "annotations.json");  // every joint on its image
    std::vector<int> all(kJointCount);
    std::iota(all.begin(), all.end(), 0);
    for (const DatasetPerson& p : d.persons) checkAgainstCore(onDisk, rig, fs0, p.id, all, {0, 1});
    // Each clicked joint is where the person is: within a widget pixel of the projection.
    for (int p = 0; p < 3; ++p) {
      for (std::size_t c : {0u, 1u}) {
        const double pixel = 1.0 / w.cameraView(c)->zoom();
        for (int j = 0; j < kJointCount; ++j) {
          const JointAnnotation* m = joint(onDisk, fs0, rig.cameras[c].id, d.persons[static_cast<std::size_t>(p)].id, j);
          const Eigen::Vector2d truth = *projectPoint(rig.cameras[c], person(p).joints[static_cast<std::size_t>(j)]);
          QVERIFY(m && std::hypot(m->x - truth.x(), m->y - truth.y()) <= pixel);
        }
      }
    }
    // The frame-set browser calls it annotated; N finds the next incomplete one.
    key(w, Qt::Key_N);
    QCOMPARE(w.currentFrameSet(), w.dataset()->framesets[1].index);
  }
};

QTEST_MAIN(AnnotationPanelTest)
#include "annotation_panel_test.moc"
