#pragma once
// The project's plugins report a failure across their C interface as text in the caller's
// buffer (error, error_size), cut to fit and always terminated.

#include <cstddef>
#include <cstring>
#include <exception>

namespace mvreid {

inline void reportPluginError(const char* what, char* error, std::size_t size) {
  if (!error || size == 0) return;
  std::strncpy(error, what, size - 1);
  error[size - 1] = '\0';
}

// Runs `f` (a plugin function's body, returning 1 or 0) so that no exception crosses the C
// interface: one becomes 0 with its text in the caller's buffer.
template <typename F>
int guardPluginCall(char* error, std::size_t size, F&& f) {
  try {
    return f();
  } catch (const std::exception& e) {
    reportPluginError(e.what(), error, size);
  } catch (...) {
    reportPluginError("unknown error", error, size);
  }
  return 0;
}

}  // namespace mvreid
