#pragma once
// Shared test helpers: where the real data is, temporary folders, running the CLI.

#include <cstdlib>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace mvreid::test {

// Root of the shared real data: $MVREID_SHARED, else the configured ../shared.
std::filesystem::path sharedRoot();
// True when CI demands the shared data (MVREID_REQUIRE_SHARED=1).
bool sharedRequired();
// Path of a file under the shared root, or empty if it does not exist.
std::filesystem::path sharedFile(const std::string& relative);
// True in the sanitizer build (or with MVREID_LEAN_TESTS=1, to try it in release): there the parts
// detector costs 20-30 times more, so tests that run it over many real images use a subset; the
// release build runs the whole sets.
bool leanRealDataTests();

// A fresh temporary folder removed at destruction.
class TempDir {
public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

private:
  std::filesystem::path path_;
};

// Sets an environment variable for the children started in a scope.
class ScopedEnvironment {
public:
  ScopedEnvironment(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    ::setenv(name, value.c_str(), 1);
  }
  ~ScopedEnvironment() { old_ ? ::setenv(name_, old_->c_str(), 1) : ::unsetenv(name_); }
  ScopedEnvironment(const ScopedEnvironment&) = delete;
  ScopedEnvironment& operator=(const ScopedEnvironment&) = delete;

private:
  const char* name_;
  std::optional<std::string> old_;
};

struct CommandResult {
  int exitCode = -1;
  std::string out;
  std::string err;
  long peakKilobytes = 0;  // the child's peak resident memory
};
// The message of the mvreid::Error that `f` throws, or "(no error)".
std::string errorText(const std::function<void()>& f);

// Runs the mvreid CLI with arguments (no shell), capturing stdout and stderr.
CommandResult runCli(const std::vector<std::string>& args);
// Runs another program (an absolute path) the same way, e.g. mpirun.
CommandResult runProgram(const std::filesystem::path& program, const std::vector<std::string>& args);
std::filesystem::path cliPath();
std::filesystem::path sourceDir();

}  // namespace mvreid::test

// Yields the path of a shared file, or skips the test (fails it when the shared data is required).
#define MVREID_SHARED_FILE(var, relative)                                                        \
  const std::filesystem::path var = ::mvreid::test::sharedFile(relative);                        \
  if (var.empty()) {                                                                             \
    if (::mvreid::test::sharedRequired()) {                                                      \
      FAIL() << "shared data missing (MVREID_REQUIRE_SHARED=1): " << (relative);                 \
    } else {                                                                                     \
      GTEST_SKIP() << "shared data not found: " << (relative);                                   \
    }                                                                                            \
  }
