#include "support/test_support.hpp"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>

#include "util/error.hpp"

namespace mvreid::test {
namespace fs = std::filesystem;

fs::path sharedRoot() {
  if (const char* env = std::getenv("MVREID_SHARED"); env && *env) return env;
  return MVREID_DEFAULT_SHARED;
}

bool sharedRequired() {
  const char* env = std::getenv("MVREID_REQUIRE_SHARED");
  return env && std::string(env) == "1";
}

bool leanRealDataTests() {
#if defined(__SANITIZE_ADDRESS__)
  return true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  return true;
#endif
#endif
  const char* env = std::getenv("MVREID_LEAN_TESTS");
  return env && std::string(env) == "1";
}

fs::path sharedFile(const std::string& relative) {
  fs::path p = sharedRoot() / relative;
  std::error_code ec;
  return fs::exists(p, ec) ? p : fs::path();
}

TempDir::TempDir() {
  std::random_device rd;
  path_ = fs::temp_directory_path() / ("mvreid-test-" + std::to_string(::getpid()) + "-" + std::to_string(rd()));
  fs::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

fs::path cliPath() {
  if (const char* env = std::getenv("MVREID_CLI"); env && *env) return env;
  return MVREID_CLI_PATH;
}

fs::path sourceDir() { return MVREID_SOURCE_DIR; }

static std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string errorText(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

CommandResult runCli(const std::vector<std::string>& args) { return runProgram(cliPath(), args); }

CommandResult runProgram(const std::filesystem::path& program, const std::vector<std::string>& args) {
  TempDir tmp;
  const fs::path outPath = tmp / "stdout", errPath = tmp / "stderr";
  const std::string exe = program.string();
  pid_t pid = ::fork();
  if (pid == 0) {
    int out = ::open(outPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    int err = ::open(errPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    int in = ::open("/dev/null", O_RDONLY);
    ::dup2(out, 1);
    ::dup2(err, 2);
    ::dup2(in, 0);
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(exe.c_str()));
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(exe.c_str(), argv.data());
    ::_exit(127);
  }
  CommandResult r;
  int status = 0;
  struct rusage usage {};
  ::wait4(pid, &status, 0, &usage);
  r.peakKilobytes = usage.ru_maxrss;
  if (WIFEXITED(status)) {
    r.exitCode = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    r.exitCode = 128 + WTERMSIG(status);
  }
  r.out = slurp(outPath);
  r.err = slurp(errPath);
  return r;
}

}  // namespace mvreid::test
