#pragma once
// Files in and out, each checked in one place: reading is bounded (a FIFO or /dev/zero cannot
// grow memory without end), writing is atomic and only ever replaces a regular file, the outputs
// of one run are committed together, and a run never overwrites the files it reads.

#include <filesystem>
#include <string>
#include <vector>

#include "util/limits.hpp"

namespace mvreid {

// Reads a whole file (or a FIFO, such as the shell's <(...)) of at most `limit` bytes. A missing
// or unreadable file, a folder, or more bytes than the limit is an Error naming the file.
std::string readFileBytes(const std::filesystem::path& path, std::size_t limit = kMaxTextFileBytes);
// The same, without noting the file as an input of the run (protectInputs): for a file the run
// may rewrite after reading it, such as a cache entry it finds corrupt.
std::string readFileBytesNotAnInput(const std::filesystem::path& path, std::size_t limit = kMaxTextFileBytes);

// The file an output path would replace: the path itself when nothing is there yet, the file a
// symbolic link points to (the link stays). An Error naming the path for an empty path, a
// missing folder, a folder, a FIFO, a device, a socket, a dangling link, a read-only file, or an
// input of this run (protectInputs).
std::filesystem::path checkOutputPath(const std::filesystem::path& path);

// Writes bytes to `path` atomically (temporary file beside it, fsync, rename, fsync of the
// folder) after checkOutputPath: a kill or a full disk never leaves a torn or missing file.
void writeFileAtomic(const std::filesystem::path& path, const std::string& bytes);

// Writes bytes to a new file inside a folder that is itself committed as a whole (a
// StagedFolder): no temporary, no fsync, but every write checked.
void writeFileBytes(const std::filesystem::path& path, const std::string& bytes);

// The outputs of one run, committed together or not at all: stage() checks each target and
// writes its bytes to a synced temporary file beside it; commit() renames them all into place
// and, should one rename fail, puts the previous files back. Destroyed without commit, the
// temporary files are removed and no target was touched.
class OutputTransaction {
public:
  OutputTransaction() = default;
  ~OutputTransaction();
  OutputTransaction(const OutputTransaction&) = delete;
  OutputTransaction& operator=(const OutputTransaction&) = delete;

  void stage(const std::filesystem::path& path, const std::string& bytes);
  void commit();
  bool empty() const { return staged_.empty(); }

private:
  struct Staged {
    std::filesystem::path shown;      // as the user named it, for messages
    std::filesystem::path target;     // the file replaced (a link's target)
    std::filesystem::path temporary;
  };
  void discard() noexcept;
  std::vector<Staged> staged_;
};

// Protection of a run's inputs (the CLI turns it on; the studio edits its annotations in place).
// While on, every file read through readFileBytes, and every file noted here, is refused as an
// output by checkOutputPath, and a folder holding one is refused as an output folder.
void protectInputs(bool on);
// A file or folder this run reads or depends on (it need not exist yet: a dataset's
// annotations.json is protected before it is written by the studio).
void noteInput(const std::filesystem::path& path);
// Throws Error naming `output` when it is a noted input, or (`folder`) holds one.
void checkNotAnInput(const std::filesystem::path& output, bool folder = false);

// A byte count for messages: "512 bytes", "3.2 MB", "4.0 GB".
std::string formatByteCount(double bytes);

}  // namespace mvreid
