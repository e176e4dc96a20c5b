// One declaration of an option (tests/support/test_option.hpp) and nothing else: `mvreid fuse`
// offers it in --help, takes it, checks its range naming its flag, and the results file records
// it. The command line runs in this process, where the test declared the option.

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fcntl.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "cli/command.hpp"
#include "support/test_option.hpp"
#include "support/test_support.hpp"
#include "util/json_file.hpp"

namespace mvreid {
namespace {

namespace fs = std::filesystem;

struct CliRun {
  int code = 0;
  std::string out, err;
};

// runCommandLine with standard output and error caught in files.
CliRun runHere(const fs::path& dir, std::vector<std::string> args) {
  args.insert(args.begin(), "mvreid");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const fs::path out = dir / "out.txt", err = dir / "err.txt";
  std::fflush(stdout);
  std::fflush(stderr);
  const int savedOut = ::dup(1), savedErr = ::dup(2);
  const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  ::dup2(o, 1);
  ::dup2(e, 2);
  CliRun r;
  r.code = cli::runCommandLine(static_cast<int>(args.size()), argv.data());
  std::fflush(stdout);
  std::fflush(stderr);
  ::dup2(savedOut, 1);
  ::dup2(savedErr, 2);
  for (int fd : {o, e, savedOut, savedErr}) ::close(fd);
  const auto read = [](const fs::path& p) {
    std::ifstream f(p);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
  };
  r.out = read(out);
  r.err = read(err);
  return r;
}

TEST(OptionDeclaration, ReachesTheCommandLineAndTheResults) {
  test::declareTestMargin();
  test::TempDir tmp;
  const auto demo = test::runCli({"demo", "--output", (tmp / "demo").string(), "--framesets", "2", "--quiet"});
  ASSERT_EQ(demo.exitCode, 0) << demo.err;

  const CliRun help = runHere(tmp.path(), {"fuse", "--help"});
  EXPECT_EQ(help.code, 0) << help.err;
  EXPECT_NE(help.out.find("--test-margin"), std::string::npos) << help.out;
  EXPECT_NE(help.out.find("A margin that only a test declares (m); a number in [0, 5]"), std::string::npos) << help.out;

  const CliRun refused =
      runHere(tmp.path(), {"fuse", "--dataset", (tmp / "demo").string(), "--test-margin", "7", "--output",
                           (tmp / "refused.json").string(), "--quiet"});
  EXPECT_EQ(refused.code, 1);
  EXPECT_NE(refused.err.find("--test-margin: expected a number in [0, 5] but got 7"), std::string::npos) << refused.err;

  const fs::path results = tmp / "r.json";
  const CliRun fused = runHere(tmp.path(), {"fuse", "--dataset", (tmp / "demo").string(), "--method", "best",
                                         "--test-margin", "0.75", "--output", results.string(), "--quiet"});
  ASSERT_EQ(fused.code, 0) << fused.err;
  const Json j = readJsonFile(results);
  EXPECT_EQ(j["fusion"]["test_margin"], 0.75);
  EXPECT_EQ(j["fusion"]["method"], "best");
}

}  // namespace
}  // namespace mvreid
