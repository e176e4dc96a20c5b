// The studio's charts on the generated demo: the CMC chart enlarged in its own window grows with
// it (measured from plotArea()), has whole-number rank ticks, exports a PNG of the view, an SVG
// and the curve's data as CSV; the fusion chart's ticks have room at the default layout and a
// click on a point jumps to its frame-set; playback steps through the frame-sets and the list
// scrolls along.

#include <cmath>

#include <QSignalSpy>
#include <QSvgRenderer>
#include <QTableWidget>
#include <QValueAxis>
#include <QtTest>

#include "widget_test_support.hpp"
#include "widgets/chart_view.hpp"
#include "widgets/frameset_browser.hpp"
#include "widgets/fusion_panel.hpp"
#include "widgets/main_window.hpp"
#include "widgets/matching_panel.hpp"

using namespace mvreid;

namespace {

QValueAxis* axis(ChartView* view, Qt::Orientation o) {
  const auto axes = view->chart()->axes(o);
  return axes.isEmpty() ? nullptr : qobject_cast<QValueAxis*>(axes.first());
}

}  // namespace

class ChartViewTest : public QObject {
  Q_OBJECT
  std::unique_ptr<test::TempDir> temp_;
  std::filesystem::path demo_;

private slots:
  void initTestCase() {
    temp_ = std::make_unique<test::TempDir>();
    demo_ = test::freshSettingsAndDemo(*temp_, 6);
  }

  void enlargedCmcGrowsWithItsWindowAndExports() {
    MainWindow w;
    QString error;
    QVERIFY2(test::showWithDataset(w, demo_, &error, QSize(1366, 768)), qPrintable(error));
    MatchingPanel* panel = w.matchingPanel();
    w.showPanel("matching");
    panel->setDescriptors({DescriptorKind::HistHsv, DescriptorKind::HistRgb});
    QSignalSpy done(panel, &MatchingPanel::finished);
    panel->start();
    QVERIFY(done.wait(120000));
    QVERIFY2(panel->output()->error.isEmpty(), qPrintable(panel->output()->error));
    const auto& rate = panel->output()->methods.front().evaluation.metrics.cmc.rate;
    QVERIFY(rate.size() >= 3);

    ChartView* big = panel->chart()->enlarge();
    QVERIFY(big);
    QWidget* window = big->window();
    QVERIFY(window != &w);
    window->resize(640, 420);
    QVERIFY(QTest::qWaitForWindowExposed(window));
    QTest::qWait(100);
    const QRectF small = big->chart()->plotArea();
    window->resize(1280, 840);
    QTest::qWait(100);
    const QRectF large = big->chart()->plotArea();
    QVERIFY2(large.width() > 1.7 * small.width() && large.height() > 1.7 * small.height(),
             qPrintable(QString("plot area %1x%2 -> %3x%4").arg(small.width()).arg(small.height()).arg(large.width()).arg(large.height())));
    // Ranks are whole numbers: ticks every whole rank or more, labels without decimals.
    QValueAxis* ranks = axis(big, Qt::Horizontal);
    QVERIFY(ranks);
    QCOMPARE(ranks->tickType(), QValueAxis::TicksDynamic);
    QVERIFY(ranks->tickInterval() >= 1.0 && std::abs(ranks->tickInterval() - std::round(ranks->tickInterval())) < 1e-12);
    QCOMPARE(ranks->labelFormat(), QStringLiteral("%.0f"));
    QCOMPARE(ranks->min(), 1.0);
    QCOMPARE(ranks->max(), static_cast<double>(rate.size()));

    // Exports: the PNG at the asked size, an SVG Qt can render, the curve's points as CSV.
    const QString png = QString::fromStdString((temp_->path() / "cmc.png").string());
    const QString svg = QString::fromStdString((temp_->path() / "cmc.svg").string());
    const QString csv = QString::fromStdString((temp_->path() / "cmc.csv").string());
    QVERIFY2(big->exportPng(png, &error, QSize(900, 600)), qPrintable(error));
    QCOMPARE(QImage(png).size(), QSize(900, 600));
    QVERIFY2(big->exportSvg(svg, &error), qPrintable(error));
    QSvgRenderer renderer(svg);
    QVERIFY(renderer.isValid());
    QVERIFY2(panel->chart()->exportCsv(csv, &error), qPrintable(error));
    QFile f(csv);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QStringList lines = QString::fromUtf8(f.readAll()).split('\n', Qt::SkipEmptyParts);
    QCOMPARE(lines.front(), QStringLiteral("series,Rank,Recognition rate (%),label"));
    int row = 0;
    const QString name = panel->output()->methods.front().name;
    for (const QString& line : lines.mid(1)) {
      if (!line.startsWith(name + ',')) continue;
      const QStringList cells = line.split(',');
      QCOMPARE(cells[1].toInt(), row + 1);
      QVERIFY(std::abs(cells[2].toDouble() - 100.0 * rate[static_cast<std::size_t>(row)]) < 1e-6);
      ++row;
    }
    QCOMPARE(row, static_cast<int>(rate.size()));
  }

  void fusionChartIsReadableAndClicksJump() {
    MainWindow w;
    QString error;
    QVERIFY2(test::showWithDataset(w, demo_, &error, QSize(1366, 768)), qPrintable(error));
    std::vector<int> all;
    for (const auto& fs : w.dataset()->framesets) all.push_back(fs.index);
    w.browser()->selectFrameSets(all);
    QSignalSpy done(w.fusionPanel(), &FusionPanel::finished);
    w.fusionPanel()->start();
    QVERIFY(done.wait(120000));
    w.showPanel("fusion");
    QTest::qWait(100);
    ChartView* chart = w.fusionPanel()->chart();
    const QRectF plot = chart->chart()->plotArea();
    // At 1366x768 the plot has room, and each x label at least 60 px.
    QVERIFY2(plot.height() >= 80 && plot.width() >= 150, qPrintable(QString("%1x%2").arg(plot.width()).arg(plot.height())));
    QValueAxis* x = axis(chart, Qt::Horizontal);
    QVERIFY(x);
    const double labels = (x->max() - x->min()) / x->tickInterval() + 1;
    QVERIFY2(plot.width() / labels >= 60, qPrintable(QString("%1 labels in %2 px").arg(labels).arg(plot.width())));
    QCOMPARE(x->labelFormat(), QStringLiteral("%.0f"));

    // A click on the last frame-set's mean jumps there.
    const ChartData& data = chart->data();
    int series = -1;
    for (int s = 0; s < static_cast<int>(data.series.size()); ++s)
      if (data.series[static_cast<std::size_t>(s)].style == ChartSeries::Style::LinePoints) series = s;
    QVERIFY(series >= 0);
    const QPointF target = data.series[static_cast<std::size_t>(series)].points.back();
    const QPointF inChart = chart->chart()->mapToPosition(target, chart->chart()->series()[series]);
    const QPoint at = chart->mapFromScene(chart->chart()->mapToScene(inChart));
    QVERIFY(w.currentFrameSet() != static_cast<int>(target.x()));
    QTest::mouseClick(chart->viewport(), Qt::LeftButton, {}, at);
    QTRY_COMPARE_WITH_TIMEOUT(w.currentFrameSet(), static_cast<int>(target.x()), 1000);
  }

  void playbackStepsAndTheListScrollsAlong() {
    MainWindow w;
    QString error;
    QVERIFY2(test::showWithDataset(w, demo_, &error, QSize(1280, 800)), qPrintable(error));
    FrameSetBrowser* browser = w.browser();
    QCOMPARE(w.currentFrameSet(), w.dataset()->framesets.front().index);
    browser->setRate(25.0);
    browser->setPlaying(true);
    QVERIFY(browser->playing());
    // It stops by itself on the last frame-set.
    QTRY_VERIFY_WITH_TIMEOUT(!browser->playing(), 5000);
    QCOMPARE(w.currentFrameSet(), w.dataset()->framesets.back().index);
    QTableWidget* table = browser->table();
    const QRect item = table->visualItemRect(table->item(table->currentRow(), 0));
    QVERIFY(table->viewport()->rect().contains(item));
    // Space plays again from the start.
    browser->setPlaying(true);
    QTRY_VERIFY_WITH_TIMEOUT(w.currentFrameSet() != w.dataset()->framesets.back().index, 2000);
    browser->setPlaying(false);
  }
};

QTEST_MAIN(ChartViewTest)
#include "chart_view_test.moc"
