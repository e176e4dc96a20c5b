#pragma once
// Subcommand registry of the CLI. A subcommand file defines
//   static void setupFoo(CLI::App& app);  // adds app.add_subcommand(...) with a callback
//   MVREID_CLI_COMMAND(setupFoo);
// Callbacks throw mvreid::Error (or CliFailure) for failures; main prints one message
// and exits non-zero.
//
// What main does for every subcommand, so no command has to: the files a run reads are
// protected from its outputs (util/file_io.hpp), SIGINT/SIGTERM/SIGHUP set interruptFlag() (pass
// it to Progress::cancel; a command that never looks at it is stopped at the end of its work),
// standard output is held back and written (and checked: `> /dev/full` fails) only when the
// command succeeded, and every exception becomes one line on stderr with an exit code below 128
// (128 + the signal for an interrupted run).

#include <atomic>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "util/file_io.hpp"
#include "util/progress.hpp"

namespace mvreid::cli {

using Setup = std::function<void(CLI::App&)>;

std::vector<Setup>& commandRegistry();

struct CommandRegistrar {
  explicit CommandRegistrar(Setup setup) { commandRegistry().push_back(std::move(setup)); }
};

// Parses the command line, runs the subcommand it names and returns the exit code (main's work,
// also callable in a test's own process).
int runCommandLine(int argc, char** argv);

// Set by SIGINT, SIGTERM and SIGHUP.
const std::atomic<bool>* interruptFlag();

// A Progress that honours interruptFlag(), drawing "label done/total" on stderr unless quiet.
Progress interruptibleProgress(bool quiet);

// Writes JSON (or text) to `output` atomically, or to standard output when output is empty or "-".
void emitJson(const nlohmann::json& json, const std::string& output);
void emitText(const std::string& text, const std::string& output);

// Commits the files of a run with several outputs: standard output is written and checked first,
// then every file is renamed into place, so a failure of either leaves no file behind.
void commitOutputs(OutputTransaction& files);

// Checks the output files of a run once its inputs are read (so an output naming one is refused
// before the work, not after it): each can be written (checkOutputPath), none is named twice.
// Empty names and "-" (standard output) are skipped.
void checkOutputs(const std::vector<std::string>& outputs);

// An output file option: a file name that can be written (not empty, not a folder, a FIFO or a
// device, its folder exists); "-" means standard output when `stdoutAllowed`.
CLI::Validator outputFile(bool stdoutAllowed = true);

// Whole numbers from `minimum` up, refused with a plain message (CLI11's PositiveNumber quotes a
// range up to the largest double, and unsigned options would take "-1" as 2^64 - 1).
CLI::Validator wholeNumberAtLeast(long long minimum);

// Whole numbers in [minimum, maximum] with the same plain message.
CLI::Validator wholeNumberIn(long long minimum, long long maximum);

}  // namespace mvreid::cli

#define MVREID_CLI_CONCAT2(a, b) a##b
#define MVREID_CLI_CONCAT(a, b) MVREID_CLI_CONCAT2(a, b)
#define MVREID_CLI_COMMAND(fn) \
  static ::mvreid::cli::CommandRegistrar MVREID_CLI_CONCAT(mvreid_cli_registrar_, __LINE__){fn}
