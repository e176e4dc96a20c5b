#pragma once
// A form of declared options (core/options/option_set.hpp), the studio's side of the one
// declaration: per option a widget (a check box; a spin box with the declared range and unit; a
// combo box of the choices; a line edit for texts, lists of numbers and paths, with a file
// chooser), named after the option (objectName = its name), enabled while the option applies,
// under a heading per group. Labels, help and choices are translated in the "options" context.
// Values go in and out as OptionValues, and QSettings keeps them by each option's settings key.

#include <map>
#include <string>
#include <vector>

#include <QWidget>

#include "options/option_set.hpp"

class QFormLayout;
class QSettings;

namespace mvreid {

class OptionForm : public QWidget {
  Q_OBJECT
 public:
  // The options shown (those with inPanel), at `defaults`.
  OptionForm(const std::vector<const OptionInfo*>& options, const OptionValues& defaults, QWidget* parent = nullptr);

  // Every shown option's value (a value the form cannot hold as given, e.g. a list of numbers
  // with a typing error, comes as the text read strictly: the run's check names it).
  OptionValues values() const;
  void setValues(const OptionValues& values);
  // Choices known only at run time (a dataset's sources of detections).
  void setChoices(const std::string& option, const std::vector<OptionChoice>& choices);

  // Values saved by save(), under the current group of `settings`; a saved value that no longer
  // reads (another version, edited by hand) keeps the form's.
  void load(QSettings& settings);
  void save(QSettings& settings) const;

  QWidget* field(const std::string& option) const;

 signals:
  void changed();

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  struct Field {
    const OptionInfo* option = nullptr;
    QWidget* widget = nullptr;  // the editor
    QWidget* row = nullptr;     // what is enabled with it (the editor and its buttons)
    QWidget* label = nullptr;
  };
  OptionValue valueOf(const Field& f) const;
  void show(const Field& f, const OptionValue& value);
  void updateEnabled();

  std::vector<Field> fields_;
  std::vector<const OptionInfo*> all_;
  bool updating_ = false;
};

// An option's text in the "options" translation context.
QString optionText(const std::string& text);

// An Error as the studio says it: an option named by its label ("Candidates per view (k): expected
// at most 100 candidates per view but got 500"), any other as it is.
QString optionErrorText(const Error& e, const std::vector<const OptionInfo*>& options);

}  // namespace mvreid
