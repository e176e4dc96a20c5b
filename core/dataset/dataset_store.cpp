#include "dataset/dataset_store.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <random>
#include <set>
#include <thread>

#include "util/file_io.hpp"
#include "util/temporary_file.hpp"

namespace mvreid {
namespace fs = std::filesystem;

namespace {

constexpr const char* kTemporaryMark = ".mvreid-tmp-";
constexpr std::size_t kMaxJournalBytes = std::size_t{1} << 20;

std::atomic<DatasetStore::CommitProbe> gProbe{nullptr};

void probe(const char* step, std::size_t applied) {
  if (const DatasetStore::CommitProbe p = gProbe.load()) p(step, applied);
}

std::string errnoText(int error) { return std::strerror(error); }

void syncFolder(const fs::path& folder) {
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

// A path relative to the dataset folder that stays inside it.
bool insideFolder(const fs::path& relative) {
  if (relative.empty() || relative.is_absolute()) return false;
  for (const fs::path& part : relative)
    if (part == ".." || part == ".") return false;
  return true;
}

fs::path temporaryFor(const fs::path& relative) {
  return relative.parent_path() / ("." + relative.filename().string() + kTemporaryMark + temporarySuffix());
}

struct JournalEntry {
  fs::path target;     // relative
  fs::path temporary;  // relative; empty: remove the target
};

// Puts the journal's files in place; each step can be repeated (a temporary already renamed is
// gone, a target already removed is missing), so a recovery that is itself killed is completed by
// the next one. Returns the number of entries it could not apply, with the first error.
std::pair<std::size_t, std::string> applyJournal(const fs::path& folder, const std::vector<JournalEntry>& entries) {
  std::size_t failed = 0;
  std::string firstError;
  std::set<fs::path> folders;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const JournalEntry& e = entries[i];
    const fs::path target = folder / e.target;
    folders.insert(target.parent_path());
    if (e.temporary.empty()) {
      if (::unlink(target.c_str()) != 0 && errno != ENOENT) {
        if (!failed++) firstError = target.string() + ": cannot remove: " + errnoText(errno);
      }
    } else {
      const fs::path temporary = folder / e.temporary;
      if (::rename(temporary.c_str(), target.c_str()) != 0 && errno != ENOENT) {
        if (!failed++) firstError = target.string() + ": cannot replace: " + errnoText(errno);
      }
    }
    probe("applied", i + 1);
  }
  for (const fs::path& f : folders) syncFolder(f);
  return {failed, firstError};
}

Json journalToJson(const std::vector<JournalEntry>& entries) {
  Json files = Json::array();
  for (const JournalEntry& e : entries) {
    Json f = {{"target", e.target.generic_string()}};
    if (e.temporary.empty()) {
      f["remove"] = true;
    } else {
      f["temporary"] = e.temporary.generic_string();
    }
    files.push_back(std::move(f));
  }
  return {{"schema", kDatasetJournalSchema}, {"version", 1}, {"pid", static_cast<long>(::getpid())}, {"files", files}};
}

std::vector<JournalEntry> journalFromJson(const Json& json, const std::string& file) {
  const JsonReader r(file);
  if (r.string(json, "schema") != kDatasetJournalSchema) r.fail("schema", "expected \"" + std::string(kDatasetJournalSchema) + "\"");
  if (r.integer(json, "version") != 1) r.fail("version", "expected 1");
  const Json& files = r.require(json, "files");
  if (!files.is_array()) r.fail("files", "expected an array");
  std::vector<JournalEntry> entries;
  for (std::size_t i = 0; i < files.size(); ++i) {
    const JsonReader fr = r.withItem("file " + std::to_string(i + 1));
    JournalEntry e;
    e.target = fs::path(fr.string(files[i], "target"));
    if (!insideFolder(e.target)) fr.fail("target", "not a path inside the dataset folder");
    if (!fr.boolean(files[i], "remove", false)) {
      e.temporary = fs::path(fr.string(files[i], "temporary"));
      if (!insideFolder(e.temporary) || e.temporary.parent_path() != e.target.parent_path() ||
          e.temporary.filename().string().find(kTemporaryMark) == std::string::npos)
        fr.fail("temporary", "not a temporary file beside its target");
    }
    entries.push_back(std::move(e));
  }
  return entries;
}

// Temporaries of an edit whose process died before its journal: the edit never happened.
void removeAbandonedTemporaries(const fs::path& folder, int depth) {
  DIR* dir = ::opendir(folder.c_str());
  if (!dir) return;
  std::vector<fs::path> subfolders;
  while (const dirent* entry = ::readdir(dir)) {
    const std::string name = entry->d_name;
    if (name == "." || name == "..") continue;
    if (name.find(kTemporaryMark) != std::string::npos) {
      if (processGone(temporaryOwner(name, kTemporaryMark))) ::unlink((folder / name).c_str());
      continue;
    }
    if (depth > 0 && entry->d_type == DT_DIR && name[0] != '.') subfolders.push_back(folder / name);
  }
  ::closedir(dir);
  for (const fs::path& sub : subfolders) removeAbandonedTemporaries(sub, depth - 1);
}

}  // namespace

FileVersion fileVersionOf(const std::string& bytes) {
  std::uint64_t h = 14695981039346656037ULL;
  for (const unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return {true, bytes.size(), h};
}

FileVersion currentFileVersion(const fs::path& path, std::size_t limit) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0 && errno == ENOENT) return {};
  return fileVersionOf(readFileBytesNotAnInput(path, limit));
}

StaleDataset::StaleDataset(std::string file, std::vector<fs::path> changed)
    : Error(std::move(file), "", "",
            "changed on disk since it was read (another process edited the dataset): the edit was not written over it"),
      changed_(std::move(changed)) {}

fs::path pathInDataset(const fs::path& folder, const fs::path& path) {
  const fs::path relative = path.is_absolute() == folder.is_absolute() ? path.lexically_normal().lexically_relative(folder.lexically_normal())
                                                                       : fs::path();
  if (!insideFolder(relative))
    throw Error(path.string(), "", "", "is not inside the dataset folder " + folder.string() + " (a dataset's files live in it)");
  return relative;
}

void DatasetStore::setCommitProbe(CommitProbe p) { gProbe.store(p); }

DatasetStore::DatasetStore(fs::path folder, double waitSeconds) : folder_(std::move(folder)) {
  if (folder_.empty()) folder_ = ".";
  std::error_code ec;
  if (!fs::is_directory(folder_, ec)) throw Error(folder_.string(), "", "", "not a dataset folder (does not exist)");
  lock(waitSeconds);
  try {
    recover();
  } catch (...) {
    ::close(lockFd_);
    throw;
  }
}

DatasetStore::~DatasetStore() {
  discard();
  if (lockFd_ >= 0) ::close(lockFd_);  // closing the descriptor releases the lock
}

void DatasetStore::lock(double waitSeconds) {
  using Clock = std::chrono::steady_clock;
  const fs::path path = folder_ / kDatasetLockFileName;
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(waitSeconds));
  std::minstd_rand jitter(static_cast<unsigned>(::getpid()));
  bool opened = false;
  for (;;) {
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) {
      const int err = errno;
      // While another process replaces the whole folder (a new import or demo over it), its
      // path is missing for a moment.
      if (err == ENOENT && opened && Clock::now() < deadline) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
        continue;
      }
      throw Error(folder_.string(), "", "", "cannot lock the dataset for an edit: " + errnoText(err) +
                                                (err == EROFS || err == EACCES ? " (the folder is read-only)" : ""));
    }
    opened = true;
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0) {
      // The lock is on the file we opened: if the folder was replaced meanwhile, it is not the
      // dataset's lock any more.
      struct stat held {}, now {};
      if (::fstat(fd, &held) == 0 && ::stat(path.c_str(), &now) == 0 && held.st_dev == now.st_dev &&
          held.st_ino == now.st_ino) {
        lockFd_ = fd;
        const std::string pid = std::to_string(::getpid()) + "\n";
        if (::ftruncate(fd, 0) == 0 && ::pwrite(fd, pid.data(), pid.size(), 0) < 0) {
          // The pid only makes another writer's message clearer.
        }
        return;
      }
      ::close(fd);
      continue;
    }
    const int err = errno;
    if (err != EWOULDBLOCK && err != EINTR) {
      ::close(fd);
      throw Error(folder_.string(), "", "", "cannot lock the dataset for an edit: " + errnoText(err));
    }
    if (Clock::now() >= deadline) {
      char text[32] = {};
      const ssize_t n = ::pread(fd, text, sizeof text - 1, 0);
      ::close(fd);
      const long holder = n > 0 ? std::atol(text) : 0;
      char waited[32];
      std::snprintf(waited, sizeof waited, "%g", waitSeconds);
      throw Error(folder_.string(), "", "",
                  "is being changed by another process" + (holder > 0 ? " (pid " + std::to_string(holder) + ")" : std::string()) +
                      "; waited " + waited + " s for it to finish: try again when it has");
    }
    ::close(fd);
    std::this_thread::sleep_for(std::chrono::microseconds(2000 + jitter() % 8000));
  }
}

void DatasetStore::recover() {
  const fs::path journal = folder_ / kDatasetJournalFileName;
  struct stat st {};
  if (::lstat(journal.c_str(), &st) == 0) {
    const std::vector<JournalEntry> entries =
        journalFromJson(parseJson(readFileBytesNotAnInput(journal, kMaxJournalBytes), journal.string()), journal.string());
    const auto [failed, error] = applyJournal(folder_, entries);
    if (failed) throw Error(journal.string(), "", "", "cannot complete the interrupted edit it records: " + error);
    if (::unlink(journal.c_str()) != 0 && errno != ENOENT)
      throw Error(journal.string(), "", "", "cannot remove the completed journal: " + errnoText(errno));
    syncFolder(folder_);
    recovered_ = true;
  }
  removeAbandonedTemporaries(folder_, 1);
}

void DatasetStore::write(const fs::path& relative, std::string bytes) {
  if (!insideFolder(relative)) throw Error(relative.string(), "", "", "is not a path inside the dataset folder");
  for (Change& c : changes_)
    if (c.relative == relative) {
      c.bytes = std::move(bytes);
      return;
    }
  changes_.push_back({relative, std::move(bytes), {}});
}

void DatasetStore::writeJson(const fs::path& relative, const Json& json, int indent) {
  write(relative, dumpJson(json, indent) + "\n");
}

void DatasetStore::remove(const fs::path& relative) {
  if (!insideFolder(relative)) throw Error(relative.string(), "", "", "is not a path inside the dataset folder");
  for (Change& c : changes_)
    if (c.relative == relative) {
      c.bytes.reset();
      return;
    }
  changes_.push_back({relative, std::nullopt, {}});
}

void DatasetStore::expect(const fs::path& relative, const FileVersion& expected) {
  if (!insideFolder(relative)) throw Error(relative.string(), "", "", "is not a path inside the dataset folder");
  expected_.emplace_back(relative, expected);
}

void DatasetStore::discard() noexcept {
  for (Change& c : changes_)
    if (!c.temporary.empty()) ::unlink((folder_ / c.temporary).c_str());
  changes_.clear();
  expected_.clear();
}

void DatasetStore::commit() {
  std::vector<fs::path> changed;
  for (const auto& [relative, version] : expected_)
    if (currentFileVersion(folder_ / relative) != version) changed.push_back(relative);
  if (!changed.empty()) {
    discard();
    const std::string first = (folder_ / changed.front()).string();
    throw StaleDataset(first, std::move(changed));
  }
  if (changes_.empty()) {
    expected_.clear();
    return;
  }
  std::vector<JournalEntry> entries;
  try {
    for (Change& c : changes_) {
      const fs::path target = folder_ / c.relative;
      struct stat st {};
      if (::lstat(target.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
        throw Error(target.string(), "", "", "is not a regular file: the dataset keeps its own files here, refusing to replace it");
      if (c.bytes) {
        std::error_code ec;
        if (c.relative.has_parent_path()) {
          fs::create_directories(folder_ / c.relative.parent_path(), ec);
          if (ec) throw Error((folder_ / c.relative.parent_path()).string(), "", "", "cannot create folder: " + ec.message());
        }
        const fs::path temporary = temporaryFor(c.relative);
        writeNewFileSynced(folder_ / temporary, *c.bytes, target.string());
        c.temporary = temporary;
      }
      entries.push_back({c.relative, c.temporary});
    }
    probe("staged", 0);
    // The commit point: once the journal is in place, the edit happens (here or at the next open).
    const fs::path journal = folder_ / kDatasetJournalFileName;
    const fs::path staged = folder_ / temporaryFor(kDatasetJournalFileName);
    writeNewFileSynced(staged, dumpJson(journalToJson(entries)) + "\n", journal.string());
    if (::rename(staged.c_str(), journal.c_str()) != 0) {
      const int err = errno;
      ::unlink(staged.c_str());
      throw Error(journal.string(), "", "", "cannot write: " + errnoText(err));
    }
    syncFolder(folder_);
  } catch (...) {
    discard();
    throw;
  }
  for (Change& c : changes_) c.temporary.clear();  // the journal owns them now
  changes_.clear();
  expected_.clear();
  probe("journal", 0);
  const auto [failed, error] = applyJournal(folder_, entries);
  if (failed)
    throw Error(folder_.string(), "", "",
                "the edit could not be completed (" + error + "); it is completed when the dataset is next opened");
  const fs::path journal = folder_ / kDatasetJournalFileName;
  ::unlink(journal.c_str());
  syncFolder(folder_);
  probe("done", entries.size());
}

}  // namespace mvreid
