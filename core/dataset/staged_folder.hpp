#pragma once
// Writing a dataset folder all-or-nothing: everything goes into a hidden temporary sibling and
// is renamed into place by commit(). Destroyed without commit (an error, a cancel, the CLI's
// SIGINT/SIGTERM, which cancel), the temporary folder is removed; one left by a killed process
// is removed by the next StagedFolder of the same target.

#include <filesystem>
#include <string>
#include <vector>

#include "util/progress.hpp"

namespace mvreid {

class StagedFolder {
public:
  // Throws Error if `target` exists and is neither empty nor a dataset folder (has dataset.json),
  // or if it is, or holds, one of `inputs` (or an input of the run, see protectInputs):
  // replacing it would destroy what the new dataset is made from.
  explicit StagedFolder(std::filesystem::path target, const std::vector<std::filesystem::path>& inputs = {});
  ~StagedFolder();
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;

  const std::filesystem::path& path() const { return staging_; }  // write here
  const std::filesystem::path& target() const { return target_; }
  // `p` as the user will see it: a path inside the staging folder named inside the target.
  std::string shown(const std::string& p) const;
  // Replaces `target` with the staged folder, unless `progress` was cancelled meanwhile (a signal
  // after the last piece of work still keeps the previous folder: Cancelled).
  void commit(const Progress& progress = {});

private:
  std::filesystem::path target_, staging_;
  bool committed_ = false;
};

}  // namespace mvreid
