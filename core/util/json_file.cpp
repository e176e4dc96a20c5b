#include "util/json_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>

#include "util/error.hpp"

namespace mvreid {

std::string readFileBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path.string(), "", "", std::string("cannot open: ") + std::strerror(errno));
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

Json parseJson(const std::string& bytes, const std::string& file) {
  if (bytes.find_first_not_of(" \t\r\n") == std::string::npos) throw Error(file, "", "", "is empty");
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

Json readJsonFile(const std::filesystem::path& path) { return parseJson(readFileBytes(path), path.string()); }

void writeFileAtomic(const std::filesystem::path& path, const std::string& bytes) {
  namespace fs = std::filesystem;
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::random_device rd;
  const fs::path tmp = dir / ("." + path.filename().string() + ".tmp" + std::to_string(rd()));
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw Error(path.string(), "", "", std::string("cannot write: ") + std::strerror(errno));
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      ::unlink(tmp.c_str());
      throw Error(path.string(), "", "", std::string("cannot write: ") + std::strerror(err));
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw Error(path.string(), "", "", std::string("cannot write: ") + std::strerror(err));
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw Error(path.string(), "", "", std::string("cannot replace: ") + std::strerror(err));
  }
  // The rename itself must reach the disk too.
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

void writeJsonFileAtomic(const std::filesystem::path& path, const Json& json, int indent) {
  writeFileAtomic(path, json.dump(indent) + "\n");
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

static bool finiteNumber(const Json& v) { return v.is_number() && std::isfinite(v.get<double>()); }

double JsonReader::number(const Json& object, const std::string& field) const {
  const Json& v = require(object, field);
  if (!v.is_number()) fail(field, "expected a number");
  if (!finiteNumber(v)) fail(field, "not finite");
  return v.get<double>();
}

double JsonReader::number(const Json& object, const std::string& field, double fallback) const {
  if (!object.is_object() || !object.contains(field)) return fallback;
  return number(object, field);
}

int JsonReader::integer(const Json& object, const std::string& field) const {
  const Json& v = require(object, field);
  if (!v.is_number_integer()) fail(field, "expected an integer");
  return v.get<int>();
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
