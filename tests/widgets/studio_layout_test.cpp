// The studio's layout, measured from widget geometry: the camera views take at least 60 % of a
// 1920x1080 window; the window fits 1366x768 and 1280x800 screens with every default dock
// shown (the screenshot mode's PNG has exactly that size); the grid fills every cell and
// maximises one view; View > Reset layout and the views-only mode.

#include <QDockWidget>
#include <QImage>
#include <QProcess>
#include <QtTest>

#include "widget_test_support.hpp"
#include "widgets/camera_view.hpp"
#include "widgets/main_window.hpp"
#include "widgets/view_grid.hpp"

using namespace mvreid;

namespace {

double area(const QRect& r) { return double(r.width()) * r.height(); }

// Every dock of the default layout is open (a tab of the panel column or the frame-set list).
bool everyDockShown(MainWindow& w, QString* which) {
  for (const QString& name : MainWindow::panelNames()) {
    if (name == QLatin1String("views")) continue;
    QDockWidget* d = w.dock(name);
    if (!d || d->isHidden() || d->isFloating() || w.dockWidgetArea(d) != Qt::RightDockWidgetArea) {
      *which = name;
      return false;
    }
  }
  return true;
}

}  // namespace

class StudioLayoutTest : public QObject {
  Q_OBJECT
  std::unique_ptr<test::TempDir> temp_;
  std::filesystem::path demo_;

private slots:
  void initTestCase() {
    temp_ = std::make_unique<test::TempDir>();
    demo_ = test::freshSettingsAndDemo(*temp_, 3);
  }

  void viewsTakeMostOfA1920x1080Window() {
    MainWindow w;
    QString error;
    QVERIFY2(test::showWithDataset(w, demo_, &error, QSize(1920, 1080)), qPrintable(error));
    QTest::qWait(100);
    QCOMPARE(w.size(), QSize(1920, 1080));
    const double share = area(w.viewGrid()->geometry()) / area(w.rect());
    QVERIFY2(share >= 0.60, qPrintable(QString("views take %1 % of the window").arg(100 * share, 0, 'f', 1)));
    QString which;
    QVERIFY2(everyDockShown(w, &which), qPrintable(which));
  }

  void fitsSmallScreensWithEveryDock() {
    for (const QSize size : {QSize(1366, 768), QSize(1280, 800)}) {
      MainWindow w;
      QString error;
      QVERIFY2(test::showWithDataset(w, demo_, &error, size), qPrintable(error));
      QTest::qWait(100);
      const QSize min = w.minimumSizeHint().expandedTo(w.minimumSize());
      QVERIFY2(min.width() <= size.width() && min.height() <= size.height(),
               qPrintable(QString("minimum %1x%2 for %3x%4").arg(min.width()).arg(min.height()).arg(size.width()).arg(size.height())));
      QCOMPARE(w.size(), size);
      QString which;
      QVERIFY2(everyDockShown(w, &which), qPrintable(which));
      QVERIFY(area(w.viewGrid()->geometry()) / area(w.rect()) >= 0.5);
    }
  }

  void screenshotHasExactlyTheAskedSize() {
    for (const QString size : {QStringLiteral("1366x768"), QStringLiteral("1280x800")}) {
      const QString png = QString::fromStdString((temp_->path() / ("shot-" + size.toStdString() + ".png")).string());
      QProcess studio;
      studio.start(MVREID_STUDIO_PATH, {"--dataset", QString::fromStdString(demo_.string()), "--size", size, "--screenshot", png});
      QVERIFY(studio.waitForFinished(120000));
      QVERIFY2(studio.exitCode() == 0, studio.readAllStandardError().constData());
      const QImage image(png);
      QVERIFY(!image.isNull());
      QCOMPARE(QString("%1x%2").arg(image.width()).arg(image.height()), size);
    }
  }

  void gridUsesEveryCellAndMaximisesOneView() {
    // Three 640x480 views in a 1200x900 area: one row of three shows them at scale 0.62 (357 000
    // pixels covered), two rows (two above, one below) at 0.93 (806 000), three rows at 0.62.
    QCOMPARE(viewRows({QSize(640, 480), QSize(640, 480), QSize(640, 480)}, QSize(1200, 900)), (std::vector<int>{2, 1}));
    // Five HD views in a wide strip: one row (scale 0.2 each) beats two (at most 0.1); in 1400x1000
    // rows of 2, 2, 1 (scale 0.31, 978 000 pixels) beat 3, 2 (0.24 and 0.36, 914 000).
    QCOMPARE(viewRows(std::vector<QSize>(5, QSize(1920, 1080)), QSize(1920, 220)), (std::vector<int>{5}));
    QCOMPARE(viewRows(std::vector<QSize>(5, QSize(1920, 1080)), QSize(1400, 1000)), (std::vector<int>{2, 2, 1}));

    MainWindow w;
    QString error;
    QVERIFY2(test::showWithDataset(w, demo_, &error, QSize(1600, 1000)), qPrintable(error));
    QTest::qWait(50);
    QCOMPARE(w.cameraViewCount(), std::size_t(3));
    ViewGrid* grid = w.viewGrid();
    int rowsSum = 0;
    for (int n : grid->rows()) rowsSum += n;
    QCOMPARE(rowsSum, 3);
    // The views tile the grid: their areas add up to the grid's (minus the 2 px gaps).
    double covered = 0;
    for (std::size_t v = 0; v < w.cameraViewCount(); ++v) covered += area(w.cameraView(v)->geometry());
    QVERIFY2(covered >= 0.97 * area(grid->rect()), qPrintable(QString("%1 of %2").arg(covered).arg(area(grid->rect()))));

    // A double click maximises a view within the grid, another brings the grid back.
    CameraView* second = w.cameraView(1);
    QTest::mouseDClick(second, Qt::LeftButton, {}, second->rect().center());
    QTest::qWait(20);
    QCOMPARE(grid->maximised(), 1);
    QVERIFY(second->isVisible() && !w.cameraView(0)->isVisible());
    QVERIFY(area(second->geometry()) >= 0.97 * area(grid->rect()));
    QTest::mouseDClick(second, Qt::LeftButton, {}, second->rect().center());
    QTest::qWait(20);
    QCOMPARE(grid->maximised(), -1);
    QVERIFY(w.cameraView(0)->isVisible());
  }

  void resetLayoutAndViewsOnly() {
    MainWindow w;
    QString error;
    QVERIFY2(test::showWithDataset(w, demo_, &error, QSize(1600, 1000)), qPrintable(error));
    QTest::qWait(50);
    const double before = area(w.viewGrid()->geometry());
    // Views only: no dock, the views take the window's middle; then the docks come back.
    w.setViewsOnly(true);
    QTest::qWait(50);
    for (const QString& name : MainWindow::panelNames())
      if (QDockWidget* d = w.dock(name)) QVERIFY2(!d->isVisible(), qPrintable(name));
    QVERIFY(area(w.viewGrid()->geometry()) > 1.3 * before);
    w.setViewsOnly(false);
    QTest::qWait(50);
    QString which;
    QVERIFY2(everyDockShown(w, &which), qPrintable(which));

    // Scatter the docks; Reset layout puts every one back.
    w.dock("matching")->setFloating(true);
    w.dock("scene")->hide();
    w.addDockWidget(Qt::LeftDockWidgetArea, w.dock("browser"));
    QVERIFY(!everyDockShown(w, &which));
    w.resetLayout();
    QTest::qWait(50);
    QVERIFY2(everyDockShown(w, &which), qPrintable(which));
    QVERIFY(area(w.viewGrid()->geometry()) / area(w.rect()) >= 0.55);
  }
};

QTEST_MAIN(StudioLayoutTest)
#include "studio_layout_test.moc"
