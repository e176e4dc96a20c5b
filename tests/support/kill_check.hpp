#pragma once
// Checks shared by the kill tests (annotation store, studio): after a SIGKILL the annotation
// file must parse (never torn) and equal one of the states the test expects it may hold.

#include <signal.h>
#include <sys/types.h>
#include <sys/wait.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "dataset/annotations.hpp"

namespace mvreid::test {

struct SavedStateMatch {
  std::optional<std::size_t> index;  // which candidate the file equals
  std::string error;                 // why none: missing, torn (the parse error), other content
};

// Loads `file` and compares it with each candidate state (as the JSON the store writes).
inline SavedStateMatch matchSavedState(const std::filesystem::path& file, const std::vector<Annotations>& candidates) {
  SavedStateMatch m;
  if (!std::filesystem::exists(file)) {
    m.error = "no file";
    return m;
  }
  Annotations onDisk;
  try {
    onDisk = loadAnnotations(file);
  } catch (const std::exception& e) {
    m.error = std::string("torn file: ") + e.what();
    return m;
  }
  const Json text = annotationsToJson(onDisk);
  for (std::size_t i = 0; i < candidates.size(); ++i)
    if (annotationsToJson(candidates[i]) == text) {
      m.index = i;
      return m;
    }
  m.error = "the file equals none of the " + std::to_string(candidates.size()) + " expected states";
  return m;
}

// Removes the temporaries an atomic save of `file` may leave when killed (".<name>.tmp*"
// beside it); returns how many there were.
inline int removeSaveTemporaries(const std::filesystem::path& file) {
  const std::string prefix = "." + file.filename().string() + ".tmp";
  int n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(file.parent_path()))
    if (entry.path().filename().string().rfind(prefix, 0) == 0) {
      std::filesystem::remove(entry.path());
      ++n;
    }
  return n;
}

// SIGKILL and reap; true if the child died of that signal (not by itself).
inline bool killAndReap(pid_t pid) {
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
}

}  // namespace mvreid::test
