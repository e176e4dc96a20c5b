#include "fusion_runs.hpp"

#include <QFileInfo>

#include "evaluation/fusion_evaluation.hpp"
#include "fusion/fusion_result_io.hpp"
#include "pipeline/fusion_run_files.hpp"

namespace mvreid {
namespace {

std::shared_ptr<FusionRunEntry> makeEntry(const QString& path, FusionResults results, bool cancelled) {
  auto e = std::make_shared<FusionRunEntry>();
  e->path = path;
  e->summary = summarizeFusionResults(results);
  e->description = QString::fromStdString(describeFusionRun(results));
  e->results = std::move(results);
  e->cancelled = cancelled;
  return e;
}

}  // namespace

FusionRuns::FusionRuns(QObject* parent) : QObject(parent) {}

QString FusionRuns::canonical(const QString& path) {
  const QFileInfo info(path);
  return info.exists() ? info.canonicalFilePath() : info.absoluteFilePath();
}

void FusionRuns::setDataset(const Dataset* dataset, QStringList* skipped) {
  dataset_ = dataset;
  runs_.clear();
  current_ = -1;
  if (dataset_) {
    for (const auto& file : listFusionRunFiles(defaultFusionRunsFolder(dataset_->folder))) {
      try {
        FusionResults r = loadFusionResults(file);
        checkFusionResultsMatchDataset(r, *dataset_, file.string());
        runs_.push_back(makeEntry(canonical(QString::fromStdString(file.string())), std::move(r), false));
      } catch (const std::exception& e) {
        if (skipped) skipped->append(QString::fromStdString(e.what()));
      }
    }
    for (int i = count() - 1; i >= 0 && current_ < 0; --i)
      if (at(i).results.complete) current_ = i;
  }
  emit listChanged();
  emit currentChanged(current_);
}

int FusionRuns::indexOf(const QString& path) const {
  const QString c = canonical(path);
  for (int i = 0; i < count(); ++i)
    if (at(i).path == c) return i;
  return -1;
}

bool FusionRuns::open(const QString& path, QString* error) {
  auto fail = [error](const QString& message) {
    if (error) *error = message;
    return false;
  };
  if (!dataset_) return fail(tr("Open a dataset before its results"));
  try {
    FusionResults r = loadFusionResults(path.toStdString());
    checkFusionResultsMatchDataset(r, *dataset_, path.toStdString());
    const QString c = canonical(path);
    const int existing = indexOf(c);
    if (existing >= 0) {
      runs_[static_cast<std::size_t>(existing)] = makeEntry(c, std::move(r), false);  // re-read: the file may have changed
      emit listChanged();
      show(existing);
      return true;
    }
    runs_.push_back(makeEntry(c, std::move(r), false));
    emit listChanged();
    setCurrent(count() - 1);
    return true;
  } catch (const std::exception& e) {
    return fail(QString::fromStdString(e.what()));
  }
}

int FusionRuns::add(const QString& path, FusionResults results, bool cancelled, bool makeCurrent) {
  const QString c = canonical(path);
  int index = indexOf(c);
  if (index >= 0) {
    runs_[static_cast<std::size_t>(index)] = makeEntry(c, std::move(results), cancelled);
  } else {
    runs_.push_back(makeEntry(c, std::move(results), cancelled));
    index = count() - 1;
  }
  emit listChanged();
  if (makeCurrent) show(index);
  return index;
}

bool FusionRuns::saveAs(int index, const QString& path, QString* error) {
  if (index < 0 || index >= count()) {
    if (error) *error = tr("No run to save");
    return false;
  }
  try {
    saveFusionResults(at(index).results, path.toStdString());
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
  runs_[static_cast<std::size_t>(index)]->path = canonical(path);
  emit listChanged();
  return true;
}

void FusionRuns::remove(int index) {
  if (index < 0 || index >= count()) return;
  runs_.erase(runs_.begin() + index);
  const int was = current_;
  if (current_ == index) current_ = -1;
  else if (current_ > index) --current_;
  emit listChanged();
  if (was == index) emit currentChanged(current_);
}

void FusionRuns::show(int index) {
  if (index == current_) emit currentChanged(current_);  // its content changed
  else setCurrent(index);
}

void FusionRuns::setCurrent(int index) {
  if (index < -1 || index >= count() || index == current_) return;
  current_ = index;
  emit currentChanged(current_);
}

std::optional<PoseEvaluationReport> FusionRuns::evaluate(const FusionResults& results, const Annotations& truth) {
  const FusionEvaluation ev = evaluateFusionResults(truth, {results});
  if (ev.evaluation.empty()) return std::nullopt;
  return ev.evaluation.report();
}

}  // namespace mvreid
