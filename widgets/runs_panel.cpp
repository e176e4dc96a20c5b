#include "runs_panel.hpp"

#include <set>

#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include "widgets/fusion_runs.hpp"

namespace mvreid {

RunsPanel::RunsPanel(FusionRuns* runs, QWidget* parent) : QWidget(parent), runs_(runs) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  auto* buttons = new QHBoxLayout();
  auto* open = new QPushButton(tr("Open..."), this);
  open->setToolTip(tr("Open a results file of mvreid fuse or of an earlier session (Ctrl+Shift+O)"));
  save_ = new QPushButton(tr("Save as..."), this);
  save_->setToolTip(tr("Save the current run to another file"));
  compare_ = new QPushButton(tr("Compare"), this);
  compare_->setToolTip(tr("Compare the two selected runs (or the current one with the one before) frame-set by frame-set"));
  forget_ = new QPushButton(tr("Forget"), this);
  forget_->setToolTip(tr("Remove the selected run from the list (its file stays)"));
  for (QPushButton* b : {open, save_, compare_, forget_}) buttons->addWidget(b);
  buttons->addStretch(1);
  layout->addLayout(buttons);

  table_ = new QTableWidget(this);
  table_->setObjectName(QStringLiteral("runsTable"));
  table_->setColumnCount(5);
  table_->setHorizontalHeaderLabels({tr("Run"), tr("Frame-sets"), tr("People"), tr("State"), tr("File")});
  table_->verticalHeader()->hide();
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::ExtendedSelection);
  table_->setWordWrap(false);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 6);
  table_->setMinimumHeight(60);
  layout->addWidget(table_, 1);

  connect(open, &QPushButton::clicked, this, &RunsPanel::openRequested);
  connect(save_, &QPushButton::clicked, this, &RunsPanel::saveRequested);
  connect(compare_, &QPushButton::clicked, this, [this] {
    std::set<int> rows;
    for (const auto& r : table_->selectedRanges())
      for (int i = r.topRow(); i <= r.bottomRow(); ++i) rows.insert(i);
    const int current = runs_->current();
    int other = -1;
    for (int r : rows)
      if (r != current) other = r;
    if (other < 0) other = current > 0 ? current - 1 : (runs_->count() > 1 ? 1 : -1);
    if (current >= 0 && other >= 0) emit compareRequested(other, current);
  });
  connect(forget_, &QPushButton::clicked, this, [this] {
    if (table_->currentRow() >= 0) runs_->remove(table_->currentRow());
  });
  connect(table_, &QTableWidget::currentCellChanged, this, [this](int row, int, int, int) {
    if (row >= 0) runs_->setCurrent(row);
  });
  connect(runs_, &FusionRuns::listChanged, this, &RunsPanel::rebuild);
  connect(runs_, &FusionRuns::currentChanged, this, &RunsPanel::showCurrent);
  rebuild();
}

void RunsPanel::rebuild() {
  QSignalBlocker block(table_);
  table_->setRowCount(runs_->count());
  for (int i = 0; i < runs_->count(); ++i) {
    const FusionRunEntry& e = runs_->at(i);
    auto* name = new QTableWidgetItem(e.description);
    name->setToolTip(e.description);
    table_->setItem(i, 0, name);
    auto* fs = new QTableWidgetItem(QString::number(e.summary.framesets));
    fs->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    table_->setItem(i, 1, fs);
    auto* people = new QTableWidgetItem(QString::number(e.summary.people));
    people->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    table_->setItem(i, 2, people);
    table_->setItem(i, 3, new QTableWidgetItem(e.cancelled ? tr("cancelled") : e.results.complete ? tr("complete") : tr("incomplete")));
    auto* file = new QTableWidgetItem(QFileInfo(e.path).fileName());
    file->setToolTip(e.path);
    table_->setItem(i, 4, file);
  }
  const bool any = runs_->count() > 0;
  save_->setEnabled(any);
  compare_->setEnabled(runs_->count() > 1);
  forget_->setEnabled(any);
  showCurrent();
}

void RunsPanel::showCurrent() {
  QSignalBlocker block(table_);
  const int c = runs_->current();
  if (c >= 0 && c < table_->rowCount()) {
    if (table_->currentRow() != c) table_->setCurrentCell(c, 0);
  } else {
    table_->clearSelection();
    table_->setCurrentCell(-1, -1);
  }
  // The current run in bold.
  for (int r = 0; r < table_->rowCount(); ++r)
    for (int col = 0; col < table_->columnCount(); ++col)
      if (QTableWidgetItem* item = table_->item(r, col)) {
        QFont f = item->font();
        f.setBold(r == c);
        item->setFont(f);
      }
}

}  // namespace mvreid
