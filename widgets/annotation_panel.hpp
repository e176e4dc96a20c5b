#pragma once
// The Annotation dock: the people of the dataset (add, name, describe, merge, remove, new from
// a picked detection), the identity to give a skeleton, the tool's options, the frame-set's
// progress and the joint list with each joint's state per view. A thin view of the session's
// annotation tool: every button is one call into it.

#include <QWidget>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;
class QTableWidget;

namespace mvreid {

class AnnotationSession;
struct ToolResult;

class AnnotationPanel : public QWidget {
  Q_OBJECT
public:
  explicit AnnotationPanel(AnnotationSession* session, QWidget* parent = nullptr);

  // The identity chosen for I / Assign identity, and whether it applies to every view.
  std::string chosenIdentity() const;
  bool everyView() const;
  // Gives the chosen identity to the picked detection or the current annotation (I).
  ToolResult assignChosenIdentity();
  // Adds a person (from the picked detection when there is one) and makes it current (P).
  ToolResult addPerson();

  QTableWidget* jointTable() const { return joints_; }
  QListWidget* personList() const { return persons_; }

signals:
  // A line for the status bar.
  void message(const QString& text);

private:
  void rebuildPersons();
  void refreshState();
  void report(const ToolResult& result, const QString& done);
  void mergeCurrent();
  void removeCurrent();

  AnnotationSession* session_;
  QListWidget* persons_;
  QLineEdit* name_;
  QLineEdit* description_;
  QPushButton* fromPick_;
  QComboBox* assign_;
  QCheckBox* assignEveryView_;
  QCheckBox* sequence_;
  QCheckBox* carry_;
  QDoubleSpinBox* warning_;
  QLabel* progress_;
  QTableWidget* joints_;
  bool rebuilding_ = false;
};

}  // namespace mvreid
