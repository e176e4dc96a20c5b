#pragma once
// A chart of the studio built from plain data (ChartData), so the same chart can be redrawn in
// its own window and exported: the context menu enlarges it (a window of its own that grows
// with it), exports PNG and SVG pictures and the data as CSV. Ticks follow the plot's size
// (whole numbers on integer axes such as ranks and frame-sets), hovering a point shows its
// values and clicking one emits pointClicked (e.g. to jump to that frame-set).

#include <optional>
#include <utility>
#include <vector>

#include <QChartView>
#include <QColor>
#include <QPointF>
#include <QPointer>
#include <QString>

class QDialog;

namespace mvreid {

struct ChartSeries {
  enum class Style { Line, LinePoints, Points };
  QString name;
  QColor color;
  Style style = Style::Line;
  Qt::PenStyle pen = Qt::SolidLine;
  std::vector<QPointF> points;  // non-finite values are left out
  // Per point, what the tooltip adds (e.g. "cam2/4/p1"); may be empty.
  std::vector<QString> labels;
  bool inLegend = true;
};

struct ChartData {
  QString title, xTitle, yTitle;
  bool integerX = false;  // ticks and hover values at whole numbers (ranks, frame-sets)
  std::optional<std::pair<double, double>> xRange, yRange;  // default: the data's
  std::vector<ChartSeries> series;
};

// Series colours that read apart and never look like the identity palette's saturated hues.
QColor chartColor(int index);

class ChartView : public QChartView {
  Q_OBJECT
public:
  explicit ChartView(QWidget* parent = nullptr);
  ~ChartView() override;

  void setData(ChartData data);
  const ChartData& data() const { return data_; }

  // Opens (or raises) the chart in its own resizable window; returns that window's chart.
  ChartView* enlarge();
  ChartView* enlarged() const { return enlarged_; }

  // Write the chart as the view shows it (PNG at `size` when given), or its data; false with
  // the reason in `error`.
  bool exportPng(const QString& path, QString* error = nullptr, QSize size = {});
  bool exportSvg(const QString& path, QString* error = nullptr);
  bool exportCsv(const QString& path, QString* error = nullptr) const;
  // "series,x,y[,label]" rows, one per point.
  static QString toCsv(const ChartData& data);

  // The data point nearest to `widgetPoint` within `radius` widget pixels: (series, point index).
  std::optional<std::pair<int, int>> pointNear(QPointF widgetPoint, double radius = 12.0) const;

signals:
  void pointClicked(int series, int index, QPointF value);

protected:
  void resizeEvent(QResizeEvent* event) override;
  void contextMenuEvent(QContextMenuEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;

private:
  void rebuild();
  void updateTicks();
  void applyCompactness();

  static constexpr int kCompactHeight = 280;

  ChartData data_;
  QPointer<QDialog> window_;
  QPointer<ChartView> enlarged_;
};

}  // namespace mvreid
