#include "util/json_file.hpp"

#include <cmath>
#include <cstdint>

#include "util/error.hpp"
#include "util/nesting.hpp"

namespace mvreid {

Json parseJson(const std::string& bytes, const std::string& file) {
  if (bytes.find_first_not_of(" \t\r\n") == std::string::npos) throw Error(file, "", "", "is empty");
  checkJsonText(bytes, file);
  try {
    return Json::parse(bytes);
  } catch (const Json::parse_error& e) {
    // nlohmann reports a byte offset; turn it into line:column for people.
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i + 1 < e.byte && i < bytes.size(); ++i) {
      if (bytes[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    const bool truncated = e.byte >= bytes.size();
    throw Error(file, "", "",
                std::string("not valid JSON at line ") + std::to_string(line) + ", column " + std::to_string(column) +
                    (truncated ? " (truncated file?)" : ""));
  } catch (const Json::exception& e) {
    // Numbers beyond double range and similar: not a syntax error but still unreadable.
    std::string what = e.what();
    const auto bracket = what.find("] ");
    throw Error(file, "", "", "not valid JSON: " + (bracket == std::string::npos ? what : what.substr(bracket + 2)));
  }
}

std::string dumpJson(const Json& json, int indent) {
  // Strings from other files (a camera name in a YAML calibration) need not be valid UTF-8;
  // they are written with U+FFFD in place of the broken bytes instead of failing the write.
  return json.dump(indent, ' ', false, Json::error_handler_t::replace);
}

Json readJsonFile(const std::filesystem::path& path) { return parseJson(readFileBytes(path), path.string()); }

void writeJsonFileAtomic(const std::filesystem::path& path, const Json& json, int indent) {
  writeFileAtomic(path, dumpJson(json, indent) + "\n");
}

void JsonReader::fail(const std::string& field, const std::string& message) const {
  throw Error(file_, item_, field, message);
}

const Json& JsonReader::require(const Json& object, const std::string& field) const {
  if (!object.is_object()) fail(field, "expected an object holding this field");
  auto it = object.find(field);
  if (it == object.end()) fail(field, "missing");
  return *it;
}

static bool absent(const Json& object, const std::string& field) {
  return !object.is_object() || !object.contains(field) || object[field].is_null();
}

static bool finiteNumber(const Json& v) { return v.is_number() && std::isfinite(v.get<double>()); }

double JsonReader::number(const Json& object, const std::string& field) const {
  const Json& v = require(object, field);
  if (!v.is_number()) fail(field, "expected a number");
  if (!finiteNumber(v)) fail(field, "not finite");
  return v.get<double>();
}

double JsonReader::number(const Json& object, const std::string& field, double fallback) const {
  if (absent(object, field)) return fallback;
  return number(object, field);
}

int JsonReader::integer(const Json& object, const std::string& field) const {
  const Json& v = require(object, field);
  if (!v.is_number_integer()) fail(field, "expected an integer");
  const bool fits = v.is_number_unsigned() ? v.get<std::uint64_t>() <= 2147483647u
                                           : v.get<std::int64_t>() >= -2147483647 - 1 && v.get<std::int64_t>() <= 2147483647;
  if (!fits) fail(field, "integer " + v.dump() + " is out of range");
  return v.get<int>();
}

int JsonReader::integer(const Json& object, const std::string& field, int fallback) const {
  return absent(object, field) ? fallback : integer(object, field);
}

std::string JsonReader::string(const Json& object, const std::string& field, const std::string& fallback) const {
  return absent(object, field) ? fallback : string(object, field);
}

bool JsonReader::boolean(const Json& object, const std::string& field, bool fallback) const {
  if (absent(object, field)) return fallback;
  const Json& v = object[field];
  if (!v.is_boolean()) fail(field, "expected true or false");
  return v.get<bool>();
}

std::uint64_t JsonReader::count(const Json& object, const std::string& field, std::uint64_t fallback) const {
  if (absent(object, field)) return fallback;
  const Json& v = object[field];
  if (!v.is_number_integer() || (!v.is_number_unsigned() && v.get<std::int64_t>() < 0))
    fail(field, "expected a whole number >= 0");
  return v.get<std::uint64_t>();
}

std::string JsonReader::string(const Json& object, const std::string& field) const {
  const Json& v = require(object, field);
  if (!v.is_string()) fail(field, "expected a string");
  return v.get<std::string>();
}

std::vector<double> JsonReader::vector(const Json& object, const std::string& field) const {
  const Json& v = require(object, field);
  std::vector<double> out;
  auto take = [&](const Json& x) {
    if (!x.is_number()) fail(field, "expected numbers");
    if (!finiteNumber(x)) fail(field, "holds a value that is not finite");
    out.push_back(x.get<double>());
  };
  if (v.is_number()) {
    take(v);
    return out;
  }
  if (!v.is_array()) fail(field, "expected an array of numbers");
  for (const Json& x : v) {
    if (x.is_array()) {
      for (const Json& y : x) take(y);
    } else {
      take(x);
    }
  }
  return out;
}

std::vector<double> JsonReader::matrix(const Json& object, const std::string& field, int rows, int cols) const {
  const Json& v = require(object, field);
  const std::string shape = std::to_string(rows) + "x" + std::to_string(cols);
  if (!v.is_array()) fail(field, "expected a " + shape + " matrix");
  bool nested = !v.empty() && v.front().is_array();
  if (nested) {
    if (static_cast<int>(v.size()) != rows) fail(field, "expected a " + shape + " matrix, got " + std::to_string(v.size()) + " rows");
    for (const Json& row : v) {
      if (!row.is_array() || static_cast<int>(row.size()) != cols)
        fail(field, "expected a " + shape + " matrix, a row has " + std::to_string(row.is_array() ? row.size() : 1) + " values");
    }
  } else if (static_cast<int>(v.size()) != rows * cols) {
    fail(field, "expected a " + shape + " matrix, got " + std::to_string(v.size()) + " values");
  }
  return vector(object, field);
}

}  // namespace mvreid
