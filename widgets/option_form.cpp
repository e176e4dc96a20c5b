#include "widgets/option_form.hpp"

#include <climits>
#include <cmath>

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRegularExpressionValidator>
#include <QSettings>
#include <QSpinBox>

namespace mvreid {
namespace {

QString fromStd(const std::string& s) {
  return QString::fromStdString(s);
}

QString optionToolTip(const OptionInfo& o) {
  QString tip = optionText(o.help);
  const std::string range = optionRangeText(o);
  if (!range.empty())
    tip += QStringLiteral(" [") + fromStd(range) +
           (o.unit.empty() ? QString() : QStringLiteral(" ") + fromStd(o.unit)) + QStringLiteral("]");
  return tip;
}

// Spin boxes and combo boxes take the wheel only once focused, so scrolling the form never edits it.
void wheelOnlyWhenFocused(QWidget* w, QObject* filter) {
  w->setFocusPolicy(Qt::StrongFocus);
  w->installEventFilter(filter);
}

}  // namespace

QString optionText(const std::string& text) {
  return text.empty() ? QString() : QCoreApplication::translate("options", text.c_str());
}

QString optionErrorText(const Error& e, const std::vector<const OptionInfo*>& options) {
  for (const OptionInfo* o : options)
    if (o->name == e.field()) {
      QString text = optionText(o->label) + QStringLiteral(": ") + fromStd(e.reason());
      if (!e.file().empty()) text = fromStd(e.file()) + QStringLiteral(": ") + text;
      return text;
    }
  return fromStd(e.what());
}

OptionForm::OptionForm(const std::vector<const OptionInfo*>& options, const OptionValues& defaults, QWidget* parent)
    : QWidget(parent), all_(options) {
  auto* form = new QFormLayout(this);
  form->setFieldGrowthPolicy(QFormLayout::FieldsStayAtSizeHint);
  form->setContentsMargins(2, 2, 2, 2);
  form->setVerticalSpacing(3);
  std::string group;
  for (const OptionInfo* o : options) {
    if (!o->inPanel) continue;
    if (o->group != group) {
      group = o->group;
      auto* heading = new QLabel(QStringLiteral("<b>%1</b>").arg(optionText(group)), this);
      form->addRow(heading);
    }
    Field f;
    f.option = o;
    const QString name = fromStd(o->name);
    switch (o->kind) {
      case OptionKind::Flag: {
        auto* box = new QCheckBox(optionText(o->label), this);
        connect(box, &QCheckBox::toggled, this, [this] {
          updateEnabled();
          emit changed();
        });
        f.widget = box;
        break;
      }
      case OptionKind::Integer: {
        auto* box = new QSpinBox(this);
        box->setRange(o->minimum ? static_cast<int>(*o->minimum) : INT_MIN,
                      o->maximum ? static_cast<int>(*o->maximum) : INT_MAX);
        if (!o->unit.empty()) box->setSuffix(QStringLiteral(" ") + fromStd(o->unit));
        if (!o->minimumText.empty()) box->setSpecialValueText(optionText(o->minimumText));
        connect(box, &QSpinBox::valueChanged, this, [this] { emit changed(); });
        wheelOnlyWhenFocused(box, this);
        f.widget = box;
        break;
      }
      case OptionKind::Number: {
        auto* box = new QDoubleSpinBox(this);
        box->setDecimals(3);
        // An option that may be unset shows it at the bottom of the range (which no value takes).
        const double low = o->mayBeUnset() ? 0.0 : o->minimum.value_or(-1e9);
        box->setRange(low, o->maximum.value_or(1e9));
        const double span = o->maximum && o->minimum ? *o->maximum - *o->minimum : 10.0;
        box->setSingleStep(span <= 1.0 ? 0.05 : span <= 20.0 ? 0.1 : 1.0);
        if (!o->unit.empty()) box->setSuffix(QStringLiteral(" ") + fromStd(o->unit));
        if (o->mayBeUnset()) box->setSpecialValueText(optionText(o->unsetText));
        connect(box, &QDoubleSpinBox::valueChanged, this, [this] { emit changed(); });
        wheelOnlyWhenFocused(box, this);
        f.widget = box;
        break;
      }
      case OptionKind::Choice: {
        auto* box = new QComboBox(this);
        if (o->mayBeUnset()) box->addItem(optionText(o->unsetText), QString());
        for (const OptionChoice& c : o->choices) box->addItem(optionText(c.label), fromStd(c.value));
        connect(box, &QComboBox::currentIndexChanged, this, [this] {
          updateEnabled();
          emit changed();
        });
        wheelOnlyWhenFocused(box, this);
        f.widget = box;
        break;
      }
      case OptionKind::Numbers:
      case OptionKind::Text:
      case OptionKind::Path: {
        auto* edit = new QLineEdit(this);
        edit->setMinimumWidth(o->kind == OptionKind::Path ? 160 : 80);
        if (o->kind == OptionKind::Numbers)
          edit->setValidator(new QRegularExpressionValidator(
              QRegularExpression(QStringLiteral(R"(\s*\d*\.?\d*(\s*,\s*\d*\.?\d*)*\s*)")), edit));
        connect(edit, &QLineEdit::textChanged, this, [this] { emit changed(); });
        f.widget = edit;
        if (o->kind == OptionKind::Path) {
          auto* row = new QWidget(this);
          auto* l = new QHBoxLayout(row);
          l->setContentsMargins(0, 0, 0, 0);
          edit->setParent(row);
          l->addWidget(edit);
          auto* browse = new QPushButton(tr("Browse..."), row);
          const QString filter = optionText(o->fileFilter);
          const QString title = optionText(o->label);
          connect(browse, &QPushButton::clicked, this, [this, edit, filter, title] {
            const QString file = QFileDialog::getOpenFileName(this, title, edit->text(), filter);
            if (!file.isEmpty()) edit->setText(file);
          });
          l->addWidget(browse);
          f.row = row;
        }
        break;
      }
    }
    f.widget->setObjectName(name);
    f.widget->setToolTip(optionToolTip(*o));
    if (!f.row) f.row = f.widget;
    if (o->kind == OptionKind::Flag) {
      form->addRow(QString(), f.row);
    } else {
      auto* label = new QLabel(optionText(o->label), this);
      label->setToolTip(f.widget->toolTip());
      label->setBuddy(f.widget);
      form->addRow(label, f.row);
      f.label = label;
    }
    fields_.push_back(f);
  }
  setValues(defaults);
}

QWidget* OptionForm::field(const std::string& option) const {
  for (const Field& f : fields_)
    if (f.option->name == option) return f.widget;
  return nullptr;
}

OptionValue OptionForm::valueOf(const Field& f) const {
  const OptionInfo& o = *f.option;
  switch (o.kind) {
    case OptionKind::Flag:
      return static_cast<QCheckBox*>(f.widget)->isChecked();
    case OptionKind::Integer:
      return static_cast<long long>(static_cast<QSpinBox*>(f.widget)->value());
    case OptionKind::Number: {
      auto* box = static_cast<QDoubleSpinBox*>(f.widget);
      if (o.mayBeUnset() && box->value() == box->minimum()) return std::monostate{};
      return box->value();
    }
    case OptionKind::Choice: {
      const QString v = static_cast<QComboBox*>(f.widget)->currentData().toString();
      if (v.isEmpty() && o.mayBeUnset()) return std::monostate{};
      return v.toStdString();
    }
    case OptionKind::Numbers:
    case OptionKind::Text:
    case OptionKind::Path: {
      const std::string text = static_cast<QLineEdit*>(f.widget)->text().toStdString();
      if (o.kind != OptionKind::Numbers) return text;
      try {
        return parseOptionValue(o, text);
      } catch (const Error&) {
        return text;  // refused by the run's check, naming the option
      }
    }
  }
  return std::monostate{};
}

void OptionForm::show(const Field& f, const OptionValue& value) {
  const OptionInfo& o = *f.option;
  switch (o.kind) {
    case OptionKind::Flag:
      if (const bool* b = std::get_if<bool>(&value)) static_cast<QCheckBox*>(f.widget)->setChecked(*b);
      break;
    case OptionKind::Integer:
      if (const long long* i = std::get_if<long long>(&value))
        static_cast<QSpinBox*>(f.widget)->setValue(static_cast<int>(*i));
      break;
    case OptionKind::Number: {
      auto* box = static_cast<QDoubleSpinBox*>(f.widget);
      if (const double* d = std::get_if<double>(&value))
        box->setValue(*d);
      else if (const long long* i = std::get_if<long long>(&value))
        box->setValue(static_cast<double>(*i));
      else if (std::holds_alternative<std::monostate>(value))
        box->setValue(box->minimum());
      break;
    }
    case OptionKind::Choice: {
      auto* box = static_cast<QComboBox*>(f.widget);
      const std::string* s = std::get_if<std::string>(&value);
      const int i = box->findData(s ? fromStd(*s) : QString());
      if (i >= 0) box->setCurrentIndex(i);
      break;
    }
    case OptionKind::Numbers:
    case OptionKind::Text:
    case OptionKind::Path:
      static_cast<QLineEdit*>(f.widget)->setText(fromStd(optionValueText(o, value)));
      break;
  }
}

OptionValues OptionForm::values() const {
  OptionValues out;
  for (const Field& f : fields_) out[f.option->name] = valueOf(f);
  return out;
}

void OptionForm::setValues(const OptionValues& values) {
  updating_ = true;
  for (const Field& f : fields_)
    if (const auto it = values.find(f.option->name); it != values.end()) show(f, it->second);
  updating_ = false;
  updateEnabled();
}

void OptionForm::setChoices(const std::string& option, const std::vector<OptionChoice>& choices) {
  for (const Field& f : fields_) {
    if (f.option->name != option || f.option->kind != OptionKind::Choice) continue;
    auto* box = static_cast<QComboBox*>(f.widget);
    const QString current = box->currentData().toString();
    const QSignalBlocker block(box);
    box->clear();
    if (f.option->mayBeUnset()) box->addItem(optionText(f.option->unsetText), QString());
    for (const OptionChoice& c : choices) box->addItem(optionText(c.label), fromStd(c.value));
    box->setCurrentIndex(std::max(0, box->findData(current)));
  }
  updateEnabled();
}

void OptionForm::load(QSettings& settings) {
  OptionValues loaded;
  for (const Field& f : fields_) {
    const QString key = fromStd(f.option->settingsName());
    if (!settings.contains(key)) continue;
    try {
      OptionValue v = parseOptionValue(*f.option, settings.value(key).toString().toStdString());
      checkOptionValue(*f.option, v);
      loaded[f.option->name] = std::move(v);
    } catch (const Error&) {
      // Another version's or a hand-edited value: the form keeps its own.
    }
  }
  setValues(loaded);
}

void OptionForm::save(QSettings& settings) const {
  for (const Field& f : fields_)
    settings.setValue(fromStd(f.option->settingsName()), fromStd(optionValueText(*f.option, valueOf(f))));
}

void OptionForm::updateEnabled() {
  if (updating_) return;
  const OptionValues now = values();
  for (const Field& f : fields_) {
    const bool on = optionApplies(*f.option, now);
    f.row->setEnabled(on);
    if (f.label) f.label->setEnabled(on);
  }
}

bool OptionForm::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() == QEvent::Wheel)
    if (auto* w = qobject_cast<QWidget*>(watched); w && !w->hasFocus()) {
      QCoreApplication::sendEvent(this, event);  // up to the scroll area, which scrolls
      return true;
    }
  return QWidget::eventFilter(watched, event);
}

}  // namespace mvreid
