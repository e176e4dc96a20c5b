#pragma once
// The one way a dataset folder is changed, by the CLI and the studio alike. A DatasetStore holds
// the dataset's lock (an OS file lock on `.mvreid-lock` in the folder) for one read-modify-write,
// so two processes never interleave their edits, and commits the several files of one edit as a
// transaction: each new file is written and synced beside its target, then a journal listing them
// is written (the commit point), then the files are renamed into place and the journal removed.
// A process killed before the journal changed nothing; one killed after it has its edit completed
// by the next store opened on the folder. A writer that read the files before taking the lock
// (the studio) names the versions it read: when the disk holds another, the commit is refused
// (StaleDataset), never written over.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "util/error.hpp"
#include "util/json_file.hpp"
#include "util/limits.hpp"

namespace mvreid {

inline constexpr const char* kDatasetLockFileName = ".mvreid-lock";
inline constexpr const char* kDatasetJournalFileName = ".mvreid-journal";
inline constexpr const char* kDatasetJournalSchema = "mvreid.journal";
// How long a writer waits for another process's edit of the same dataset before giving up.
inline constexpr double kDatasetLockWaitSeconds = 10.0;

// What a writer read of one file: compared under the lock before its edit is committed.
struct FileVersion {
  bool exists = false;
  std::uint64_t size = 0;
  std::uint64_t hash = 0;  // FNV-1a of the bytes
  bool operator==(const FileVersion&) const = default;
};
FileVersion fileVersionOf(const std::string& bytes);
// The version on disk now (a missing file is a version too: exists = false).
FileVersion currentFileVersion(const std::filesystem::path& path, std::size_t limit = kMaxTextFileBytes);

// An edit refused because a file changed on disk since the writer read it.
class StaleDataset : public Error {
public:
  StaleDataset(std::string file, std::vector<std::filesystem::path> changed);
  const std::vector<std::filesystem::path>& changed() const { return changed_; }  // relative paths

private:
  std::vector<std::filesystem::path> changed_;
};

class DatasetStore {
public:
  // Locks `folder` (an existing folder), waiting up to `waitSeconds` while another process holds
  // it (then an Error naming the dataset and the holder's pid), and completes an edit a killed
  // process left half-done (recovered() tells).
  explicit DatasetStore(std::filesystem::path folder, double waitSeconds = kDatasetLockWaitSeconds);
  ~DatasetStore();  // releases the lock; an uncommitted edit leaves nothing behind
  DatasetStore(const DatasetStore&) = delete;
  DatasetStore& operator=(const DatasetStore&) = delete;

  const std::filesystem::path& folder() const { return folder_; }
  bool recovered() const { return recovered_; }

  // The files of the edit, by path relative to the folder (subfolders are created). Nothing is
  // written before commit().
  void write(const std::filesystem::path& relative, std::string bytes);
  void writeJson(const std::filesystem::path& relative, const Json& json, int indent = 2);
  void remove(const std::filesystem::path& relative);
  // The commit requires `relative` to be still as `expected` (what the writer read before it
  // took the lock); otherwise it throws StaleDataset and changes nothing.
  void expect(const std::filesystem::path& relative, const FileVersion& expected);
  // All the files or none. Throws Error (nothing changed) for a file that cannot be written.
  void commit();
  bool pending() const { return !changes_.empty(); }

  // For the crash tests: called at each step of a commit ("staged", "journal", "applied",
  // "done") with the number of files applied so far.
  using CommitProbe = void (*)(const char* step, std::size_t applied);
  static void setCommitProbe(CommitProbe probe);

private:
  struct Change {
    std::filesystem::path relative;
    std::optional<std::string> bytes;  // nullopt: remove
    std::filesystem::path temporary;   // relative, once staged
  };
  void lock(double waitSeconds);
  void recover();
  void discard() noexcept;

  std::filesystem::path folder_;
  int lockFd_ = -1;
  bool recovered_ = false;
  std::vector<Change> changes_;
  std::vector<std::pair<std::filesystem::path, FileVersion>> expected_;
};

// The dataset's relative path of `path` (a file inside the folder), or an Error naming it.
std::filesystem::path pathInDataset(const std::filesystem::path& folder, const std::filesystem::path& path);

}  // namespace mvreid
