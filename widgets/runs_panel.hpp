#pragma once
// The Runs list: every fusion run open in the studio with its method, detector and options,
// frame-sets, people and state (complete, incomplete, cancelled) and its file. Selecting a row
// makes that run current (the views, the 3D scene and the fusion panel show it); the buttons
// open results files, save the current run elsewhere, compare two runs and forget a run.

#include <QWidget>

class QPushButton;
class QTableWidget;

namespace mvreid {

class FusionRuns;

class RunsPanel : public QWidget {
  Q_OBJECT
public:
  explicit RunsPanel(FusionRuns* runs, QWidget* parent = nullptr);

  QTableWidget* table() const { return table_; }

signals:
  void openRequested();
  void saveRequested();
  // Compare the selected runs (the current one and the other selected one, or the previous).
  void compareRequested(int first, int second);

private:
  void rebuild();
  void showCurrent();

  FusionRuns* runs_;
  QTableWidget* table_;
  QPushButton* save_;
  QPushButton* compare_;
  QPushButton* forget_;
};

}  // namespace mvreid
