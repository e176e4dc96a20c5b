#pragma once
// Errors of mvreid: what went wrong, where (file, item, field) and what was expected.
// The drivers (CLI, studio) print what() as the one message the user sees.

#include <stdexcept>
#include <string>

namespace mvreid {

class Error : public std::runtime_error {
public:
  // file: the input file (may be empty); item: e.g. `camera "cam2"` (may be empty);
  // field: the offending field (may be empty); message: what is wrong / expected.
  Error(std::string file, std::string item, std::string field, std::string message);
  explicit Error(std::string message);

  const std::string& file() const { return file_; }
  const std::string& item() const { return item_; }
  const std::string& field() const { return field_; }
  const std::string& reason() const { return reason_; }

  // The same error, attributed to a file (keeps item and field).
  Error inFile(const std::string& file) const;

private:
  std::string file_, item_, field_, reason_;
};

// Thrown when a long operation sees its cancel flag.
class Cancelled : public std::runtime_error {
public:
  Cancelled() : std::runtime_error("cancelled") {}
};

}  // namespace mvreid
