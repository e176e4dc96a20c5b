#include "annotation_panel.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMessageBox>
#include <QPainter>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include "widgets/annotation_session.hpp"
#include "widgets/camera_view.hpp"
#include "widgets/scene_builder.hpp"

namespace mvreid {

namespace {

QString text(const std::string& s) { return QString::fromStdString(s); }

QIcon swatch(int identity) {
  const scene::Rgb c = scene::identityColor(identity);
  QPixmap pm(14, 14);
  pm.fill(Qt::transparent);
  QPainter p(&pm);
  p.setRenderHint(QPainter::Antialiasing);
  p.setBrush(QColor(c.r, c.g, c.b));
  p.setPen(Qt::black);
  p.drawEllipse(QRectF(1, 1, 12, 12));
  return QIcon(pm);
}

struct StateLook {
  QString glyph;
  QColor background;
};

StateLook look(JointState s) {
  switch (s) {
    case JointState::Visible: return {QStringLiteral("\u25cf"), QColor(60, 150, 70)};
    case JointState::Occluded: return {QStringLiteral("\u25d0"), QColor(70, 110, 150)};
    case JointState::Proposed: return {QStringLiteral("\u25cb"), QColor(120, 120, 60)};
    case JointState::ProposedWarning: return {QStringLiteral("!"), QColor(190, 100, 30)};
    case JointState::NoImage: return {QStringLiteral("\u2715"), QColor(90, 50, 50)};
    case JointState::Missing: break;
  }
  return {QStringLiteral("\u00b7"), QColor()};
}

}  // namespace

AnnotationPanel::AnnotationPanel(AnnotationSession* session, QWidget* parent) : QWidget(parent), session_(session) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);

  layout->setSpacing(3);
  persons_ = new QListWidget(this);
  persons_->setObjectName("personList");
  persons_->setToolTip(tr("People: the person being annotated; the colour is theirs in every view"));
  persons_->setMaximumHeight(4 * persons_->fontMetrics().height() + 12);
  layout->addWidget(persons_);
  auto* buttons = new QHBoxLayout();
  auto* add = new QPushButton(tr("Add"), this);
  add->setObjectName("addPerson");
  add->setToolTip(tr("Add a person and annotate them (P)"));
  fromPick_ = new QPushButton(tr("From detection"), this);
  fromPick_->setObjectName("addPersonFromPick");
  fromPick_->setToolTip(tr("A new person whose annotation is the detection picked with Shift+click"));
  auto* merge = new QPushButton(tr("Merge..."), this);
  merge->setObjectName("mergePerson");
  merge->setToolTip(tr("Make every annotation of this person another person's"));
  auto* remove = new QPushButton(tr("Remove"), this);
  remove->setObjectName("removePerson");
  remove->setToolTip(tr("Remove this person and their annotations"));
  for (QPushButton* b : {add, fromPick_, merge, remove}) buttons->addWidget(b);
  layout->addLayout(buttons);
  auto* details = new QGridLayout();
  name_ = new QLineEdit(this);
  name_->setObjectName("personName");
  name_->setPlaceholderText(tr("shown instead of the id"));
  description_ = new QLineEdit(this);
  description_->setObjectName("personDescription");
  description_->setPlaceholderText(tr("clothing, role: what tells them apart"));
  details->addWidget(new QLabel(tr("Name"), this), 0, 0);
  details->addWidget(name_, 0, 1);
  details->addWidget(new QLabel(tr("Description"), this), 1, 0);
  details->addWidget(description_, 1, 1);
  layout->addLayout(details);

  auto* assignRow = new QHBoxLayout();
  assignRow->addWidget(new QLabel(tr("Identity"), this));
  assign_ = new QComboBox(this);
  assign_->setObjectName("assignIdentity");
  assign_->setToolTip(tr("Identity to give the current person's annotation"));
  auto* assignButton = new QPushButton(tr("Assign identity"), this);
  assignButton->setObjectName("assignButton");
  assignButton->setToolTip(tr("Give the current annotation the chosen identity (I)"));
  assignEveryView_ = new QCheckBox(tr("in every view"), this);
  assignEveryView_->setToolTip(tr("Assign in every view of the frame-set, not only the current one"));
  assignRow->addWidget(assign_, 1);
  assignRow->addWidget(assignButton);
  assignRow->addWidget(assignEveryView_);
  layout->addLayout(assignRow);

  sequence_ = new QCheckBox(tr("Sequence mode"), this);
  sequence_->setObjectName("sequenceMode");
  sequence_->setToolTip(tr("After each click, arm the next joint still missing in that view"));
  carry_ = new QCheckBox(tr("Carry forward"), this);
  carry_->setObjectName("carryForward");
  carry_->setToolTip(tr("Propose the previous frame-set's skeleton for the joints this one cannot triangulate yet"));
  auto* warnRow = new QHBoxLayout();
  warnRow->addWidget(sequence_);
  warnRow->addWidget(carry_);
  warning_ = new QDoubleSpinBox(this);
  warning_->setObjectName("warningThreshold");
  warning_->setRange(0.5, 500.0);
  warning_->setDecimals(1);
  warning_->setSuffix(tr(" px"));
  warning_->setToolTip(tr("Proposals whose marks disagree by more than this are drawn as warnings and left out of Accept all"));
  warnRow->addStretch(1);
  warnRow->addWidget(new QLabel(tr("Warn above"), this));
  warnRow->addWidget(warning_);
  layout->addLayout(warnRow);

  progress_ = new QLabel(this);
  progress_->setObjectName("annotationProgress");
  progress_->setWordWrap(true);
  layout->addWidget(progress_);

  joints_ = new QTableWidget(this);
  joints_->setObjectName("jointList");
  joints_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  joints_->setFocusPolicy(Qt::NoFocus);  // keys stay with the views and the window's shortcuts
  // The list never scrolls under the mouse when a click elsewhere arms another joint.
  joints_->setAutoScroll(false);
  joints_->setSelectionMode(QAbstractItemView::SingleSelection);
  joints_->verticalHeader()->hide();
  joints_->verticalHeader()->setDefaultSectionSize(joints_->fontMetrics().height() + 3);
  joints_->setMinimumHeight(8 * (joints_->fontMetrics().height() + 3));
  joints_->horizontalHeader()->setMinimumSectionSize(20);
  joints_->setToolTip(tr("\u25cf placed, \u25d0 occluded, \u25cb proposed, ! proposed with a warning, \u00b7 missing, "
                         "\u2715 no image; click a cell to arm the joint in that view"));
  layout->addWidget(joints_, 1);

  auto* acceptRow = new QHBoxLayout();
  auto* acceptOne = new QPushButton(tr("Accept (A)"), this);
  acceptOne->setObjectName("acceptProposal");
  auto* acceptView = new QPushButton(tr("This view"), this);
  acceptView->setObjectName("acceptViewProposals");
  acceptView->setToolTip(tr("Accept every proposal of this person in the current view (Ctrl+A)"));
  auto* acceptAll = new QPushButton(tr("Every view"), this);
  acceptAll->setObjectName("acceptAllProposals");
  acceptAll->setToolTip(tr("Accept every proposal of this person in every view (Shift+A)"));
  for (QPushButton* b : {acceptOne, acceptView, acceptAll}) acceptRow->addWidget(b);
  layout->addLayout(acceptRow);

  connect(persons_, &QListWidget::currentRowChanged, this, [this](int row) {
    if (rebuilding_ || row < 0) return;
    const std::string id = persons_->item(row)->data(Qt::UserRole).toString().toStdString();
    session_->update([&](AnnotationTool& t) { t.setPerson(id); });
  });
  connect(add, &QPushButton::clicked, this, [this] { addPerson(); });
  connect(fromPick_, &QPushButton::clicked, this, [this] {
    report(session_->run([this](AnnotationTool& t) { return t.addPerson({}, true, everyView()); }), tr("Added a person from the detection"));
  });
  connect(merge, &QPushButton::clicked, this, &AnnotationPanel::mergeCurrent);
  connect(remove, &QPushButton::clicked, this, &AnnotationPanel::removeCurrent);
  connect(name_, &QLineEdit::editingFinished, this, [this] {
    const std::string id = session_->tool().person(), value = name_->text().trimmed().toStdString();
    const DatasetPerson* p = findPerson(session_->tool().persons(), id);
    if (p && p->name != value) report(session_->run([&](AnnotationTool& t) { return t.namePerson(id, value); }), {});
  });
  connect(description_, &QLineEdit::editingFinished, this, [this] {
    const std::string id = session_->tool().person(), value = description_->text().trimmed().toStdString();
    const DatasetPerson* p = findPerson(session_->tool().persons(), id);
    if (p && p->description != value) report(session_->run([&](AnnotationTool& t) { return t.describePerson(id, value); }), {});
  });
  connect(assignButton, &QPushButton::clicked, this, [this] { assignChosenIdentity(); });
  connect(sequence_, &QCheckBox::toggled, this, [this](bool on) { session_->update([on](AnnotationTool& t) { t.setSequenceMode(on); }); });
  connect(carry_, &QCheckBox::toggled, this, [this](bool on) { session_->update([on](AnnotationTool& t) { t.setCarryForward(on); }); });
  connect(warning_, &QDoubleSpinBox::valueChanged, this,
          [this](double px) { session_->update([px](AnnotationTool& t) { t.setWarningThresholdPx(px); }); });
  connect(joints_, &QTableWidget::cellClicked, this, [this](int row, int column) {
    session_->update([&](AnnotationTool& t) {
      t.armJoint(row);
      if (column > 0) t.setCamera(column - 1);
    });
  });
  connect(acceptOne, &QPushButton::clicked, this, [this] {
    const int camera = session_->tool().camera();
    report(session_->run([camera](AnnotationTool& t) { return t.acceptProposal(static_cast<std::size_t>(camera)); }),
           tr("Accepted the proposal"));
  });
  connect(acceptView, &QPushButton::clicked, this, [this] {
    const int camera = session_->tool().camera();
    const ToolResult r = session_->run([camera](AnnotationTool& t) { return t.acceptViewProposals(static_cast<std::size_t>(camera)); });
    report(r, tr("Accepted %n proposed joint(s)", nullptr, r.count));
  });
  connect(acceptAll, &QPushButton::clicked, this, [this] {
    const ToolResult r = session_->run([](AnnotationTool& t) { return t.acceptAllProposals(); });
    report(r, tr("Accepted %n proposed joint(s) in every view", nullptr, r.count));
  });
  connect(session_, &AnnotationSession::personsChanged, this, &AnnotationPanel::rebuildPersons);
  connect(session_, &AnnotationSession::stateChanged, this, &AnnotationPanel::refreshState);
  rebuildPersons();
  refreshState();
}

std::string AnnotationPanel::chosenIdentity() const { return assign_->currentData().toString().toStdString(); }

bool AnnotationPanel::everyView() const { return assignEveryView_->isChecked(); }

ToolResult AnnotationPanel::assignChosenIdentity() {
  const std::string identity = chosenIdentity();
  const bool all = everyView();
  const ToolResult r = session_->run([&](AnnotationTool& t) { return t.assignIdentity(identity, all); });
  report(r, tr("Assigned identity %1 in %n view(s)", nullptr, std::max(1, r.count)).arg(text(identity)));
  return r;
}

ToolResult AnnotationPanel::addPerson() {
  const bool picked = session_->tool().picked() && session_->tool().picked()->frameset == session_->tool().frameset();
  const bool all = everyView();
  const ToolResult r = session_->run([&](AnnotationTool& t) { return t.addPerson({}, picked, all); });
  report(r, picked ? tr("Added person %1 from the detection").arg(text(r.person)) : tr("Added person %1: mark their joints").arg(text(r.person)));
  return r;
}

void AnnotationPanel::report(const ToolResult& r, const QString& done) {
  if (!r) {
    emit message(session_->explain(r));
  } else if (!done.isEmpty()) {
    emit message(r.skipped > 0 ? tr("%1; %n left out for their warning", nullptr, r.skipped).arg(done) : done);
  }
}

void AnnotationPanel::mergeCurrent() {
  const AnnotationTool& t = session_->tool();
  const std::string from = t.person();
  QStringList others;
  for (const DatasetPerson& p : t.persons())
    if (p.id != from) others << text(p.id);
  if (from.empty() || others.isEmpty()) {
    emit message(tr("Merging needs two people"));
    return;
  }
  bool ok = false;
  const QString into = QInputDialog::getItem(this, tr("Merge person"), tr("Merge %1 into:").arg(text(from)), others, 0, false, &ok);
  if (!ok) return;
  const ToolResult r = session_->run([&](AnnotationTool& tool) { return tool.mergePersons(from, into.toStdString()); });
  report(r, tr("Merged %1 into %2 (%n view(s))", nullptr, r.count).arg(text(from), into));
}

void AnnotationPanel::removeCurrent() {
  const std::string id = session_->tool().person();
  if (id.empty()) return;
  const int views = annotatedViewsOf(session_->annotations(), id);
  if (views > 0 && QMessageBox::question(this, tr("Remove person"),
                                         tr("Remove %1 and their %n annotated view(s)? (Undo brings them back.)", nullptr, views)
                                             .arg(text(id))) != QMessageBox::Yes)
    return;
  const ToolResult r = session_->run([&](AnnotationTool& t) { return t.removePerson(id); });
  report(r, tr("Removed %1").arg(text(id)));
}

void AnnotationPanel::rebuildPersons() {
  rebuilding_ = true;
  const Persons& people = session_->tool().persons();
  const QString chosen = assign_->currentData().toString();
  persons_->clear();
  assign_->clear();
  for (std::size_t i = 0; i < people.size(); ++i) {
    const DatasetPerson& p = people[i];
    QString label = text(p.id);
    if (!p.name.empty()) label += QStringLiteral("  ") + text(p.name);
    if (!p.description.empty()) label += QStringLiteral(" \u2014 ") + text(p.description);
    auto* item = new QListWidgetItem(swatch(static_cast<int>(i)), label);
    item->setData(Qt::UserRole, text(p.id));
    item->setToolTip(text(p.description));
    persons_->addItem(item);
    assign_->addItem(swatch(static_cast<int>(i)), text(personLabel(p)), text(p.id));
  }
  if (const int i = assign_->findData(chosen); i >= 0) assign_->setCurrentIndex(i);
  rebuilding_ = false;
  refreshState();
}

void AnnotationPanel::refreshState() {
  const AnnotationTool& t = session_->tool();
  rebuilding_ = true;
  // The person.
  int row = -1;
  for (int i = 0; i < persons_->count(); ++i)
    if (persons_->item(i)->data(Qt::UserRole).toString().toStdString() == t.person()) row = i;
  if (persons_->currentRow() != row) persons_->setCurrentRow(row);
  const DatasetPerson* p = findPerson(t.persons(), t.person());
  if (!name_->hasFocus()) name_->setText(p ? text(p->name) : QString());
  if (!description_->hasFocus()) description_->setText(p ? text(p->description) : QString());
  name_->setEnabled(p);
  description_->setEnabled(p);
  fromPick_->setEnabled(t.picked().has_value());
  if (sequence_->isChecked() != t.sequenceMode()) sequence_->setChecked(t.sequenceMode());
  if (carry_->isChecked() != t.carryForward()) carry_->setChecked(t.carryForward());
  if (warning_->value() != t.warningThresholdPx()) warning_->setValue(t.warningThresholdPx());

  // The joints, one column per view.
  const Dataset* d = t.dataset();
  const int views = d ? static_cast<int>(d->rig.cameras.size()) : 0;
  if (joints_->rowCount() != kJointCount || joints_->columnCount() != views + 1) {
    joints_->setRowCount(kJointCount);
    joints_->setColumnCount(views + 1);
    QStringList header{tr("Joint")};
    for (int c = 0; c < views; ++c) header << text(d->rig.cameras[static_cast<std::size_t>(c)].id);
    joints_->setHorizontalHeaderLabels(header);
    joints_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
    for (int c = 1; c <= views; ++c) joints_->horizontalHeader()->setSectionResizeMode(c, QHeaderView::ResizeToContents);
    for (int j = 0; j < kJointCount; ++j) {
      joints_->setItem(j, 0, new QTableWidgetItem(QCoreApplication::translate("joints", jointLabel(j).data())));
      for (int c = 1; c <= views; ++c) {
        auto* cell = new QTableWidgetItem();
        cell->setTextAlignment(Qt::AlignCenter);
        joints_->setItem(j, c, cell);
      }
    }
  }
  const auto states = t.jointStates();
  for (int j = 0; j < kJointCount; ++j) {
    QFont f = joints_->item(j, 0)->font();
    f.setBold(j == t.armedJoint());
    joints_->item(j, 0)->setFont(f);
    for (int c = 0; c < views && c < static_cast<int>(states.size()); ++c) {
      const StateLook l = look(states[static_cast<std::size_t>(c)][static_cast<std::size_t>(j)]);
      QTableWidgetItem* cell = joints_->item(j, c + 1);
      cell->setText(l.glyph);
      cell->setBackground(l.background.isValid() ? QBrush(l.background) : QBrush());
      cell->setForeground(l.background.isValid() ? QBrush(Qt::white) : QBrush());
    }
  }
  if (joints_->currentRow() != t.armedJoint() || joints_->currentColumn() != t.camera() + 1)
    joints_->setCurrentCell(t.armedJoint(), std::clamp(t.camera() + 1, 0, views));

  // How far this frame-set is.
  if (d && d->findFrameSet(t.frameset())) {
    const FrameSetProgress pr = t.progress(t.frameset());
    progress_->setText(tr("Frame-set %1: %2/%3 views, %n person(s), %4/%5 joints", nullptr, pr.persons)
                           .arg(t.frameset())
                           .arg(pr.annotatedViews)
                           .arg(pr.views)
                           .arg(pr.joints)
                           .arg(pr.expectedJoints) +
                       (pr.complete() ? tr(" \u2014 complete") : QString()));
  } else {
    progress_->clear();
  }
  if (d && t.persons().empty() && d->findFrameSet(t.frameset()))
    progress_->setText(progress_->text() + QStringLiteral("\n") + tr("Nobody is listed yet: Add a person (P) to start"));
  rebuilding_ = false;
}

}  // namespace mvreid
