#pragma once
// The command line of an OptionSet (core/options/option_set.hpp): one flag per declared option,
// spelled "--" + its command-line name (a flag on by default: "--no-" + it), with the declaration's
// help, unit, default, range and choices. Values are read strictly when the command runs; a flag
// given where its option does not apply ("--nms" with "--detector simulated") is refused naming
// the condition. main() says every Error about an option by its flag (flagOfOption).

#include <map>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "options/option_set.hpp"

namespace mvreid::cli {

// The flag of `option` ("--gate", "--no-hidden-pairs").
std::string optionFlag(const OptionInfo& option);

// "with --detector pbd", "with --track": a condition as the command line says it.
std::string conditionText(const OptionCondition& condition, const std::vector<const OptionInfo*>& options);

// The options' flags added to `command`; the texts given on the command line, by option name,
// fill once CLI11 has parsed it.
struct GivenOptions {
  std::vector<const OptionInfo*> options;
  std::map<std::string, std::string> texts;
};
std::shared_ptr<GivenOptions> addOptionFlags(CLI::App* command, const std::vector<const OptionInfo*>& options,
                                             const OptionValues& defaults);

// The given values, read strictly (Error naming the option), and the names given.
OptionValues readGivenOptions(const GivenOptions& given);

// Throws Error naming the first given option that does not apply with `values`.
void checkGivenOptionsApply(const GivenOptions& given, const OptionValues& values);

// Flags for an OptionSet<T>: the options of `t` as the command line sets them (the struct's own
// defaults for those not given). Throws Error naming the option for a bad value and for a given
// option that does not apply.
template <class T>
class OptionFlags {
 public:
  OptionFlags(CLI::App* command, const OptionSet<T>& set)
      : set_(set), given_(addOptionFlags(command, set.infos(), set.values(T{}))) {}

  void apply(T& t) const {
    set_.apply(t, readGivenOptions(*given_));
    checkGivenOptionsApply(*given_, set_.values(t));
  }
  bool given(const std::string& name) const { return given_->texts.count(name) > 0; }

 private:
  const OptionSet<T>& set_;
  std::shared_ptr<GivenOptions> given_;
};

// The flag the subcommand `command` (or one of its parents) knows the option `name` by: a declared
// option's, else "--" + name with '-' for '_' when the command has such a flag; "" otherwise.
std::string flagOfOption(const CLI::App& command, const std::string& name);
std::string declaredFlagOfOption(const CLI::App& command, const std::string& name);

// `e` with its field said as the flag of the command that ran: any option for an error without a
// file, only declared ones for an error in a file (whose own fields keep their names).
Error withOptionFlag(const Error& e, const CLI::App& command);

}  // namespace mvreid::cli
