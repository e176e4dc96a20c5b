#include "cli/cli_options.hpp"

#include <algorithm>
#include <map>

namespace mvreid::cli {
namespace {

std::string dashed(std::string name) {
  std::replace(name.begin(), name.end(), '_', '-');
  return name;
}

// The declared options' flags by command ("mvreid fuse"), for flagOfOption.
std::map<std::string, std::map<std::string, std::string>>& declaredFlags() {
  static std::map<std::string, std::map<std::string, std::string>> flags;
  return flags;
}

// The subcommands' names from the top ("import detections"); the program's own name is argv[0]'s.
std::string commandPath(const CLI::App* app) {
  std::string path;
  for (; app && app->get_parent(); app = app->get_parent()) path = app->get_name() + " " + path;
  return path;
}

std::string conditionTextOf(const OptionCondition& condition, const std::vector<const OptionInfo*>& options);

std::string helpText(const OptionInfo& o, const std::vector<const OptionInfo*>& all) {
  // A flag on by default is given to turn it off: its help says what is left off.
  std::string help = o.kind == OptionKind::Flag && onByDefault(o) ? "Off (on by default: " + o.help + ")" : o.help;
  if (!o.unit.empty()) help += " (" + o.unit + ")";
  if (o.kind == OptionKind::Choice && !o.choices.empty()) {
    help += ": ";
    for (std::size_t i = 0; i < o.choices.size(); ++i) help += (i ? " | " : "") + o.choices[i].value;
  }
  const std::string range = optionRangeText(o);
  if (!range.empty()) help += "; " + range;
  if (o.mayBeUnset()) help += "; not given: " + o.unsetText;
  for (std::size_t i = 0; i < o.appliesWhen.size(); ++i) {
    const std::string condition = conditionTextOf(o.appliesWhen[i], all);
    help += (i ? " and " + condition.substr(condition.find(' ') + 1) : "; " + condition);
  }
  return help;
}

std::string conditionTextOf(const OptionCondition& condition, const std::vector<const OptionInfo*>& options) {
  return conditionText(condition, options);
}

}  // namespace

std::string optionFlag(const OptionInfo& option) {
  const std::string name = option.cliName.empty() ? dashed(option.name) : option.cliName;
  return (onByDefault(option) ? "--no-" : "--") + name;
}

std::string conditionText(const OptionCondition& condition, const std::vector<const OptionInfo*>& options) {
  const auto it =
      std::find_if(options.begin(), options.end(), [&](const OptionInfo* o) { return o->name == condition.option; });
  if (it == options.end()) return "with " + condition.option;
  const OptionInfo& o = **it;
  if (o.kind == OptionKind::Flag) {
    const bool wantsOn = condition.values.size() == 1 && condition.values[0] == "true";
    // A flag on by default is given as --no-x: on means without it.
    return (wantsOn != onByDefault(o) ? "with " : "without ") + optionFlag(o);
  }
  std::string values;
  for (std::size_t i = 0; i < condition.values.size(); ++i) {
    if (i) values += i + 1 == condition.values.size() ? " or " : ", ";
    values += condition.values[i];
  }
  return "with " + optionFlag(o) + " " + values;
}

std::shared_ptr<GivenOptions> addOptionFlags(CLI::App* command, const std::vector<const OptionInfo*>& options,
                                             const OptionValues& defaults) {
  auto given = std::make_shared<GivenOptions>();
  given->options = options;
  auto& flags = declaredFlags()[commandPath(command)];
  for (const OptionInfo* o : options) {
    const std::string flag = optionFlag(*o);
    flags[o->name] = flag;
    std::string names = flag;
    if (o->cliShort) names = std::string("-") + o->cliShort + "," + flag;
    CLI::Option* added = nullptr;
    const std::string name = o->name;
    if (o->kind == OptionKind::Flag) {
      const std::string value = onByDefault(*o) ? "false" : "true";
      added = command->add_flag_callback(
          names, [given, name, value] { given->texts[name] = value; }, helpText(*o, options));
    } else {
      added = command->add_option(
          names,
          [given, name](const CLI::results_t& r) {
            std::string text;
            for (std::size_t i = 0; i < r.size(); ++i) text += (i ? "," : "") + r[i];
            given->texts[name] = text;
            return true;
          },
          helpText(*o, options));
      added->expected(1);
      if (const auto it = defaults.find(o->name);
          it != defaults.end() && !std::holds_alternative<std::monostate>(it->second))
        added->default_str(optionValueText(*o, it->second));
      added->type_name(o->kind == OptionKind::Integer   ? "INT"
                       : o->kind == OptionKind::Number  ? "NUMBER"
                       : o->kind == OptionKind::Numbers ? "NUMBERS"
                       : o->kind == OptionKind::Path    ? "FILE"
                       : o->kind == OptionKind::Choice  ? "CHOICE"
                                                        : "TEXT");
    }
    if (!o->group.empty()) added->group(o->group);
  }
  return given;
}

OptionValues readGivenOptions(const GivenOptions& given) {
  OptionValues values;
  for (const OptionInfo* o : given.options)
    if (const auto it = given.texts.find(o->name); it != given.texts.end())
      values[o->name] = parseOptionValue(*o, it->second);
  return values;
}

void checkGivenOptionsApply(const GivenOptions& given, const OptionValues& values) {
  for (const OptionInfo* o : given.options) {
    if (!given.texts.count(o->name) || optionApplies(*o, values)) continue;
    for (const OptionCondition& c : o->appliesWhen) {
      OptionInfo one = *o;
      one.appliesWhen = {c};
      if (!optionApplies(one, values))
        throw Error("", "", o->name, "applies " + conditionText(c, given.options) + " only");
    }
  }
}

std::string declaredFlagOfOption(const CLI::App& command, const std::string& name) {
  for (const CLI::App* app = &command; app; app = app->get_parent())
    if (const auto it = declaredFlags().find(commandPath(app)); it != declaredFlags().end())
      if (const auto f = it->second.find(name); f != it->second.end()) return f->second;
  return {};
}

std::string flagOfOption(const CLI::App& command, const std::string& name) {
  if (std::string flag = declaredFlagOfOption(command, name); !flag.empty()) return flag;
  for (const CLI::App* app = &command; app; app = app->get_parent())
    for (const CLI::Option* o : app->get_options())
      if (o->check_lname(dashed(name))) return "--" + dashed(name);
  return {};
}

Error withOptionFlag(const Error& e, const CLI::App& command) {
  if (e.field().empty() || e.field().rfind("--", 0) == 0) return e;
  // A file's own fields keep their names; an option named in a file's error is still the user's flag.
  const std::string flag =
      e.file().empty() ? flagOfOption(command, e.field()) : declaredFlagOfOption(command, e.field());
  return flag.empty() ? e : Error(e.file(), e.item(), flag, e.reason());
}

}  // namespace mvreid::cli
