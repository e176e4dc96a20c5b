#pragma once
// Temporary files of atomic replacements: their names (which process left one behind), their
// synced writing, and the injected write failures of the fault tests (file_io.cpp has them).

#include <filesystem>
#include <string>

namespace mvreid {

// Creates `path` (which must not exist), writes the bytes and fsyncs them: the temporary file of
// an atomic replacement. On failure the file is removed and the Error names `shown` (the file the
// user asked for, not the temporary).
void writeNewFileSynced(const std::filesystem::path& path, const std::string& bytes, const std::string& shown);

// A unique suffix for temporary names: "<pid>-<random>" (the pid tells a later run whether the
// writer is still alive).
std::string temporarySuffix();
// The pid of a temporary name's suffix ("...-<pid>-<random>" after `prefix`), or 0.
long temporaryOwner(const std::string& name, const std::string& prefix);
// Whether the process `pid` is gone (so what it left behind can be removed).
bool processGone(long pid);

// Fault injection for the tests of every write of a run: with MVREID_FAIL_WRITE=N in the
// environment (or after failWriteAt(N)), the N-th write of file contents from then on (1-based;
// each file written above counts once) fails with ENOSPC, as on a full disk. 0 turns it off.
void failWriteAt(long n);
bool injectedWriteFailure();

}  // namespace mvreid
