#pragma once
// JSON files: reading with errors that name the file and the field, and atomic writing
// (file_io.hpp: temporary file, fsync, rename) so a kill never leaves a torn file.

#include <filesystem>
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "util/file_io.hpp"

namespace mvreid {

using Json = nlohmann::json;

// Parses a JSON file; throws Error naming the file (and line/column on syntax errors).
Json readJsonFile(const std::filesystem::path& path);
// Parses JSON text; `file` names the source in errors.
Json parseJson(const std::string& bytes, const std::string& file);

// Text of `json` (invalid UTF-8 in strings replaced, never an exception).
std::string dumpJson(const Json& json, int indent = 2);
void writeJsonFileAtomic(const std::filesystem::path& path, const Json& json, int indent = 2);

// Typed access to JSON fields with errors naming the file, item and field.
class JsonReader {
public:
  JsonReader(std::string file, std::string item = {}) : file_(std::move(file)), item_(std::move(item)) {}

  const Json& require(const Json& object, const std::string& field) const;
  double number(const Json& object, const std::string& field) const;
  double number(const Json& object, const std::string& field, double fallback) const;
  int integer(const Json& object, const std::string& field) const;
  std::string string(const Json& object, const std::string& field) const;
  // Optional fields: the fallback when absent (or null), else checked as the required ones.
  int integer(const Json& object, const std::string& field, int fallback) const;
  std::string string(const Json& object, const std::string& field, const std::string& fallback) const;
  bool boolean(const Json& object, const std::string& field, bool fallback) const;
  std::uint64_t count(const Json& object, const std::string& field, std::uint64_t fallback) const;  // >= 0
  // A rows x cols matrix written as nested arrays [[...],[...]] or as a flat array of rows*cols.
  std::vector<double> matrix(const Json& object, const std::string& field, int rows, int cols) const;
  std::vector<double> vector(const Json& object, const std::string& field) const;

  [[noreturn]] void fail(const std::string& field, const std::string& message) const;
  JsonReader withItem(std::string item) const { return JsonReader(file_, std::move(item)); }
  const std::string& file() const { return file_; }

private:
  std::string file_, item_;
};

}  // namespace mvreid
