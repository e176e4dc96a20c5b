#include "dataset/staged_folder.hpp"

#include <unistd.h>

#include <cerrno>
#include <optional>
#include <random>

#include "dataset/dataset.hpp"
#include "dataset/dataset_store.hpp"
#include "util/error.hpp"
#include "util/file_io.hpp"
#include "util/temporary_file.hpp"

namespace mvreid {
namespace fs = std::filesystem;

namespace {

std::string partialPrefix(const fs::path& target) { return "." + target.filename().string() + ".partial-"; }

// Staging folders of this target whose process is gone (killed before it could clean up).
void removeAbandoned(const fs::path& parent, const fs::path& target) {
  const std::string prefix = partialPrefix(target);
  std::error_code ec;
  for (fs::directory_iterator it(parent, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(prefix, 0) != 0 || !processGone(temporaryOwner(name, prefix))) continue;
    std::error_code ignored;
    fs::remove_all(it->path(), ignored);
  }
}

}  // namespace

StagedFolder::StagedFolder(fs::path target, const std::vector<fs::path>& inputs) : target_(std::move(target)) {
  std::error_code ec;
  if (target_.empty()) throw Error("", "", "output", "an empty folder name");
  if (target_.filename().empty()) target_ = target_.parent_path();  // "out/" -> "out"
  if (target_.filename() == "." || target_.filename() == "..") {
    target_ = fs::absolute(target_, ec).lexically_normal();
    if (target_.filename().empty()) target_ = target_.parent_path();
  }
  if (target_.filename().empty())
    throw Error(target_.string(), "", "", "cannot be replaced by a dataset (choose a new folder)");
  const fs::file_status status = fs::symlink_status(target_, ec);
  if (fs::exists(status)) {
    if (!fs::is_directory(fs::status(target_, ec))) throw Error(target_.string(), "", "", "exists and is not a folder");
    const bool empty = fs::is_empty(target_, ec);
    if (ec) throw Error(target_.string(), "", "", "cannot read the folder: " + ec.message());
    if (!empty && !fs::exists(target_ / kDatasetFileName, ec))
      throw Error(target_.string(), "", "",
                  "exists, is not empty and is not a dataset folder: refusing to replace it");
  }
  // What the dataset is made from must not live inside the folder it replaces.
  const fs::path resolvedTarget = fs::weakly_canonical(fs::absolute(target_, ec), ec);
  for (const fs::path& input : inputs) {
    const fs::path resolved = fs::weakly_canonical(fs::absolute(input, ec), ec);
    const auto [t, i] = std::mismatch(resolvedTarget.begin(), resolvedTarget.end(), resolved.begin(), resolved.end());
    if (t == resolvedTarget.end())
      throw Error(target_.string(), "", "",
                  "holds " + input.string() + ", an input of this import: replacing the folder would destroy it "
                  "(choose another output folder)");
  }
  checkNotAnInput(target_, true);
  const fs::path parent = target_.has_parent_path() ? target_.parent_path() : fs::path(".");
  fs::create_directories(parent, ec);
  if (ec) throw Error(parent.string(), "", "", "cannot create folder: " + ec.message());
  removeAbandoned(parent, target_);
  std::random_device rd;
  staging_ = parent / (partialPrefix(target_) + std::to_string(::getpid()) + "-" + std::to_string(rd()));
  fs::create_directories(staging_, ec);
  if (ec) throw Error(parent.string(), "", "", "cannot create a folder to stage the dataset in: " + ec.message());
}

StagedFolder::~StagedFolder() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

std::string StagedFolder::shown(const std::string& p) const {
  const std::string staging = staging_.string();
  if (p.compare(0, staging.size(), staging) == 0) return target_.string() + p.substr(staging.size());
  return p;
}

void StagedFolder::commit(const Progress& progress) {
  progress.throwIfCancelled();
  std::error_code ec;
  fs::path old;
  // No other process edits the dataset while it is replaced (its waiting writers then find the
  // new folder), and nothing the new dataset would not hold is thrown away with the old one.
  std::optional<DatasetStore> store;
  if (fs::exists(target_ / kDatasetFileName, ec)) {
    store.emplace(target_);
    std::string lost;
    int count = 0;
    for (fs::directory_iterator it(target_, ec), end; !ec && it != end; it.increment(ec)) {
      const std::string name = it->path().filename().string();
      if (name == kDatasetLockFileName || name == kDatasetJournalFileName) continue;
      if (fs::exists(fs::symlink_status(staging_ / name))) continue;
      if (count++ < 4) lost += (lost.empty() ? "" : ", ") + name;
    }
    if (count > 4) lost += " and " + std::to_string(count - 4) + " more";
    if (count > 0)
      throw Error(target_.string(), "", "",
                  "holds " + lost + ", which the new dataset would not: refusing to replace it (move " +
                      (count > 1 ? "them" : "it") + " away or choose a new folder)");
  }
  if (fs::exists(fs::symlink_status(target_, ec))) {
    // Move the previous dataset aside first so a failure keeps one complete version.
    std::random_device rd;
    old = (target_.has_parent_path() ? target_.parent_path() : fs::path(".")) /
          ("." + target_.filename().string() + ".old-" + std::to_string(rd()));
    fs::rename(target_, old, ec);
    if (ec) throw Error(target_.string(), "", "", "cannot replace: " + ec.message());
  }
  fs::rename(staging_, target_, ec);
  if (ec) {
    std::error_code ignored;
    if (!old.empty()) fs::rename(old, target_, ignored);
    throw Error(target_.string(), "", "", "cannot move the new dataset into place: " + ec.message());
  }
  committed_ = true;
  if (!old.empty()) fs::remove_all(old, ec);
}

}  // namespace mvreid
