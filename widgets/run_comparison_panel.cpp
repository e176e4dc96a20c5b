#include "run_comparison_panel.hpp"

#include <cmath>

#include <QComboBox>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QSaveFile>
#include <QTabWidget>
#include <QTableWidget>
#include <QToolButton>
#include <QVBoxLayout>

#include "widgets/adaptive_splitter.hpp"
#include "widgets/chart_view.hpp"
#include "widgets/fusion_runs.hpp"

namespace mvreid {
namespace {

QTableWidgetItem* cell(const std::optional<double>& v, int decimals = 1) {
  auto* item = new QTableWidgetItem(v && std::isfinite(*v) ? QString::number(*v, 'f', decimals) : QStringLiteral("-"));
  item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  return item;
}

QTableWidgetItem* count(const std::optional<int>& n) {
  auto* item = new QTableWidgetItem(n ? QString::number(*n) : QStringLiteral("-"));
  item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  return item;
}

QString px(double v) { return QString::number(v, 'f', 1); }

}  // namespace

RunComparisonPanel::RunComparisonPanel(FusionRuns* runs, QWidget* parent) : QWidget(parent), runs_(runs) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  auto* choose = new QHBoxLayout();
  first_ = new QComboBox(this);
  first_->setObjectName(QStringLiteral("compareFirst"));
  second_ = new QComboBox(this);
  second_->setObjectName(QStringLiteral("compareSecond"));
  for (QComboBox* c : {first_, second_}) {
    c->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    c->setMinimumContentsLength(12);
  }
  auto* swap = new QToolButton(this);
  swap->setText(QStringLiteral("\u21c4"));
  swap->setToolTip(tr("Swap A and B"));
  auto* csv = new QPushButton(tr("CSV..."), this);
  csv->setToolTip(tr("Export the table as CSV"));
  choose->addWidget(new QLabel(tr("A"), this));
  choose->addWidget(first_, 1);
  choose->addWidget(swap);
  choose->addWidget(new QLabel(tr("B"), this));
  choose->addWidget(second_, 1);
  choose->addWidget(csv);
  layout->addLayout(choose);
  summary_ = new QLabel(this);
  summary_->setObjectName(QStringLiteral("comparisonSummary"));
  summary_->setWordWrap(true);
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(summary_);

  auto* split = new AdaptiveSplitter(this, 2.0);
  table_ = new QTableWidget(this);
  table_->setObjectName(QStringLiteral("comparisonTable"));
  table_->verticalHeader()->hide();
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 6);
  table_->setMinimumHeight(60);
  connect(table_, &QTableWidget::cellClicked, this,
          [this](int row, int) { emit frameSetActivated(table_->item(row, 0)->data(Qt::UserRole).toInt()); });
  charts_ = new QTabWidget(this);
  frameSetChart_ = new ChartView(charts_);
  frameSetChart_->setObjectName(QStringLiteral("comparisonFrameSetChart"));
  pictureChart_ = new ChartView(charts_);
  pictureChart_->setObjectName(QStringLiteral("comparisonPictureChart"));
  charts_->addTab(frameSetChart_, tr("Per frame-set"));
  charts_->addTab(pictureChart_, tr("Per picture (Figs. 4.3/4.4)"));
  connect(frameSetChart_, &ChartView::pointClicked, this,
          [this](int, int, QPointF p) { emit frameSetActivated(static_cast<int>(std::lround(p.x()))); });
  connect(pictureChart_, &ChartView::pointClicked, this, [this](int, int index, QPointF) {
    if (comparison_ && comparison_->report && index >= 0 && index < static_cast<int>(comparison_->report->pictures.size()))
      emit frameSetActivated(comparison_->report->pictures[static_cast<std::size_t>(index)].frameset);
  });
  split->addWidget(table_);
  split->addWidget(charts_);
  split->setWeights({2, 3});
  layout->addWidget(split, 1);

  auto changed = [this] { compare(first_->currentIndex(), second_->currentIndex()); };
  connect(first_, &QComboBox::activated, this, changed);
  connect(second_, &QComboBox::activated, this, changed);
  connect(swap, &QToolButton::clicked, this, [this] { compare(second_->currentIndex(), first_->currentIndex()); });
  connect(csv, &QPushButton::clicked, this, [this] {
    const QString f = QFileDialog::getSaveFileName(this, tr("Export the comparison as CSV"), QStringLiteral("comparison.csv"),
                                                   tr("CSV files (*.csv)"));
    QString error;
    if (!f.isEmpty() && !exportCsv(f, &error)) QMessageBox::warning(this, tr("Export failed"), error);
  });
  connect(runs_, &FusionRuns::listChanged, this, [this] {
    fillChoices();
    // The same pair while both are listed, else the two newest runs.
    const int a = runs_->indexOf(pathFirst_), b = runs_->indexOf(pathSecond_);
    if (a >= 0 && b >= 0 && a != b) compare(a, b);
    else if (runs_->count() >= 2) compare(runs_->count() - 2, runs_->count() - 1);
    else compare(-1, -1);
  });
  fillChoices();
  compare(-1, -1);
}

void RunComparisonPanel::fillChoices() {
  for (QComboBox* c : {first_, second_}) {
    QSignalBlocker block(c);
    c->clear();
    for (int i = 0; i < runs_->count(); ++i) c->addItem(runs_->at(i).description, i);
  }
}

void RunComparisonPanel::setAnnotations(const Annotations* truth) {
  truth_ = truth;
  refresh();
}

void RunComparisonPanel::refresh() { compare(first_->currentIndex(), second_->currentIndex()); }

void RunComparisonPanel::compare(int first, int second) {
  const bool valid = first >= 0 && second >= 0 && first < runs_->count() && second < runs_->count();
  {
    QSignalBlocker a(first_), b(second_);
    first_->setCurrentIndex(valid ? first : -1);
    second_->setCurrentIndex(valid ? second : -1);
  }
  table_->setRowCount(0);
  comparison_.reset();
  if (!valid) {
    summary_->setText(runs_->count() < 2 ? tr("Two runs are needed: run fusion twice (e.g. best detections and MRE) or open "
                                               "results files, then choose A and B.")
                                         : tr("Choose the runs A and B."));
    frameSetChart_->setData({});
    pictureChart_->setData({});
    return;
  }
  const FusionRunEntry& ea = runs_->at(first);
  const FusionRunEntry& eb = runs_->at(second);
  pathFirst_ = ea.path;
  pathSecond_ = eb.path;
  comparison_ = compareFusionResults(ea.results, eb.results, truth_);
  const FusionComparison& c = *comparison_;
  const QString na = QString::fromStdString(c.names[0]), nb = QString::fromStdString(c.names[1]);
  const bool truth = c.report.has_value();

  QStringList lines;
  lines << tr("A: %1<br>B: %2").arg(ea.description.toHtmlEscaped(), eb.description.toHtmlEscaped());
  int paired = 0, peopleA = 0;
  double distance = 0;
  for (const auto& f : c.framesets) {
    if (f.run[0]) peopleA += f.run[0]->people;
    if (f.pairDistanceMetres) distance += *f.pairDistanceMetres * f.paired, paired += f.paired;
  }
  lines << tr("Mean reprojection error A %1 px, B %2 px; %3 of A's %4 people found by B too, %5 m apart on average")
               .arg(px(c.summaries[0].reprojectionErrorPx), px(c.summaries[1].reprojectionErrorPx))
               .arg(paired)
               .arg(peopleA)
               .arg(paired ? QString::number(distance / paired, 'f', 3) : QStringLiteral("-"));
  if (truth) {
    const SeriesSummary* sa = c.report->find(c.names[0]);
    const SeriesSummary* sb = c.report->find(c.names[1]);
    if (sa && sb)
      lines << tr("Mean pose error against the annotations: A %1 px, B %2 px (B - A %3 px)")
                   .arg(px(sa->meanTotalErrorPx), px(sb->meanTotalErrorPx), px(sb->meanTotalErrorPx - sa->meanTotalErrorPx));
  } else {
    lines << tr("No annotations match these people: pose errors need ground truth.");
  }
  summary_->setText(lines.join(QStringLiteral("<br>")));

  QStringList headers{tr("Frame-set"), tr("People A"), tr("People B"), tr("Both"), tr("Apart (m)"), tr("Reproj. A (px)"),
                      tr("Reproj. B (px)")};
  if (truth) headers << tr("Single camera (px)") << tr("Pose A (px)") << tr("Pose B (px)") << tr("B - A (px)");
  table_->setColumnCount(static_cast<int>(headers.size()));
  table_->setHorizontalHeaderLabels(headers);
  table_->setRowCount(static_cast<int>(c.framesets.size()));
  for (int r = 0; r < static_cast<int>(c.framesets.size()); ++r) {
    const FrameSetComparison& f = c.framesets[static_cast<std::size_t>(r)];
    auto* idx = count(f.frameset);
    idx->setData(Qt::UserRole, f.frameset);
    table_->setItem(r, 0, idx);
    for (int k = 0; k < 2; ++k) {
      table_->setItem(r, 1 + k, count(f.run[k] ? std::optional<int>(f.run[k]->people) : std::nullopt));
      table_->setItem(r, 5 + k, cell(f.run[k] && f.run[k]->people ? std::optional<double>(f.run[k]->reprojectionErrorPx) : std::nullopt));
    }
    table_->setItem(r, 3, count(f.paired));
    table_->setItem(r, 4, cell(f.pairDistanceMetres, 3));
    if (truth) {
      table_->setItem(r, 7, cell(f.singleCameraPx));
      table_->setItem(r, 8, cell(f.poseErrorPx[0]));
      table_->setItem(r, 9, cell(f.poseErrorPx[1]));
      QTableWidgetItem* change = cell(f.poseErrorChangePx());
      // Which run is closer, in the chart's colours (not the identity colours).
      if (const auto d = f.poseErrorChangePx(); d && std::abs(*d) > 1e-9) change->setForeground(chartColor(*d < 0 ? 1 : 0));
      table_->setItem(r, 10, change);
    }
  }

  // Over the frame-sets: pose errors with ground truth, reprojection errors without.
  ChartData perFrameSet;
  perFrameSet.xTitle = tr("Frame-set");
  perFrameSet.integerX = true;
  auto line = [](const QString& name, QColor color, Qt::PenStyle pen = Qt::SolidLine) {
    ChartSeries s;
    s.name = name;
    s.color = color;
    s.pen = pen;
    s.style = ChartSeries::Style::LinePoints;
    return s;
  };
  if (truth) {
    perFrameSet.title = tr("Mean pose error per frame-set (eq. 4.1)");
    perFrameSet.yTitle = tr("Error (px)");
    ChartSeries single = line(tr("Single camera"), chartColor(2), Qt::DashLine), a = line(tr("A: %1").arg(na), chartColor(0)),
                b = line(tr("B: %1").arg(nb), chartColor(1));
    for (const auto& f : c.framesets) {
      if (f.singleCameraPx) single.points.emplace_back(f.frameset, *f.singleCameraPx);
      if (f.poseErrorPx[0]) a.points.emplace_back(f.frameset, *f.poseErrorPx[0]);
      if (f.poseErrorPx[1]) b.points.emplace_back(f.frameset, *f.poseErrorPx[1]);
    }
    perFrameSet.series = {single, a, b};
  } else {
    perFrameSet.title = tr("Mean reprojection error per frame-set");
    perFrameSet.yTitle = tr("Error (px)");
    ChartSeries a = line(tr("A: %1").arg(na), chartColor(0)), b = line(tr("B: %1").arg(nb), chartColor(1));
    for (const auto& f : c.framesets) {
      if (f.run[0] && f.run[0]->people) a.points.emplace_back(f.frameset, f.run[0]->reprojectionErrorPx);
      if (f.run[1] && f.run[1]->people) b.points.emplace_back(f.frameset, f.run[1]->reprojectionErrorPx);
    }
    perFrameSet.series = {a, b};
  }
  frameSetChart_->setData(std::move(perFrameSet));

  // Figs. 4.3/4.4: the pictures camera by camera, the single camera, both runs and MRE's own
  // reprojection error.
  ChartData pictures;
  if (truth) {
    pictures.title = tr("Pose error per picture (Figs. 4.3/4.4)");
    pictures.xTitle = tr("Picture");
    pictures.yTitle = tr("Error (px)");
    pictures.integerX = true;
    const PoseEvaluationReport& rep = *c.report;
    auto series = [&](const QString& name, QColor color, const std::vector<double>* values, Qt::PenStyle pen = Qt::SolidLine) {
      ChartSeries s = line(name, color, pen);
      s.style = ChartSeries::Style::Line;
      for (std::size_t i = 0; values && i < values->size(); ++i) {
        // Every picture keeps its index, so a click maps back to it.
        s.points.emplace_back(static_cast<double>(i + 1), (*values)[i]);
        s.labels.push_back(i < rep.pictures.size() ? QString::fromStdString(rep.pictures[i].label()) : QString());
      }
      return s;
    };
    pictures.series.push_back(series(tr("Single camera"), chartColor(2), perPictureSeries(rep, kSingleCameraSeries), Qt::DashLine));
    pictures.series.push_back(series(tr("A: %1").arg(na), chartColor(0), perPictureSeries(rep, c.names[0])));
    pictures.series.push_back(series(tr("B: %1").arg(nb), chartColor(1), perPictureSeries(rep, c.names[1])));
    if (!rep.reprojectionErrorPx.empty())
      pictures.series.push_back(series(tr("MRE reprojection error"), chartColor(3), &rep.reprojectionErrorPx, Qt::DotLine));
  }
  pictureChart_->setData(std::move(pictures));
  charts_->setTabEnabled(1, truth);
}

bool RunComparisonPanel::exportCsv(const QString& path, QString* error) const {
  if (!comparison_) {
    if (error) *error = tr("Nothing to export: choose two runs");
    return false;
  }
  QSaveFile file(path);
  const QByteArray bytes = QByteArray::fromStdString(fusionComparisonCsv(*comparison_));
  if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size() || !file.commit()) {
    if (error) *error = tr("%1: cannot write (%2)").arg(path, file.errorString());
    return false;
  }
  return true;
}

}  // namespace mvreid
