#pragma once
// The History dock: every edit of the annotation session, where it was made and what it did
// ("frame-set 3, 00_12, person B: move left wrist"); undone edits greyed. Selecting an entry
// undoes or redoes up to it, and the tool goes to where that edit was made.

#include <QListWidget>

namespace mvreid {

class AnnotationSession;

class AnnotationHistoryView : public QListWidget {
  Q_OBJECT
public:
  explicit AnnotationHistoryView(AnnotationSession* session, QWidget* parent = nullptr);

private:
  void rebuild();

  AnnotationSession* session_;
  bool rebuilding_ = false;
};

}  // namespace mvreid
