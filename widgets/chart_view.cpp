#include "chart_view.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <QBuffer>
#include <QChart>
#include <QContextMenuEvent>
#include <QDialog>
#include <QFileDialog>
#include <QFileInfo>
#include <QGuiApplication>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QMenu>
#include <QMessageBox>
#include <QPainter>
#include <QSaveFile>
#include <QScatterSeries>
#include <QScreen>
#include <QSvgGenerator>
#include <QToolTip>
#include <QValueAxis>
#include <QVBoxLayout>

namespace mvreid {
namespace {

// The smallest of 1, 2, 5 x 10^n that splits `range` into at most `ticks` intervals.
double niceStep(double range, int ticks) {
  if (!(range > 0) || ticks < 1) return 1.0;
  const double raw = range / ticks;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * magnitude >= raw) return m * magnitude;
  return 10.0 * magnitude;
}

QString numberText(double v, bool integer) {
  return integer ? QString::number(std::llround(v)) : QString::number(v, 'f', std::abs(v) >= 100 ? 0 : 1);
}

struct Bounds {
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v), hi = std::max(hi, v);
  }
  bool valid() const { return lo <= hi; }
};

bool saveBytes(const QString& path, const QByteArray& bytes, QString* error) {
  QSaveFile file(path);  // atomic: a temporary file renamed over the target
  if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size() || !file.commit()) {
    if (error) *error = QObject::tr("%1: cannot write (%2)").arg(path, file.errorString());
    return false;
  }
  return true;
}

}  // namespace

QColor chartColor(int index) {
  // Muted: dark blue, orange, teal, grey-purple, brown, olive, slate.
  static const QColor palette[] = {QColor(31, 95, 170), QColor(230, 120, 20), QColor(20, 140, 130),
                                   QColor(120, 100, 160), QColor(140, 90, 60), QColor(120, 130, 30),
                                   QColor(90, 100, 110)};
  const int n = static_cast<int>(std::size(palette));
  return palette[((index % n) + n) % n];
}

ChartView::ChartView(QWidget* parent) : QChartView(parent) {
  setRenderHint(QPainter::Antialiasing);
  setMinimumSize(220, 160);
  setMouseTracking(true);
  setToolTip(tr("Right click: enlarge, export PNG or SVG, export the data as CSV"));
  setChart(new QChart());
  connect(chart(), &QChart::plotAreaChanged, this, [this] { updateTicks(); });
}

ChartView::~ChartView() {
  if (window_) window_->deleteLater();
}

void ChartView::setData(ChartData data) {
  data_ = std::move(data);
  rebuild();
  if (enlarged_) enlarged_->setData(data_);
}

void ChartView::rebuild() {
  auto* chart = new QChart();
  chart->setTitle(data_.title);
  chart->legend()->setAlignment(Qt::AlignBottom);
  chart->legend()->setVisible(!data_.series.empty());
  chart->setMargins(QMargins(4, 4, 4, 4));
  Bounds x, y;
  for (const ChartSeries& s : data_.series) {
    QXYSeries* series = nullptr;
    if (s.style == ChartSeries::Style::Points) {
      auto* scatter = new QScatterSeries(chart);
      scatter->setMarkerSize(7.0);
      scatter->setBorderColor(s.color.darker(130));
      series = scatter;
    } else {
      auto* line = new QLineSeries(chart);
      QPen pen(s.color, 2.0);
      pen.setStyle(s.pen);
      line->setPen(pen);
      line->setPointsVisible(s.style == ChartSeries::Style::LinePoints);
      series = line;
    }
    series->setName(s.name);
    series->setColor(s.color);
    for (const QPointF& p : s.points) {
      if (!std::isfinite(p.x()) || !std::isfinite(p.y())) continue;
      series->append(p);
      x.add(p.x()), y.add(p.y());
    }
    chart->addSeries(series);
    if (!s.inLegend)
      for (QLegendMarker* m : chart->legend()->markers(series)) m->setVisible(false);
  }
  auto* ax = new QValueAxis(chart);
  auto* ay = new QValueAxis(chart);
  ax->setTitleText(data_.xTitle);
  ay->setTitleText(data_.yTitle);
  ax->setTickType(QValueAxis::TicksDynamic);
  ay->setTickType(QValueAxis::TicksDynamic);
  if (data_.xRange) {
    ax->setRange(data_.xRange->first, data_.xRange->second);
  } else if (x.valid()) {
    ax->setRange(x.lo == x.hi ? x.lo - 1 : x.lo, x.lo == x.hi ? x.hi + 1 : x.hi);
  }
  if (data_.yRange) {
    ay->setRange(data_.yRange->first, data_.yRange->second);
  } else if (y.valid()) {
    const double hi = y.hi > 0 ? y.hi * 1.05 : 1.0;
    ay->setRange(std::min(0.0, y.lo), hi);
  }
  chart->addAxis(ax, Qt::AlignBottom);
  chart->addAxis(ay, Qt::AlignLeft);
  for (QAbstractSeries* s : chart->series()) {
    s->attachAxis(ax);
    s->attachAxis(ay);
  }
  QChart* old = this->chart();
  setChart(chart);
  delete old;
  connect(chart, &QChart::plotAreaChanged, this, [this] { updateTicks(); });
  applyCompactness();
  updateTicks();
}

void ChartView::updateTicks() {
  QChart* c = chart();
  if (!c) return;
  const auto horizontal = c->axes(Qt::Horizontal), vertical = c->axes(Qt::Vertical);
  if (horizontal.isEmpty() || vertical.isEmpty()) return;
  auto* ax = qobject_cast<QValueAxis*>(horizontal.first());
  auto* ay = qobject_cast<QValueAxis*>(vertical.first());
  if (!ax || !ay) return;
  // Tick spacing from the room the plot has: ~70 px per x label, ~32 px per y label.
  const QRectF area = c->plotArea().isValid() && c->plotArea().width() > 10 ? c->plotArea() : QRectF(0, 0, width() * 0.8, height() * 0.6);
  double sx = niceStep(ax->max() - ax->min(), std::max(1, static_cast<int>(area.width() / 70)));
  if (data_.integerX) sx = std::max(1.0, std::round(sx));
  const double sy = niceStep(ay->max() - ay->min(), std::max(1, static_cast<int>(area.height() / 32)));
  const QString fx = data_.integerX || sx >= 1 ? QStringLiteral("%.0f") : sx >= 0.1 ? QStringLiteral("%.1f") : QStringLiteral("%.2f");
  const QString fy = sy >= 1 ? QStringLiteral("%.0f") : sy >= 0.1 ? QStringLiteral("%.1f") : QStringLiteral("%.2f");
  const double anchorX = data_.integerX ? std::ceil(ax->min()) : std::ceil(ax->min() / sx) * sx;
  if (ax->tickInterval() != sx) ax->setTickInterval(sx);
  if (ax->tickAnchor() != anchorX) ax->setTickAnchor(anchorX);
  if (ax->labelFormat() != fx) ax->setLabelFormat(fx);
  if (ay->tickInterval() != sy) ay->setTickInterval(sy);
  if (ay->tickAnchor() != 0.0) ay->setTickAnchor(0.0);
  if (ay->labelFormat() != fy) ay->setLabelFormat(fy);
}

void ChartView::resizeEvent(QResizeEvent* event) {
  QChartView::resizeEvent(event);
  applyCompactness();
  updateTicks();
}

void ChartView::applyCompactness() {
  // A short chart gives its title and axis titles to the plot (they stay in the tooltip and
  // in the enlarged window).
  QChart* c = chart();
  if (!c) return;
  const bool compact = height() < kCompactHeight;
  const QString title = compact ? QString() : data_.title;
  if (c->title() != title) c->setTitle(title);
  for (QAbstractAxis* a : c->axes())
    if (a->isTitleVisible() == compact) a->setTitleVisible(!compact);
  setToolTip((data_.title.isEmpty() ? QString() : data_.title + QStringLiteral("\n")) +
             tr("Right click: enlarge, export PNG or SVG, export the data as CSV"));
}

std::optional<std::pair<int, int>> ChartView::pointNear(QPointF widgetPoint, double radius) const {
  const QList<QAbstractSeries*> shown = chart()->series();
  std::optional<std::pair<int, int>> best;
  double bestD = radius;
  const QPointF scene = mapToScene(widgetPoint.toPoint());
  const QPointF inChart = chart()->mapFromScene(scene);
  for (int s = 0; s < static_cast<int>(data_.series.size()) && s < shown.size(); ++s) {
    const auto& points = data_.series[static_cast<std::size_t>(s)].points;
    for (int i = 0; i < static_cast<int>(points.size()); ++i) {
      const QPointF& p = points[static_cast<std::size_t>(i)];
      if (!std::isfinite(p.x()) || !std::isfinite(p.y())) continue;
      const QPointF at = chart()->mapToPosition(p, shown[s]);
      if (const double d = std::hypot(at.x() - inChart.x(), at.y() - inChart.y()); d <= bestD) {
        bestD = d;
        best = std::make_pair(s, i);
      }
    }
  }
  return best;
}

void ChartView::mouseMoveEvent(QMouseEvent* event) {
  QChartView::mouseMoveEvent(event);
  if (const auto hit = pointNear(event->position())) {
    const ChartSeries& s = data_.series[static_cast<std::size_t>(hit->first)];
    const QPointF& p = s.points[static_cast<std::size_t>(hit->second)];
    QString text = QStringLiteral("%1\n%2: %3\n%4: %5")
                       .arg(s.name, data_.xTitle, numberText(p.x(), data_.integerX), data_.yTitle, numberText(p.y(), false));
    if (hit->second < static_cast<int>(s.labels.size()) && !s.labels[static_cast<std::size_t>(hit->second)].isEmpty())
      text += QStringLiteral("\n") + s.labels[static_cast<std::size_t>(hit->second)];
    QToolTip::showText(event->globalPosition().toPoint(), text, this);
  } else {
    QToolTip::hideText();
  }
}

void ChartView::mousePressEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton) {
    if (const auto hit = pointNear(event->position())) {
      emit pointClicked(hit->first, hit->second, data_.series[static_cast<std::size_t>(hit->first)].points[static_cast<std::size_t>(hit->second)]);
      event->accept();
      return;
    }
  }
  QChartView::mousePressEvent(event);
}

void ChartView::contextMenuEvent(QContextMenuEvent* event) {
  QMenu menu(this);
  const QString stem = data_.title.isEmpty() ? QStringLiteral("chart") : data_.title.section(' ', 0, 2).replace(' ', '-').toLower();
  if (!qobject_cast<QDialog*>(window())) menu.addAction(tr("Enlarge in its own window"), this, [this] { enlarge(); });
  auto ask = [this, stem](const QString& title, const QString& filter, const QString& suffix) {
    return QFileDialog::getSaveFileName(this, title, stem + suffix, filter);
  };
  auto report = [this](bool ok, const QString& error) {
    if (!ok) QMessageBox::warning(this, tr("Export failed"), error);
  };
  menu.addAction(tr("Export PNG..."), this, [=, this] {
    const QString f = ask(tr("Export chart as PNG"), tr("PNG images (*.png)"), QStringLiteral(".png"));
    QString error;
    if (!f.isEmpty()) report(exportPng(f, &error), error);
  });
  menu.addAction(tr("Export SVG..."), this, [=, this] {
    const QString f = ask(tr("Export chart as SVG"), tr("SVG drawings (*.svg)"), QStringLiteral(".svg"));
    QString error;
    if (!f.isEmpty()) report(exportSvg(f, &error), error);
  });
  menu.addAction(tr("Export data (CSV)..."), this, [=, this] {
    const QString f = ask(tr("Export chart data as CSV"), tr("CSV files (*.csv)"), QStringLiteral(".csv"));
    QString error;
    if (!f.isEmpty()) report(exportCsv(f, &error), error);
  });
  menu.exec(event->globalPos());
}

ChartView* ChartView::enlarge() {
  if (window_) {
    window_->raise();
    window_->activateWindow();
    return enlarged_;
  }
  window_ = new QDialog(this->window(), Qt::Window);
  window_->setAttribute(Qt::WA_DeleteOnClose);
  window_->setWindowTitle(data_.title.isEmpty() ? tr("Chart") : data_.title);
  auto* layout = new QVBoxLayout(window_);
  layout->setContentsMargins(0, 0, 0, 0);
  enlarged_ = new ChartView(window_);
  enlarged_->setData(data_);
  // Clicks in the big chart act like clicks in this one.
  connect(enlarged_, &ChartView::pointClicked, this, &ChartView::pointClicked);
  layout->addWidget(enlarged_);
  const QRect screen = this->screen() ? this->screen()->availableGeometry() : QRect(0, 0, 1280, 800);
  window_->resize(screen.width() * 3 / 4, screen.height() * 3 / 4);
  window_->show();
  return enlarged_;
}

bool ChartView::exportPng(const QString& path, QString* error, QSize size) {
  QImage image(size.isValid() ? size : this->size(), QImage::Format_ARGB32);
  image.fill(Qt::white);
  {
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    render(&painter, QRectF(image.rect()), rect());
  }
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  if (!image.save(&buffer, "PNG")) {
    if (error) *error = tr("%1: cannot encode the PNG").arg(path);
    return false;
  }
  return saveBytes(path, bytes, error);
}

bool ChartView::exportSvg(const QString& path, QString* error) {
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  QSvgGenerator svg;
  svg.setOutputDevice(&buffer);
  svg.setSize(size());
  svg.setViewBox(rect());
  svg.setTitle(data_.title);
  {
    QPainter painter(&svg);
    render(&painter, QRectF(rect()), rect());
  }
  return saveBytes(path, bytes, error);
}

QString ChartView::toCsv(const ChartData& data) {
  auto field = [](QString s) {
    if (!s.contains(',') && !s.contains('"') && !s.contains('\n')) return s;
    return QStringLiteral("\"") + s.replace('"', QStringLiteral("\"\"")) + '"';
  };
  QString csv = QStringLiteral("series,%1,%2,label\n").arg(field(data.xTitle.isEmpty() ? QStringLiteral("x") : data.xTitle),
                                                            field(data.yTitle.isEmpty() ? QStringLiteral("y") : data.yTitle));
  for (const ChartSeries& s : data.series)
    for (std::size_t i = 0; i < s.points.size(); ++i) {
      const QPointF& p = s.points[i];
      if (!std::isfinite(p.x()) || !std::isfinite(p.y())) continue;
      csv += field(s.name) + ',' + QString::number(p.x(), 'g', 10) + ',' + QString::number(p.y(), 'g', 10) + ',' +
             (i < s.labels.size() ? field(s.labels[i]) : QString()) + '\n';
    }
  return csv;
}

bool ChartView::exportCsv(const QString& path, QString* error) const {
  return saveBytes(path, toCsv(data_).toUtf8(), error);
}

}  // namespace mvreid
