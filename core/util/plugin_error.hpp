#pragma once
// The project's plugins report a failure across their C interface as text in the caller's
// buffer (error, error_size), cut to fit and always terminated.

#include <cstddef>
#include <cstring>

namespace mvreid {

inline void reportPluginError(const char* what, char* error, std::size_t size) {
  if (!error || size == 0) return;
  std::strncpy(error, what, size - 1);
  error[size - 1] = '\0';
}

}  // namespace mvreid
