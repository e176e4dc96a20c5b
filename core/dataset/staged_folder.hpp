#pragma once
// Writing a dataset folder all-or-nothing: everything goes into a hidden temporary sibling and
// is renamed into place by commit(). Destroyed without commit, the temporary folder is removed.

#include <filesystem>

namespace mvreid {

class StagedFolder {
public:
  // Throws Error if `target` exists and is neither empty nor a dataset folder (has dataset.json).
  explicit StagedFolder(std::filesystem::path target);
  ~StagedFolder();
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;

  const std::filesystem::path& path() const { return staging_; }  // write here
  const std::filesystem::path& target() const { return target_; }
  // Replaces `target` with the staged folder.
  void commit();

private:
  std::filesystem::path target_, staging_;
  bool committed_ = false;
};

}  // namespace mvreid
