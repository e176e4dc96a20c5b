// mvreid fuse --track from the command line: options that do not apply are refused. The
// acceptance on real data (the Pose2Sim recording followed over its 100 frames) shares the
// Pose2Sim import in pose2sim_openpose_cli_test.cpp.

#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "support/test_support.hpp"

namespace mvreid {
namespace {
namespace fs = std::filesystem;

TEST(TrackingCli, OptionsThatDoNotApplyAreRefusedNamingTheFlag) {
  // Checked before the dataset is read: no dataset needed.
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--filter", "butterworth"}, "--filter: applies with --track only"},
      {{"--track", "--order", "2"}, "--order: applies with --filter butterworth only"},
      {{"--track", "--cutoff", "3"}, "--cutoff: applies with --filter butterworth only"},
      {{"--track", "--filter", "one-euro", "--cutoff", "3"}, "--cutoff: applies with --filter butterworth only"},
      {{"--track", "--filter", "butterworth", "--beta", "3"}, "--beta: applies with --filter one-euro only"},
      {{"--track", "--bone-tolerance", "0.02"}, "--bone-tolerance: applies with --bone-prior only"},
      {{"--track", "--filter", "kalman"}, "--filter: expected butterworth, one-euro or none"},
      {{"--track", "--max-gap", "-1"}, "--max-gap: expected 0 or more frame-sets"},
      {{"--track", "--filter", "one-euro", "--min-cutoff", "0"}, "--min-cutoff: expected a positive, finite cut-off"}};
  test::TempDir tmp;
  for (const auto& [flags, message] : cases) {
    std::vector<std::string> args = {"fuse", "--dataset", (tmp / "nowhere").string(), "--output", (tmp / "F.json").string()};
    args.insert(args.end(), flags.begin(), flags.end());
    const auto r = test::runCli(args);
    EXPECT_EQ(r.exitCode, 1) << flags.front();
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(tmp / "F.json"));
  }
}

}  // namespace
}  // namespace mvreid
