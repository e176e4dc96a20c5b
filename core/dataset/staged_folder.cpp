#include "dataset/staged_folder.hpp"

#include <random>

#include "dataset/dataset.hpp"
#include "util/error.hpp"

namespace mvreid {
namespace fs = std::filesystem;

StagedFolder::StagedFolder(fs::path target) : target_(std::move(target)) {
  std::error_code ec;
  if (target_.filename().empty()) target_ = target_.parent_path();  // "out/" -> "out"
  if (fs::exists(target_, ec)) {
    if (!fs::is_directory(target_, ec)) throw Error(target_.string(), "", "", "exists and is not a folder");
    const bool empty = fs::is_empty(target_, ec);
    if (!empty && !fs::exists(target_ / kDatasetFileName, ec))
      throw Error(target_.string(), "", "",
                  "exists, is not empty and is not a dataset folder: refusing to replace it");
  }
  const fs::path parent = target_.has_parent_path() ? target_.parent_path() : fs::path(".");
  fs::create_directories(parent, ec);
  if (ec) throw Error(parent.string(), "", "", "cannot create folder: " + ec.message());
  std::random_device rd;
  staging_ = parent / ("." + target_.filename().string() + ".partial-" + std::to_string(rd()));
  fs::create_directories(staging_, ec);
  if (ec) throw Error(staging_.string(), "", "", "cannot create folder: " + ec.message());
}

StagedFolder::~StagedFolder() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

void StagedFolder::commit() {
  std::error_code ec;
  fs::path old;
  if (fs::exists(target_, ec)) {
    // Move the previous dataset aside first so a failure keeps one complete version.
    std::random_device rd;
    old = target_.parent_path() / ("." + target_.filename().string() + ".old-" + std::to_string(rd()));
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
