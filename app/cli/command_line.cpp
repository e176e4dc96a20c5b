// The command line of mvreid: subcommands register themselves (command.hpp); this file does for
// all of them what each would otherwise repeat (see command.hpp). main() is app/main.cpp.

#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <limits>
#include <new>
#include <sstream>
#include <system_error>

#include <opencv2/core/utility.hpp>

#include "cli/cli_options.hpp"
#include "cli/command.hpp"
#include "cli/mpi_work_sharing.hpp"
#include "cli/process_heap.hpp"
#include "util/error.hpp"
#include "util/json_file.hpp"

namespace mvreid::cli {
namespace {

std::atomic<bool> gInterrupted{false};
volatile std::sig_atomic_t gSignal = 0;

extern "C" void onSignal(int signal) {
  if (gInterrupted.load()) {
    // A second one: the user insists. (A staging folder left now is removed by the next run.)
    std::signal(signal, SIG_DFL);
    std::raise(signal);
    return;
  }
  gSignal = signal;
  gInterrupted.store(true);
}

// Standard output of the command, held until it has succeeded.
std::ostringstream& heldOutput() {
  static std::ostringstream held;
  return held;
}

// Writes what the command printed to the real standard output; a write error (a full disk, a
// closed descriptor) is an Error.
void releaseOutput() {
  std::cout.flush();
  const std::string text = heldOutput().str();
  heldOutput().str("");
  if (workSharing().rank() != 0) return;  // the job's output is rank 0's
  std::size_t written = 0;
  if (std::fflush(stdout) != 0 || std::ferror(stdout)) {
    throw Error("", "", "standard output", std::string("cannot write: ") + std::strerror(errno));
  }
  while (written < text.size()) {
    const ssize_t n = ::write(STDOUT_FILENO, text.data() + written, text.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw Error("", "", "standard output", std::string("cannot write: ") + std::strerror(errno));
    }
    written += static_cast<std::size_t>(n);
  }
  // A file or pipe that accepted the bytes may still refuse them when they reach the disk.
  if (::fsync(STDOUT_FILENO) != 0 && errno != EINVAL && errno != EROFS && errno != EBADF && errno != ENOTSUP)
    throw Error("", "", "standard output", std::string("cannot write: ") + std::strerror(errno));
}

std::string oneLine(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  return text;
}

int fail(const std::string& message, int code = 1) {
  heldOutput().str("");  // a failed run prints nothing on stdout
  const int rank = workSharing().rank();
  std::cerr << "mvreid: " << (rank ? "rank " + std::to_string(rank) + ": " : std::string()) << oneLine(message) << "\n";
  return code;
}

}  // namespace

std::vector<Setup>& commandRegistry() {
  static std::vector<Setup> registry;
  return registry;
}

const std::atomic<bool>* interruptFlag() {
  static const bool installed = [] {
    struct sigaction action {};
    action.sa_handler = onSignal;
    sigemptyset(&action.sa_mask);
    for (int s : {SIGINT, SIGTERM, SIGHUP}) ::sigaction(s, &action, nullptr);
    return true;
  }();
  (void)installed;
  return &gInterrupted;
}

Progress interruptibleProgress(bool quiet) {
  Progress p;
  p.cancel = interruptFlag();
  if (!quiet) {
    p.report = [](std::size_t done, std::size_t total, const std::string& label) {
      std::cerr << "\r" << label << " " << done << "/" << total << std::flush;
      if (done == total) std::cerr << "\n";
    };
  }
  return p;
}

void emitText(const std::string& text, const std::string& output) {
  if (output.empty() || output == "-") {
    std::cout << text;
  } else {
    if (gInterrupted.load()) throw Cancelled();  // a signal before the output replaces anything
    writeFileAtomic(output, text);
  }
}

void emitJson(const nlohmann::json& json, const std::string& output) { emitText(dumpJson(json) + "\n", output); }

void commitOutputs(OutputTransaction& files) {
  if (gInterrupted.load()) throw Cancelled();
  releaseOutput();
  files.commit();
}

void checkOutputs(const std::vector<std::string>& outputs) {
  std::vector<std::filesystem::path> seen;
  for (const std::string& output : outputs) {
    if (output.empty() || output == "-") continue;
    const std::filesystem::path target = std::filesystem::weakly_canonical(std::filesystem::absolute(checkOutputPath(output)));
    for (const auto& s : seen)
      if (s == target) throw Error(output, "", "", "is named twice as an output of this run");
    seen.push_back(target);
  }
}

CLI::Validator outputFile(bool stdoutAllowed) {
  return CLI::Validator(
      [stdoutAllowed](std::string& text) -> std::string {
        if (text.empty()) return "an empty file name";
        if (text == "-") return stdoutAllowed ? "" : "standard output (-) is not possible here: give a file";
        try {
          checkOutputPath(text);
        } catch (const Error& e) {
          return text + ": " + e.reason();
        }
        return "";
      },
      stdoutAllowed ? "FILE|-" : "FILE");
}

namespace {

std::string wholeNumberCheck(const std::string& text, long long minimum, long long maximum) {
  const char* begin = text.data();
  const char* end = begin + text.size();
  // Unsigned parsing for the non-negative ones, so 64-bit seeds fit.
  bool fits = false;
  if (!text.empty() && text[0] == '-') {
    long long value = 0;
    const auto [stop, error] = std::from_chars(begin, end, value);
    fits = error == std::errc() && stop == end && value >= minimum && value <= maximum;
  } else {
    unsigned long long value = 0;
    const auto [stop, error] = std::from_chars(begin, end, value);
    fits = error == std::errc() && stop == end && (minimum <= 0 || value >= static_cast<unsigned long long>(minimum)) &&
           (maximum < 0 ? false : value <= static_cast<unsigned long long>(maximum));
  }
  if (fits) return {};
  if (maximum == std::numeric_limits<long long>::max())
    return "expected a whole number >= " + std::to_string(minimum) + " but got \"" + text + "\"";
  return "expected a whole number from " + std::to_string(minimum) + " to " + std::to_string(maximum) + " but got \"" +
         text + "\"";
}

}  // namespace

CLI::Validator wholeNumberAtLeast(long long minimum) {
  return CLI::Validator(
      [minimum](std::string& text) { return wholeNumberCheck(text, minimum, std::numeric_limits<long long>::max()); },
      "INT>=" + std::to_string(minimum));
}

CLI::Validator wholeNumberIn(long long minimum, long long maximum) {
  return CLI::Validator([minimum, maximum](std::string& text) { return wholeNumberCheck(text, minimum, maximum); },
                        "INT in [" + std::to_string(minimum) + " - " + std::to_string(maximum) + "]");
}

}  // namespace mvreid::cli

int mvreid::cli::runCommandLine(int argc, char** argv) {
  using namespace mvreid;
  CLI::App app{"mvreid: people re-identification in calibrated multi-camera networks"};
  app.set_version_flag("--version", std::string("mvreid ") + MVREID_VERSION);
  app.require_subcommand(1);
  app.fallthrough(false);
  for (const auto& setup : cli::commandRegistry()) setup(app);
  protectInputs(true);
  // From the start, a signal only sets the flag: a command that never looks at it still ends
  // through its own clean-up (staged files removed), never half-way through a write.
  (void)cli::interruptFlag();
  std::streambuf* const terminal = std::cout.rdbuf(cli::heldOutput().rdbuf());
  struct Restore {
    std::streambuf* buffer;
    ~Restore() { std::cout.rdbuf(buffer); }
  } restore{terminal};
  int code = 0;
  try {
    try {
      app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
      code = app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
      code = app.exit(e);
    } catch (const CLI::CallForVersion& e) {
      code = app.exit(e);  // the exception carries the version text
    }
    cli::releaseOutput();
    return code;
  } catch (const CLI::ParseError& e) {
    // Every rank of a job parses the same command line: rank 0 says what is wrong with it.
    if (cli::workSharing().rank() != 0) return e.get_exit_code() > 0 && e.get_exit_code() < 128 ? e.get_exit_code() : 2;
    return cli::fail(e.what(), e.get_exit_code() > 0 && e.get_exit_code() < 128 ? e.get_exit_code() : 2);
  } catch (const Cancelled&) {
    const int signal = cli::gSignal ? static_cast<int>(cli::gSignal) : SIGINT;
    return cli::fail("cancelled", 128 + signal);
  } catch (const Error& e) {
    const CLI::App* ran = &app;  // the subcommand that ran: it knows the flags of the options
    while (!ran->get_subcommands().empty()) ran = ran->get_subcommands().front();
    return cli::fail(cli::withOptionFlag(e, *ran).what());
  } catch (const std::filesystem::filesystem_error& e) {
    // Every path the program handles goes through checked calls; this is the last net.
    return cli::fail((e.path1().empty() ? std::string() : e.path1().string() + ": ") + e.code().message());
  } catch (const std::bad_alloc&) {
    return cli::fail("out of memory: the input needs more than this machine can give (see the limits in the README)");
  } catch (const nlohmann::json::exception& e) {
    const std::string what = e.what();
    const auto bracket = what.find("] ");
    return cli::fail(bracket == std::string::npos ? what : what.substr(bracket + 2));
  } catch (const cv::Exception& e) {
    return cli::fail("OpenCV: " + e.err);
  } catch (const std::exception& e) {
    return cli::fail(e.what());
  }
}
