#pragma once
// Subcommand registry of the CLI. A subcommand file defines
//   static void setupFoo(CLI::App& app);  // adds app.add_subcommand(...) with a callback
//   MVREID_CLI_COMMAND(setupFoo);
// Callbacks throw mvreid::Error (or CliFailure) for failures; main prints one message
// and exits non-zero.

#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

namespace mvreid::cli {

using Setup = std::function<void(CLI::App&)>;

std::vector<Setup>& commandRegistry();

struct CommandRegistrar {
  explicit CommandRegistrar(Setup setup) { commandRegistry().push_back(std::move(setup)); }
};

// Writes JSON to `output` (atomically) or to stdout when output is empty or "-".
void emitJson(const nlohmann::json& json, const std::string& output);

// Whole numbers from `minimum` up, refused with a plain message (CLI11's PositiveNumber quotes a
// range up to the largest double, and unsigned options would take "-1" as 2^64 - 1).
CLI::Validator wholeNumberAtLeast(long long minimum);


}  // namespace mvreid::cli

#define MVREID_CLI_CONCAT2(a, b) a##b
#define MVREID_CLI_CONCAT(a, b) MVREID_CLI_CONCAT2(a, b)
#define MVREID_CLI_COMMAND(fn) \
  static ::mvreid::cli::CommandRegistrar MVREID_CLI_CONCAT(mvreid_cli_registrar_, __LINE__){fn}
