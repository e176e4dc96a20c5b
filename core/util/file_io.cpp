#include "util/file_io.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <random>
#include <set>
#include <utility>

#include "util/error.hpp"
#include "util/temporary_file.hpp"

namespace mvreid {
namespace fs = std::filesystem;

namespace {

std::string errnoText(int error) { return std::strerror(error); }

// ------------------------------------------------------------------ inputs of this run

struct InputRegistry {
  std::mutex mutex;
  bool on = false;
  std::set<std::pair<dev_t, ino_t>> files;  // what existed when it was noted
  std::set<std::string> paths;              // absolute, symbolic links resolved where they exist
};

InputRegistry& registry() {
  static InputRegistry r;
  return r;
}

std::string resolvedPath(const fs::path& p) {
  std::error_code ec;
  fs::path abs = fs::absolute(p, ec);
  if (ec) abs = p;
  fs::path canonical = fs::weakly_canonical(abs, ec);
  return (ec ? abs.lexically_normal() : canonical).string();
}

bool isWithin(const std::string& path, const std::string& folder) {
  if (path.size() <= folder.size() || path.compare(0, folder.size(), folder) != 0) return path == folder;
  return folder.back() == '/' || path[folder.size()] == '/';
}

std::string randomSuffix() { return temporarySuffix(); }

// Writes all bytes to fd; errno on failure.
bool writeAll(int fd, const std::string& bytes) {
  if (injectedWriteFailure()) {
    errno = ENOSPC;
    return false;
  }
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    written += static_cast<std::size_t>(n);
  }
  return true;
}

void syncFolder(const fs::path& folder) {
  const int dfd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

fs::path folderOf(const fs::path& path) { return path.has_parent_path() ? path.parent_path() : fs::path("."); }

}  // namespace

std::string temporarySuffix() {
  static std::mutex mutex;
  static std::mt19937_64 generator{std::random_device{}()};
  std::lock_guard<std::mutex> lock(mutex);
  return std::to_string(::getpid()) + "-" + std::to_string(generator() % 1000000000ULL);
}

long temporaryOwner(const std::string& name, const std::string& prefix) {
  const std::size_t at = name.find(prefix);
  if (at == std::string::npos) return 0;
  long pid = 0;
  std::size_t i = at + prefix.size();
  const std::size_t start = i;
  for (; i < name.size() && name[i] >= '0' && name[i] <= '9' && i - start < 10; ++i) pid = pid * 10 + (name[i] - '0');
  if (i == start || i >= name.size() || name[i] != '-' || pid > 2147483647L) return 0;
  return pid;
}

bool processGone(long pid) { return pid > 0 && pid != ::getpid() && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH; }

namespace {
struct WriteFault {
  std::atomic<long> failAt{0}, writes{0};
  WriteFault() {
    if (const char* text = std::getenv("MVREID_FAIL_WRITE")) failAt = std::atol(text);
  }
};
WriteFault& writeFault() {
  static WriteFault fault;
  return fault;
}
}  // namespace

void failWriteAt(long n) {
  writeFault().writes = 0;
  writeFault().failAt = n;
}

bool injectedWriteFailure() {
  WriteFault& f = writeFault();
  return f.failAt.load() > 0 && ++f.writes == f.failAt.load();
}

void writeNewFileSynced(const fs::path& path, const std::string& bytes, const std::string& shown) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) throw Error(shown, "", "", "cannot write: " + errnoText(errno));
  const bool ok = writeAll(fd, bytes) && ::fsync(fd) == 0;
  const int err = errno;
  const bool closed = ::close(fd) == 0;
  if (!closed || !ok) {
    const int reported = ok ? errno : err;
    ::unlink(path.c_str());
    throw Error(shown, "", "", "cannot write: " + errnoText(reported));
  }
}

std::string formatByteCount(double bytes) {
  char buf[32];
  if (bytes < 1024) {
    std::snprintf(buf, sizeof buf, "%.0f bytes", bytes);
  } else if (bytes < 1024.0 * 1024) {
    std::snprintf(buf, sizeof buf, "%.1f KB", bytes / 1024);
  } else if (bytes < 1024.0 * 1024 * 1024) {
    std::snprintf(buf, sizeof buf, "%.1f MB", bytes / (1024.0 * 1024));
  } else {
    std::snprintf(buf, sizeof buf, "%.1f GB", bytes / (1024.0 * 1024 * 1024));
  }
  return buf;
}

void protectInputs(bool on) {
  InputRegistry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  r.on = on;
  if (!on) {
    r.files.clear();
    r.paths.clear();
  }
}

void noteInput(const fs::path& path) {
  InputRegistry& r = registry();
  {
    std::lock_guard<std::mutex> lock(r.mutex);
    if (!r.on) return;
  }
  struct stat st {};
  const bool exists = ::stat(path.c_str(), &st) == 0;
  const std::string resolved = resolvedPath(path);
  std::lock_guard<std::mutex> lock(r.mutex);
  if (exists) r.files.insert({st.st_dev, st.st_ino});
  r.paths.insert(resolved);
}

void checkNotAnInput(const fs::path& output, bool folder) {
  InputRegistry& r = registry();
  struct stat st {};
  const bool exists = ::stat(output.c_str(), &st) == 0;
  const std::string resolved = resolvedPath(output);
  std::lock_guard<std::mutex> lock(r.mutex);
  if (!r.on) return;
  const bool isInput = (exists && r.files.count({st.st_dev, st.st_ino})) || r.paths.count(resolved);
  if (isInput && !folder)
    throw Error(output.string(), "", "", "is an input of this run: refusing to overwrite it (choose another output)");
  if (!folder) return;
  for (const std::string& input : r.paths)
    if (isWithin(input, resolved))
      throw Error(output.string(), "", "",
                  "holds " + input + ", an input of this run: replacing the folder would destroy it (choose another output folder)");
}

std::string readFileBytesNotAnInput(const fs::path& path, std::size_t limit) {
  const std::string name = path.string();
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    const int err = errno;
    if (err == ENOENT) throw Error(name, "", "", "not found");
    throw Error(name, "", "", "cannot open: " + errnoText(err));
  }
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) throw Error(name, "", "", "cannot read: " + errnoText(errno));
  if (S_ISDIR(st.st_mode)) throw Error(name, "", "", "is a folder, expected a file");
  const std::string tooLarge = "is larger than " + formatByteCount(static_cast<double>(limit)) +
                               ", the most this program reads for such a file";
  if (S_ISREG(st.st_mode) && static_cast<std::uint64_t>(st.st_size) > limit)
    throw Error(name, "", "", "is " + formatByteCount(static_cast<double>(st.st_size)) + ", larger than " +
                                  formatByteCount(static_cast<double>(limit)) + ", the most this program reads for such a file");
  std::string bytes;
  if (S_ISREG(st.st_mode)) bytes.reserve(static_cast<std::size_t>(st.st_size));
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw Error(name, "", "", "cannot read: " + errnoText(errno));
    }
    if (n == 0) break;
    if (bytes.size() + static_cast<std::size_t>(n) > limit) throw Error(name, "", "", tooLarge);
    bytes.append(buffer, static_cast<std::size_t>(n));
  }
  return bytes;
}

std::string readFileBytes(const fs::path& path, std::size_t limit) {
  std::string bytes = readFileBytesNotAnInput(path, limit);
  noteInput(path);
  return bytes;
}

fs::path checkOutputPath(const fs::path& path) {
  if (path.empty()) throw Error("", "", "output", "an empty file name");
  const std::string name = path.string();
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) {
    const int err = errno;
    if (err != ENOENT) throw Error(name, "", "", "cannot write: " + errnoText(err));
    const fs::path folder = folderOf(path);
    struct stat dir {};
    if (::stat(folder.c_str(), &dir) != 0 || !S_ISDIR(dir.st_mode))
      throw Error(name, "", "", "cannot write: the folder " + folder.string() + " does not exist");
    checkNotAnInput(path);
    return path;
  }
  fs::path target = path;
  if (S_ISLNK(st.st_mode)) {
    std::error_code ec;
    target = fs::canonical(path, ec);
    if (ec || ::stat(path.c_str(), &st) != 0)
      throw Error(name, "", "", "is a symbolic link to a missing file: refusing to write through it");
  }
  if (S_ISDIR(st.st_mode)) throw Error(name, "", "", "is a folder, expected a file name");
  if (!S_ISREG(st.st_mode)) {
    const char* kind = S_ISFIFO(st.st_mode)  ? "a FIFO"
                       : S_ISCHR(st.st_mode) ? "a character device"
                       : S_ISBLK(st.st_mode) ? "a block device"
                       : S_ISSOCK(st.st_mode) ? "a socket"
                                              : "not a regular file";
    throw Error(name, "", "", std::string("is ") + kind +
                                  ", not a regular file: refusing to replace it (- writes to standard output)");
  }
  if (::access(target.c_str(), W_OK) != 0) throw Error(name, "", "", "is read-only: refusing to replace it");
  checkNotAnInput(path);
  if (target != path) checkNotAnInput(target);
  return target;
}

void writeFileAtomic(const fs::path& path, const std::string& bytes) {
  OutputTransaction transaction;
  transaction.stage(path, bytes);
  transaction.commit();
}

void writeFileBytes(const fs::path& path, const std::string& bytes) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw Error(path.string(), "", "", "cannot write: " + errnoText(errno));
  const bool ok = writeAll(fd, bytes);
  const int err = errno;
  if (::close(fd) != 0 || !ok) throw Error(path.string(), "", "", "cannot write: " + errnoText(ok ? errno : err));
}

OutputTransaction::~OutputTransaction() { discard(); }

void OutputTransaction::discard() noexcept {
  for (const Staged& s : staged_) ::unlink(s.temporary.c_str());
  staged_.clear();
}

namespace {

// Temporaries and backups of a transaction whose process was killed (".name.tmp-<pid>-<n>",
// ".name.old-<pid>-<n>"): removed once per folder and process, when a run writes there again.
void removeAbandonedTemporaries(const fs::path& folder) {
  static std::mutex mutex;
  static std::set<std::string> cleaned;
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (!cleaned.insert(resolvedPath(folder)).second) return;
  }
  std::error_code ec;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.empty() || name[0] != '.') continue;
    for (const char* mark : {".tmp-", ".old-"}) {
      if (processGone(temporaryOwner(name, mark))) {
        ::unlink(it->path().c_str());
        break;
      }
    }
  }
}

}  // namespace

void OutputTransaction::stage(const fs::path& path, const std::string& bytes) {
  const fs::path target = checkOutputPath(path);
  removeAbandonedTemporaries(folderOf(target));
  for (const Staged& s : staged_)
    if (resolvedPath(s.target) == resolvedPath(target))
      throw Error(path.string(), "", "", "is named twice as an output of this run");
  const fs::path tmp = folderOf(target) / ("." + target.filename().string() + ".tmp-" + randomSuffix());
  writeNewFileSynced(tmp, bytes, path.string());
  staged_.push_back({path, target, tmp});
}

void OutputTransaction::commit() {
  // With several files, each previous version is kept under a hard link until all are in place,
  // so a failed rename can put back what the earlier ones replaced.
  const bool keep = staged_.size() > 1;
  std::vector<fs::path> backups(staged_.size());
  std::vector<bool> existed(staged_.size(), false);
  for (std::size_t i = 0; i < staged_.size(); ++i) {
    const Staged& s = staged_[i];
    existed[i] = ::access(s.target.c_str(), F_OK) == 0;
    if (keep && existed[i]) {
      const fs::path backup = folderOf(s.target) / ("." + s.target.filename().string() + ".old-" + randomSuffix());
      if (::link(s.target.c_str(), backup.c_str()) == 0) backups[i] = backup;
    }
    if (::rename(s.temporary.c_str(), s.target.c_str()) != 0) {
      const int err = errno;
      for (std::size_t j = 0; j < i; ++j) {
        if (!backups[j].empty()) {
          ::rename(backups[j].c_str(), staged_[j].target.c_str());
          backups[j].clear();
        } else if (!existed[j]) {
          ::unlink(staged_[j].target.c_str());
        }
      }
      for (const fs::path& b : backups)
        if (!b.empty()) ::unlink(b.c_str());
      discard();
      throw Error(s.shown.string(), "", "", "cannot replace: " + errnoText(err));
    }
  }
  for (std::size_t i = 0; i < staged_.size(); ++i) {
    if (!backups[i].empty()) ::unlink(backups[i].c_str());
    syncFolder(folderOf(staged_[i].target));
  }
  staged_.clear();
}

}  // namespace mvreid
