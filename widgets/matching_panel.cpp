#include "matching_panel.hpp"

#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QLineSeries>
#include <QListWidget>
#include <QPushButton>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QtConcurrent>

#include "reid/dataset_observations.hpp"

namespace mvreid {

MatchingRunOutput runMatching(const Dataset& dataset, const Annotations& annotations, const FusionResults* fusion,
                              const MatchingRunRequest& request) {
  MatchingRunOutput out;
  try {
    const ViewSkeletons skeletons = request.useFusion && fusion ? skeletonsFromFusionResults(*fusion, &annotations)
                                                                : skeletonsFromAnnotations(annotations);
    const auto observations = observationsFromSkeletons(dataset, skeletons);
    const GallerySelection gallery = parseGallerySelection(request.gallery);
    MatchingOptions matching;
    matching.strategy = request.strategy;
    for (int j = 0; j < kJointCount; ++j) {
      matching.theta[static_cast<std::size_t>(j)] = request.groupTheta[static_cast<std::size_t>(jointGroup(j))];
    }
    for (DescriptorKind kind : request.descriptors) {
      DescriptorOptions descriptor;
      descriptor.kind = kind;
      matching.distance = request.distance && distanceApplies(kind, *request.distance) ? *request.distance : defaultDistance(kind);
      const auto signatures = extractSignatures(observations, descriptor);
      MatchingMethodResult m;
      m.name = QStringLiteral("%1 / %2 / %3")
                   .arg(QString::fromUtf8(descriptorName(kind).data()), QString::fromUtf8(distanceName(matching.distance).data()),
                        QString::fromUtf8(strategyName(matching.strategy).data()));
      m.evaluation = evaluateReid(observations, signatures, gallery, matching);
      out.methods.push_back(std::move(m));
    }
  } catch (const std::exception& e) {
    out.error = QString::fromStdString(e.what());
  }
  return out;
}

MatchingPanel::MatchingPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  auto* top = new QHBoxLayout();
  auto* form = new QFormLayout();
  descriptors_ = new QListWidget(this);
  for (DescriptorKind k : allDescriptors()) {
    auto* item = new QListWidgetItem(QString::fromUtf8(descriptorName(k).data()), descriptors_);
    item->setData(Qt::UserRole, static_cast<int>(k));
    item->setCheckState(k == DescriptorKind::HistHsv || k == DescriptorKind::HistRgb ? Qt::Checked : Qt::Unchecked);
  }
  descriptors_->setMaximumHeight(120);
  distance_ = new QComboBox(this);
  distance_->addItem(tr("Descriptor default"), -1);
  for (DistanceKind d : allDistances()) distance_->addItem(QString::fromUtf8(distanceName(d).data()), static_cast<int>(d));
  strategy_ = new QComboBox(this);
  strategy_->addItem(tr("Skeleton parts matching (SPM)"), static_cast<int>(MatchingStrategy::Spm));
  strategy_->addItem(tr("Full skeleton matching (FSM)"), static_cast<int>(MatchingStrategy::Fsm));
  strategy_->addItem(tr("FSM, same camera"), static_cast<int>(MatchingStrategy::FsmSameCamera));
  source_ = new QComboBox(this);
  source_->addItem(tr("Annotated skeletons"));
  source_->addItem(tr("Fused skeletons (last fusion run)"));
  gallery_ = new QLineEdit(QStringLiteral("0"), this);
  gallery_->setToolTip(tr("Gallery frame-sets, e.g. 0 or 0-2,5, or per person p1=0;p2=3"));
  form->addRow(tr("Descriptors"), descriptors_);
  form->addRow(tr("Distance"), distance_);
  form->addRow(tr("Strategy"), strategy_);
  form->addRow(tr("Skeletons"), source_);
  form->addRow(tr("Gallery"), gallery_);
  top->addLayout(form, 1);

  auto* thetaBox = new QVBoxLayout();
  theta_ = new QTableWidget(kJointGroupCount, 1, this);
  theta_->setHorizontalHeaderLabels({tr("Theta")});
  const QStringList groups{tr("Head"), tr("Upper torso"), tr("Arms"), tr("Hands"), tr("Lower torso"), tr("Legs"), tr("Feet")};
  theta_->setVerticalHeaderLabels(groups);
  for (int g = 0; g < kJointGroupCount; ++g) {
    theta_->setItem(g, 0, new QTableWidgetItem(QString::number(defaultGroupTheta()[static_cast<std::size_t>(g)], 'f', 2)));
  }
  theta_->horizontalHeader()->setStretchLastSection(true);
  thetaFromRates_ = new QPushButton(tr("From detection rates"), this);
  thetaFromRates_->setEnabled(false);
  connect(thetaFromRates_, &QPushButton::clicked, this, [this] {
    if (!rates_) return;
    for (int g = 0; g < kJointGroupCount; ++g) theta_->item(g, 0)->setText(QString::number((*rates_)[static_cast<std::size_t>(g)], 'f', 2));
  });
  thetaBox->addWidget(theta_);
  thetaBox->addWidget(thetaFromRates_);
  top->addLayout(thetaBox);
  layout->addLayout(top);

  auto* buttons = new QHBoxLayout();
  run_ = new QPushButton(tr("Run matching"), this);
  status_ = new QLabel(this);
  buttons->addWidget(run_);
  buttons->addWidget(status_, 1);
  layout->addLayout(buttons);

  auto* split = new QSplitter(Qt::Horizontal, this);
  chart_ = new QChartView(this);
  chart_->setObjectName("cmcChart");
  chart_->setRenderHint(QPainter::Antialiasing);
  chart_->setMinimumHeight(140);
  summary_ = new QTableWidget(this);
  summary_->setColumnCount(5);
  summary_->setHorizontalHeaderLabels({tr("Method"), tr("Rank-1 (%)"), tr("nAUC (%)"), tr("mAP (%)"), tr("Queries")});
  summary_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  summary_->verticalHeader()->hide();
  summary_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  auto* rankBox = new QWidget(this);
  auto* rl = new QVBoxLayout(rankBox);
  rl->setContentsMargins(0, 0, 0, 0);
  rankingMethod_ = new QComboBox(rankBox);
  rankings_ = new QTableWidget(rankBox);
  rankings_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  rankings_->verticalHeader()->hide();
  rl->addWidget(rankingMethod_);
  rl->addWidget(rankings_);
  connect(rankingMethod_, &QComboBox::currentIndexChanged, this, &MatchingPanel::showRankings);
  connect(rankings_, &QTableWidget::cellClicked, this, [this](int row, int) {
    emit frameSetActivated(rankings_->item(row, 0)->data(Qt::UserRole).toInt());
  });
  split->addWidget(chart_);
  split->addWidget(summary_);
  split->addWidget(rankBox);
  layout->addWidget(split, 1);

  connect(run_, &QPushButton::clicked, this, &MatchingPanel::start);
  connect(&watcher_, &QFutureWatcher<MatchingRunOutput>::finished, this, [this] {
    output_ = watcher_.result();
    showOutput();
    emit finished();
  });
}

MatchingPanel::~MatchingPanel() { watcher_.waitForFinished(); }

void MatchingPanel::setDataset(const Dataset* dataset, const Annotations* annotations) {
  watcher_.waitForFinished();
  dataset_ = dataset;
  annotations_ = annotations;
  fusion_ = nullptr;
  output_.reset();
  summary_->setRowCount(0);
  rankings_->setRowCount(0);
  rankingMethod_->clear();
  QChart* old = chart_->chart();
  chart_->setChart(new QChart());
  delete old;
}

void MatchingPanel::setFusion(const FusionResults* results, std::optional<std::array<double, kJointGroupCount>> rates) {
  fusion_ = results;
  rates_ = rates;
  thetaFromRates_->setEnabled(rates_.has_value());
}

void MatchingPanel::setDescriptors(const std::vector<DescriptorKind>& kinds) {
  for (int i = 0; i < descriptors_->count(); ++i) {
    const auto k = static_cast<DescriptorKind>(descriptors_->item(i)->data(Qt::UserRole).toInt());
    descriptors_->item(i)->setCheckState(std::find(kinds.begin(), kinds.end(), k) != kinds.end() ? Qt::Checked : Qt::Unchecked);
  }
}

MatchingRunRequest MatchingPanel::request() const {
  MatchingRunRequest r;
  for (int i = 0; i < descriptors_->count(); ++i) {
    if (descriptors_->item(i)->checkState() == Qt::Checked)
      r.descriptors.push_back(static_cast<DescriptorKind>(descriptors_->item(i)->data(Qt::UserRole).toInt()));
  }
  const int d = distance_->currentData().toInt();
  if (d >= 0) r.distance = static_cast<DistanceKind>(d);
  r.strategy = static_cast<MatchingStrategy>(strategy_->currentData().toInt());
  for (int g = 0; g < kJointGroupCount; ++g) {
    bool ok = false;
    const double v = theta_->item(g, 0)->text().toDouble(&ok);
    if (ok) r.groupTheta[static_cast<std::size_t>(g)] = v;
  }
  r.gallery = gallery_->text().toStdString();
  r.useFusion = source_->currentIndex() == 1;
  return r;
}

void MatchingPanel::start() {
  if (!dataset_ || !annotations_ || running()) return;
  const MatchingRunRequest r = request();
  if (r.descriptors.empty()) {
    status_->setText(tr("Choose at least one descriptor."));
    return;
  }
  run_->setEnabled(false);
  status_->setText(tr("Matching..."));
  auto dataset = std::make_shared<Dataset>(*dataset_);
  auto annotations = std::make_shared<Annotations>(*annotations_);
  auto fusion = fusion_ ? std::make_shared<FusionResults>(*fusion_) : nullptr;
  watcher_.setFuture(QtConcurrent::run([dataset, annotations, fusion, r] {
    return runMatching(*dataset, *annotations, fusion.get(), r);
  }));
}

void MatchingPanel::waitForRun() {
  watcher_.waitForFinished();
  QCoreApplication::processEvents();
}

void MatchingPanel::showOutput() {
  run_->setEnabled(true);
  if (!output_) return;
  if (!output_->error.isEmpty()) {
    status_->setText(tr("Failed: %1").arg(output_->error));
    return;
  }
  status_->setText(tr("%n method(s) evaluated", nullptr, static_cast<int>(output_->methods.size())));
  auto* chart = new QChart();
  chart->setTitle(tr("Cumulative matching characteristic"));
  summary_->setRowCount(static_cast<int>(output_->methods.size()));
  QSignalBlocker block(rankingMethod_);
  rankingMethod_->clear();
  int row = 0;
  for (const auto& m : output_->methods) {
    auto* line = new QLineSeries(chart);
    line->setName(m.name);
    const auto& rate = m.evaluation.metrics.cmc.rate;
    for (std::size_t r = 0; r < rate.size(); ++r) line->append(static_cast<double>(r + 1), 100.0 * rate[r]);
    chart->addSeries(line);
    const auto& mt = m.evaluation.metrics;
    summary_->setItem(row, 0, new QTableWidgetItem(m.name));
    summary_->setItem(row, 1, new QTableWidgetItem(QString::number(100.0 * mt.rank1, 'f', 1)));
    summary_->setItem(row, 2, new QTableWidgetItem(QString::number(100.0 * mt.nAuc, 'f', 1)));
    summary_->setItem(row, 3, new QTableWidgetItem(QString::number(100.0 * mt.mAP, 'f', 1)));
    summary_->setItem(row, 4, new QTableWidgetItem(QString::number(mt.queries)));
    rankingMethod_->addItem(m.name);
    ++row;
  }
  chart->createDefaultAxes();
  if (!chart->axes(Qt::Horizontal).isEmpty()) chart->axes(Qt::Horizontal).first()->setTitleText(tr("Rank"));
  if (!chart->axes(Qt::Vertical).isEmpty()) {
    chart->axes(Qt::Vertical).first()->setTitleText(tr("Recognition rate (%)"));
    chart->axes(Qt::Vertical).first()->setRange(0, 100);
  }
  QChart* old = chart_->chart();
  chart_->setChart(chart);
  delete old;
  showRankings(0);
}

void MatchingPanel::showRankings(int method) {
  rankings_->setRowCount(0);
  if (!output_ || method < 0 || method >= static_cast<int>(output_->methods.size())) return;
  const auto& ev = output_->methods[static_cast<std::size_t>(method)].evaluation;
  const int topK = 5;
  rankings_->setColumnCount(3 + topK);
  QStringList headers{tr("Frame-set"), tr("Person"), tr("Rank")};
  for (int k = 1; k <= topK; ++k) headers << tr("#%1").arg(k);
  rankings_->setHorizontalHeaderLabels(headers);
  rankings_->setRowCount(static_cast<int>(ev.queries.size()));
  for (int r = 0; r < static_cast<int>(ev.queries.size()); ++r) {
    const auto& q = ev.queries[static_cast<std::size_t>(r)];
    auto* fs = new QTableWidgetItem(QString::number(q.frameset));
    fs->setData(Qt::UserRole, q.frameset);
    rankings_->setItem(r, 0, fs);
    rankings_->setItem(r, 1, new QTableWidgetItem(QString::fromStdString(q.person)));
    rankings_->setItem(r, 2, new QTableWidgetItem(q.rank > 0 ? QString::number(q.rank) : tr("absent")));
    for (int k = 0; k < topK && k < static_cast<int>(q.top.size()); ++k) {
      QString text = QString::fromStdString(q.top[static_cast<std::size_t>(k)]);
      if (k < static_cast<int>(q.distances.size())) text += QStringLiteral(" (%1)").arg(q.distances[static_cast<std::size_t>(k)], 0, 'f', 3);
      auto* item = new QTableWidgetItem(text);
      // Green for the right identity, red for a wrong one.
      item->setBackground(q.top[static_cast<std::size_t>(k)] == q.person ? QColor(60, 170, 80) : QColor(190, 60, 60));
      item->setForeground(Qt::white);
      rankings_->setItem(r, 3 + k, item);
    }
  }
}

}  // namespace mvreid
