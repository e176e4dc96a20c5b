#include "frameset_browser.hpp"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLineEdit>
#include <QTableWidget>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>

namespace mvreid {

FrameSetBrowser::FrameSetBrowser(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  filter_ = new QLineEdit(this);
  filter_->setPlaceholderText(tr("Filter (index, state: annotated, partly annotated, fused, matched)"));
  filter_->setClearButtonEnabled(true);
  incomplete_ = new QCheckBox(tr("Incomplete only"), this);
  incomplete_->setObjectName("incompleteOnly");
  incomplete_->setToolTip(tr("Only the frame-sets where someone is not annotated in every view yet (N goes to the next one)"));
  table_ = new QTableWidget(this);
  table_->setColumnCount(3);
  table_->setHorizontalHeaderLabels({tr("Frame-set"), tr("Time (s)"), tr("State")});
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->verticalHeader()->hide();
  table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 6);
  table_->setWordWrap(false);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::ExtendedSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  play_ = new QToolButton(this);
  play_->setObjectName(QStringLiteral("play"));
  play_->setCheckable(true);
  play_->setText(tr("Play"));
  play_->setToolTip(tr("Play / pause through the frame-sets (Space)"));
  rate_ = new QDoubleSpinBox(this);
  rate_->setObjectName(QStringLiteral("playRate"));
  rate_->setRange(0.1, 30.0);
  rate_->setSingleStep(0.5);
  rate_->setDecimals(1);
  rate_->setValue(2.0);  // the method's recordings: 2 frame-sets per second
  rate_->setSuffix(tr(" /s"));
  rate_->setToolTip(tr("Frame-sets per second while playing"));
  timer_ = new QTimer(this);
  auto* top = new QHBoxLayout();
  top->setContentsMargins(0, 0, 0, 0);
  top->addWidget(play_);
  top->addWidget(rate_);
  top->addWidget(filter_, 1);
  top->addWidget(incomplete_);
  layout->addLayout(top);
  layout->addWidget(table_);
  connect(play_, &QToolButton::toggled, this, &FrameSetBrowser::setPlaying);
  connect(rate_, &QDoubleSpinBox::valueChanged, this, [this](double r) { timer_->setInterval(static_cast<int>(1000.0 / r)); });
  timer_->setInterval(static_cast<int>(1000.0 / rate_->value()));
  connect(timer_, &QTimer::timeout, this, [this] {
    if (!step(1)) setPlaying(false);
  });
  connect(filter_, &QLineEdit::textChanged, this, &FrameSetBrowser::applyFilter);
  connect(incomplete_, &QCheckBox::toggled, this, &FrameSetBrowser::applyFilter);
  connect(table_, &QTableWidget::currentCellChanged, this, [this](int row, int, int previous, int) {
    if (row != previous && row >= 0) emit currentFrameSetChanged(table_->item(row, 0)->data(Qt::UserRole).toInt());
  });
}

void FrameSetBrowser::setDataset(const Dataset* dataset) {
  dataset_ = dataset;
  QSignalBlocker block(table_);
  table_->setRowCount(0);
  if (!dataset_) return;
  table_->setRowCount(static_cast<int>(dataset_->framesets.size()));
  for (int r = 0; r < table_->rowCount(); ++r) {
    const FrameSet& fs = dataset_->framesets[static_cast<std::size_t>(r)];
    auto* idx = new QTableWidgetItem(QString::number(fs.index));
    idx->setData(Qt::UserRole, fs.index);
    table_->setItem(r, 0, idx);
    table_->setItem(r, 1, new QTableWidgetItem(QString::number(fs.timestamp, 'f', 3)));
    table_->setItem(r, 2, new QTableWidgetItem());
  }
  setStates(states_);
}

void FrameSetBrowser::setStates(const std::map<int, FrameSetState>& states) {
  states_ = states;
  for (int r = 0; r < table_->rowCount(); ++r) {
    const int index = table_->item(r, 0)->data(Qt::UserRole).toInt();
    QStringList parts;
    if (auto it = states_.find(index); it != states_.end()) {
      const FrameSetProgress& a = it->second.annotation;
      if (a.persons > 0) {
        parts << tr("%1/%2 views, %n person(s), %3/%4 joints", nullptr, a.persons)
                     .arg(a.annotatedViews)
                     .arg(a.views)
                     .arg(a.joints)
                     .arg(a.expectedJoints);
        parts << (a.complete() ? tr("annotated") : tr("partly annotated"));
      }
      if (it->second.fused) parts << tr("fused");
      if (it->second.matched) parts << tr("matched");
    }
    table_->item(r, 2)->setText(parts.join(QStringLiteral(", ")));
  }
  applyFilter();
}

void FrameSetBrowser::applyFilter() {
  const QString f = filter_->text().trimmed();
  for (int r = 0; r < table_->rowCount(); ++r) {
    bool show = f.isEmpty() || table_->item(r, 0)->text() == f || table_->item(r, 2)->text().contains(f, Qt::CaseInsensitive);
    if (incomplete_->isChecked()) {
      const auto it = states_.find(table_->item(r, 0)->data(Qt::UserRole).toInt());
      show = show && (it == states_.end() || !it->second.annotation.complete());
    }
    table_->setRowHidden(r, !show);
  }
}

void FrameSetBrowser::setCurrentFrameSet(int index) {
  for (int r = 0; r < table_->rowCount(); ++r) {
    if (table_->item(r, 0)->data(Qt::UserRole).toInt() == index) {
      if (table_->currentRow() != r) table_->setCurrentCell(r, 0);
      table_->scrollToItem(table_->item(r, 0));
      return;
    }
  }
}

int FrameSetBrowser::currentFrameSet() const {
  const int r = table_->currentRow();
  return r >= 0 ? table_->item(r, 0)->data(Qt::UserRole).toInt() : -1;
}

std::vector<int> FrameSetBrowser::selectedFrameSets() const {
  std::set<int> rows;
  for (const auto& range : table_->selectedRanges()) {
    for (int r = range.topRow(); r <= range.bottomRow(); ++r) rows.insert(r);
  }
  std::vector<int> out;
  for (int r : rows) {
    if (!table_->isRowHidden(r)) out.push_back(table_->item(r, 0)->data(Qt::UserRole).toInt());
  }
  if (out.empty() && currentFrameSet() >= 0) out.push_back(currentFrameSet());
  return out;
}

void FrameSetBrowser::selectFrameSets(const std::vector<int>& indices) {
  table_->clearSelection();
  const std::set<int> want(indices.begin(), indices.end());
  for (int r = 0; r < table_->rowCount(); ++r) {
    if (want.count(table_->item(r, 0)->data(Qt::UserRole).toInt())) {
      table_->selectionModel()->select(table_->model()->index(r, 0),
                                       QItemSelectionModel::Select | QItemSelectionModel::Rows);
    }
  }
}

bool FrameSetBrowser::step(int delta) {
  int r = table_->currentRow();
  const int n = table_->rowCount();
  if (n == 0) return false;
  int moved = 0;
  const int dir = delta > 0 ? 1 : -1;
  int candidate = r;
  while (moved < std::abs(delta)) {
    int next = candidate + dir;
    while (next >= 0 && next < n && table_->isRowHidden(next)) next += dir;
    if (next < 0 || next >= n) break;
    candidate = next;
    ++moved;
  }
  if (candidate == r || candidate < 0) return false;
  table_->setCurrentCell(candidate, 0);
  table_->scrollToItem(table_->item(candidate, 0));
  return true;
}

void FrameSetBrowser::setPlaying(bool on) {
  if (on == timer_->isActive()) return;
  if (on) {
    // At the end, play starts again from the first visible frame-set.
    int next = table_->currentRow() + 1;
    while (next < table_->rowCount() && table_->isRowHidden(next)) ++next;
    if (table_->rowCount() == 0) on = false;
    else if (next >= table_->rowCount()) step(-table_->rowCount());
  }
  if (on) timer_->start();
  else timer_->stop();
  {
    QSignalBlocker block(play_);
    play_->setChecked(on);
    play_->setText(on ? tr("Pause") : tr("Play"));
  }
  emit playingChanged(on);
}

bool FrameSetBrowser::playing() const { return timer_->isActive(); }

void FrameSetBrowser::setRate(double framesetsPerSecond) { rate_->setValue(framesetsPerSecond); }

double FrameSetBrowser::rate() const { return rate_->value(); }

}  // namespace mvreid
