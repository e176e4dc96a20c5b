#include "annotation_history_view.hpp"

#include "widgets/annotation_session.hpp"

namespace mvreid {

AnnotationHistoryView::AnnotationHistoryView(AnnotationSession* session, QWidget* parent)
    : QListWidget(parent), session_(session) {
  setToolTip(tr("Select an entry to undo or redo up to it"));
  connect(session_, &AnnotationSession::stateChanged, this, &AnnotationHistoryView::rebuild);
  connect(this, &QListWidget::currentRowChanged, this, [this](int row) {
    if (!rebuilding_ && row >= 0) session_->jumpTo(static_cast<std::size_t>(row));
  });
  rebuild();
}

void AnnotationHistoryView::rebuild() {
  rebuilding_ = true;
  const AnnotationHistory& h = session_->tool().history();
  // Entry 0 is the state as opened; entry k the state after k edits.
  const int rows = static_cast<int>(h.size()) + 1;
  while (count() > rows) delete takeItem(count() - 1);
  if (count() == 0) addItem(tr("<opened>"));
  for (int k = 1; k < rows; ++k) {
    const QString text = session_->describe(h.edits()[static_cast<std::size_t>(k - 1)]);
    if (k < count()) {
      if (item(k)->text() != text) item(k)->setText(text);
    } else {
      addItem(text);
    }
    item(k)->setForeground(k <= static_cast<int>(h.position()) ? palette().text() : palette().placeholderText());
  }
  setCurrentRow(static_cast<int>(h.position()));
  scrollToItem(currentItem());
  rebuilding_ = false;
}

}  // namespace mvreid
