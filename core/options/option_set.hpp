#pragma once
// One declaration per option of a run (fusion, detection, tracking, matching, imports): its name,
// kind, default, range, unit, help, the panel's label, the settings key, and how a results file
// records it and a run's description shows it. The command line (app/cli/cli_options.hpp), the
// studio's option forms (widgets/option_form.hpp), the saved settings, the results files and the
// run descriptions all come from these declarations, so adding an option is one declaration
// beside its options struct plus the code that uses it.
//
// An OptionSet<T> binds each declaration to a field of the options struct T; the default is the
// field's value in a default-constructed T, so it is written once, in the struct. Checks name the
// option (Error::field is OptionInfo::name); the drivers say it in their own words (a flag, a
// label).

#include <deque>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

#include "util/error.hpp"
#include "util/json_file.hpp"

// Marks a text of a declaration that a user reads in the studio (a group, label, help, choice):
// the studio's translations find it (lupdate reads it as QT_TRANSLATE_NOOP, context "options");
// core uses the text as it is.
#define MVREID_OPTION_TEXT(context, text) text

namespace mvreid {

enum class OptionKind { Flag, Integer, Number, Text, Choice, Numbers, Path };

// A value of an option: unset (only for an option that may be unset, see OptionInfo::unsetText),
// a flag, a whole number, a number, a text (texts, choices and paths) or a list of numbers.
using OptionValue = std::variant<std::monostate, bool, long long, double, std::string, std::vector<double>>;
// Values by option name.
using OptionValues = std::map<std::string, OptionValue>;

struct OptionChoice {
  std::string value;  // as the command line, settings and results write it ("mre")
  std::string label;  // as the panel shows it ("Minimum reprojection error (MRE)")
};

// An option applies while the option `option` holds one of `values` (a flag: "true" or "false").
struct OptionCondition {
  std::string option;
  std::vector<std::string> values;
};

struct OptionInfo {
  std::string name;  // "k", "min_views": how checks, settings and results name the option
  OptionKind kind = OptionKind::Flag;
  std::string group;                       // the panel's section and --help's group ("Fusion", "Detector", "Tracking")
  std::string label;                       // the panel's label
  std::string help;                        // what it does; drivers add the default, range and unit
  std::string unit;                        // "px", "m", "m/s", "Hz", "s"
  std::optional<double> minimum, maximum;  // Integer, Number, Numbers (each)
  std::vector<OptionChoice> choices;       // Choice
  std::string minimumText;                 // Integer: what its minimum means ("automatic"), if not itself
  // Non-empty: the option may be unset, and this says what unset means ("off", "from the people").
  std::string unsetText;
  std::vector<OptionCondition> appliesWhen;  // every one must hold
  // The command line's name of the option, without its dashes ("flip"); empty: the name with '-'
  // for '_'. A flag on by default is spelled with "no-" before it.
  std::string cliName;
  char cliShort = 0;        // a one-letter alias ('m')
  std::string fileFilter;   // Path: what a file chooser offers ("MATLAB models (*.mat)")
  bool inPanel = true;      // false: command line only (e.g. a thread count the studio chooses)
  std::string settingsKey;  // empty: name
  // Where a results file records it ("fusion", "detector_options", "tracking") under resultsKey
  // (empty: name); an empty section: not recorded.
  std::string resultsSection;
  std::string resultsKey;
  // How a run's description shows it while it applies and differs from its default (always, with
  // describeDefault): a flag's text when on ("+flip"), else "%1" replaced by the value ("k=%1")
  // and "%{other}" by another option's; describeUnset while unset ("no nms").
  std::string describe;
  bool describeDefault = false;
  std::string describeUnset;
  OptionValue defaultValue;  // the field in a default-constructed options struct (set by OptionSet)

  // Chained setters, for declarations that read as one sentence each.
  OptionInfo& inRange(std::optional<double> low, std::optional<double> high) {
    minimum = low;
    maximum = high;
    return *this;
  }
  OptionInfo& withUnit(std::string text) { return unit = std::move(text), *this; }
  OptionInfo& withChoices(std::vector<OptionChoice> list) { return choices = std::move(list), *this; }
  OptionInfo& unsetMeans(std::string text) { return unsetText = std::move(text), *this; }
  OptionInfo& minimumMeans(std::string text) { return minimumText = std::move(text), *this; }
  OptionInfo& appliesWith(std::string option, std::vector<std::string> values) {
    appliesWhen.push_back({std::move(option), std::move(values)});
    return *this;
  }
  OptionInfo& onCommandLine(std::string name, char alias = 0) {
    cliName = std::move(name);
    cliShort = alias;
    return *this;
  }
  OptionInfo& savedAs(std::string key) { return settingsKey = std::move(key), *this; }
  OptionInfo& recordedIn(std::string section, std::string key = {}) {
    resultsSection = std::move(section);
    resultsKey = std::move(key);
    return *this;
  }
  OptionInfo& describedAs(std::string text, bool always = false) {
    describe = std::move(text);
    describeDefault = always;
    return *this;
  }
  OptionInfo& describedUnsetAs(std::string text) { return describeUnset = std::move(text), *this; }
  OptionInfo& choosingFiles(std::string filter) { return fileFilter = std::move(filter), *this; }
  OptionInfo& commandLineOnly() { return inPanel = false, *this; }

  std::string settingsName() const { return settingsKey.empty() ? name : settingsKey; }
  std::string recordedName() const { return resultsKey.empty() ? name : resultsKey; }
  bool mayBeUnset() const { return !unsetText.empty(); }
};

// The start of a declaration: the option's name, kind, group, label and help.
OptionInfo option(std::string name, OptionKind kind, std::string group, std::string label, std::string help);

// The value as text: what settings store and descriptions show ("1,1.5,2"; unset: "").
std::string optionValueText(const OptionInfo& option, const OptionValue& value);
// Reads a value of `option` from text (the command line, settings): strict (no trailing garbage,
// whole numbers without a fraction, a choice among the declared ones, "" for unset where the
// option may be unset); throws Error naming the option.
OptionValue parseOptionValue(const OptionInfo& option, std::string_view text);
// Throws Error naming the option when the value is outside the declared range or of another kind.
void checkOptionValue(const OptionInfo& option, const OptionValue& value);
// "1 to 100", "at least 0", "a number in [0, 1]"; "" when unbounded.
std::string optionRangeText(const OptionInfo& option);

Json optionValueToJson(const OptionInfo& option, const OptionValue& value);
// A recorded value (null: unset); throws Error naming `file`, the section and the key.
OptionValue optionValueFromJson(const OptionInfo& option, const Json& value, const std::string& file);

// Whether every condition of `option` holds for `values` (an option not in `values` holds none).
bool optionApplies(const OptionInfo& option, const OptionValues& values);
// Whether a flag is on in a default-constructed options struct.
bool onByDefault(const OptionInfo& option);

// The options that apply, by results section and key, e.g. {"fusion": {"k": 10}}.
Json recordedOptions(const std::vector<const OptionInfo*>& options, const OptionValues& values);
// The description pieces of the options that apply, in declaration order, joined by " " (a
// piece starting with '+', ',' or ':' is joined without one).
std::string describeOptions(const std::vector<const OptionInfo*>& options, const OptionValues& values);

template <class T>
struct Option : OptionInfo {
  std::function<OptionValue(const T&)> get;
  std::function<void(T&, const OptionValue&)> set;
};

namespace option_detail {

[[noreturn]] void wrongKind(const std::string& option);

template <class M>
OptionValue toValue(const M& v) {
  if constexpr (std::is_same_v<M, bool>)
    return v;
  else if constexpr (std::is_integral_v<M>)
    return static_cast<long long>(v);
  else if constexpr (std::is_floating_point_v<M>)
    return static_cast<double>(v);
  else if constexpr (std::is_same_v<M, std::vector<double>>)
    return v;
  else if constexpr (std::is_constructible_v<std::string, M>)
    return std::string(v);
  else
    return v.string();  // std::filesystem::path
}

template <class M>
M fromValue(const OptionValue& value, const std::string& option) {
  if constexpr (std::is_same_v<M, bool>) {
    if (const bool* b = std::get_if<bool>(&value)) return *b;
  } else if constexpr (std::is_integral_v<M>) {
    if (const long long* i = std::get_if<long long>(&value)) return static_cast<M>(*i);
  } else if constexpr (std::is_floating_point_v<M>) {
    if (const double* d = std::get_if<double>(&value)) return static_cast<M>(*d);
    if (const long long* i = std::get_if<long long>(&value)) return static_cast<M>(*i);
  } else if constexpr (std::is_same_v<M, std::vector<double>>) {
    if (const auto* v = std::get_if<std::vector<double>>(&value)) return *v;
  } else {
    if (const std::string* s = std::get_if<std::string>(&value)) return M(*s);
  }
  wrongKind(option);
}

template <class M>
struct IsOptional : std::false_type {};
template <class M>
struct IsOptional<std::optional<M>> : std::true_type {};

}  // namespace option_detail

template <class T>
class OptionSet {
 public:
  // Declares an option bound to a field: `field` returns a reference to it for a T& and for a
  // const T& ([](auto& o) -> auto& { return o.fusion.k; }). Fields: bool, integers, doubles,
  // strings, paths, std::vector<double>, and std::optional of a number (unset when empty).
  template <class Field>
  OptionInfo& add(OptionInfo info, Field field) {
    using M = std::remove_cvref_t<decltype(field(std::declval<T&>()))>;
    Option<T> o;
    static_cast<OptionInfo&>(o) = std::move(info);
    const std::string name = o.name;
    if constexpr (option_detail::IsOptional<M>::value) {
      using V = typename M::value_type;
      o.get = [field](const T& t) -> OptionValue {
        const auto& v = field(t);
        return v ? option_detail::toValue<V>(*v) : OptionValue{};
      };
      o.set = [field, name](T& t, const OptionValue& v) {
        if (std::holds_alternative<std::monostate>(v))
          field(t).reset();
        else
          field(t) = option_detail::fromValue<V>(v, name);
      };
    } else {
      o.get = [field](const T& t) { return option_detail::toValue<M>(field(t)); };
      o.set = [field, name](T& t, const OptionValue& v) { field(t) = option_detail::fromValue<M>(v, name); };
    }
    return push(std::move(o));
  }

  // Declares an option with its own conversion (enumerations, directions): `get` gives the
  // value of the struct, `set` writes one (and may throw Error naming the option).
  OptionInfo& add(OptionInfo info, std::function<OptionValue(const T&)> get,
                  std::function<void(T&, const OptionValue&)> set) {
    Option<T> o;
    static_cast<OptionInfo&>(o) = std::move(info);
    o.get = std::move(get);
    o.set = std::move(set);
    return push(std::move(o));
  }

  // An enumeration shown as a choice: `name` gives the text of a value, `parse` the value of a
  // text (throwing Error naming the option for any other, as the enumeration's own parser does).
  template <class Field, class Name, class Parse>
  OptionInfo& addChoice(OptionInfo info, Field field, Name name, Parse parse) {
    info.kind = OptionKind::Choice;
    const std::string option = info.name;
    return add(
        std::move(info), [field, name](const T& t) -> OptionValue { return std::string(name(field(t))); },
        [field, parse, option](T& t, const OptionValue& v) {
          const std::string* s = std::get_if<std::string>(&v);
          if (!s) option_detail::wrongKind(option);
          field(t) = parse(*s, option);
        });
  }

  // The options of another set, on the part of T that `part` returns ([](auto& o) -> auto& {
  // return o.pbd; }), each applying only where `when` also holds.
  template <class U, class Part>
  void include(const OptionSet<U>& other, Part part, const std::vector<OptionCondition>& when = {}) {
    for (const Option<U>& u : other.options()) {
      Option<T> o;
      static_cast<OptionInfo&>(o) = static_cast<const OptionInfo&>(u);
      o.appliesWhen.insert(o.appliesWhen.end(), when.begin(), when.end());
      o.get = [part, get = u.get](const T& t) { return get(part(t)); };
      o.set = [part, set = u.set](T& t, const OptionValue& v) { set(part(t), v); };
      push(std::move(o));
    }
  }

  const std::deque<Option<T>>& options() const { return options_; }
  std::vector<const OptionInfo*> infos() const {
    std::vector<const OptionInfo*> out;
    for (const Option<T>& o : options_) out.push_back(&o);
    return out;
  }
  const Option<T>* find(std::string_view name) const {
    for (const Option<T>& o : options_)
      if (o.name == name) return &o;
    return nullptr;
  }

  // Every option's value in `t`.
  OptionValues values(const T& t) const {
    OptionValues out;
    for (const Option<T>& o : options_) out[o.name] = o.get(t);
    return out;
  }
  // Writes the options named in `values` into `t` (ranges are check's: the rules of the
  // options struct come first, with their own words).
  void apply(T& t, const OptionValues& values) const {
    for (const Option<T>& o : options_)
      if (const auto it = values.find(o.name); it != values.end()) o.set(t, it->second);
  }
  // Every option's value checked against its declaration (Error naming the first outside).
  void check(const T& t) const {
    for (const Option<T>& o : options_) checkOptionValue(o, o.get(t));
  }
  Json recorded(const T& t) const { return recordedOptions(infos(), values(t)); }
  // Reads the options a results file records (recordedOptions' sections) into `t`; an option
  // not recorded keeps its value in `t`. Throws Error naming `file`, the section and the key.
  void applyRecorded(T& t, const Json& sections, const std::string& file) const {
    for (const Option<T>& o : options_) {
      if (o.resultsSection.empty() || !sections.contains(o.resultsSection)) continue;
      const Json& section = sections[o.resultsSection];
      if (!section.is_object() || !section.contains(o.recordedName())) continue;
      o.set(t, optionValueFromJson(o, section[o.recordedName()], file));
    }
  }
  std::string describe(const T& t) const { return describeOptions(infos(), values(t)); }

 private:
  OptionInfo& push(Option<T> o) {
    for (const Option<T>& e : options_)
      if (e.name == o.name) throw Error("", "options", o.name, "declared twice");
    o.defaultValue = o.get(T{});
    options_.push_back(std::move(o));
    return options_.back();
  }

  std::deque<Option<T>> options_;  // a deque: declarations stay where they are as more are added
};

}  // namespace mvreid
