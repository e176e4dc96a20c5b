#include "util/path_name.hpp"

#include <cstdio>

#include "util/error.hpp"

namespace mvreid {

std::string pathNameProblem(const std::string& name) {
  if (name.empty()) return "is empty";
  if (name == "." || name == "..") return "is \"" + name + "\"";
  if (name.size() > 255) return "is longer than 255 bytes";
  for (const char ch : name) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '/' || c == '\\') return std::string("holds a \"") + ch + "\"";
    if (c < 0x20 || c == 0x7F) {
      char code[8];
      std::snprintf(code, sizeof code, "0x%02X", c);
      return std::string("holds the control character ") + code;
    }
  }
  return {};
}

void checkPathName(const std::string& name, const std::string& file, const std::string& item,
                   const std::string& field) {
  const std::string problem = pathNameProblem(name);
  if (!problem.empty())
    throw Error(file, item, field, "\"" + name + "\" " + problem + ": it becomes a file or folder name, so it must be one plain name");
}

void checkRelativePath(const std::string& relative, const std::string& file, const std::string& item,
                       const std::string& field) {
  if (relative.empty()) throw Error(file, item, field, "empty path");
  if (relative.front() == '/') throw Error(file, item, field, "\"" + relative + "\" must be relative to the dataset folder");
  std::size_t begin = 0;
  while (begin <= relative.size()) {
    const std::size_t slash = relative.find('/', begin);
    const std::string part = relative.substr(begin, slash == std::string::npos ? std::string::npos : slash - begin);
    // "a//b" and "./a" are harmless spellings; ".." and control characters are not.
    if (!part.empty() && part != ".") {
      const std::string problem = pathNameProblem(part);
      if (!problem.empty())
        throw Error(file, item, field, "\"" + relative + "\" leaves the dataset folder or is no plain path (a component " + problem + ")");
    }
    if (slash == std::string::npos) break;
    begin = slash + 1;
  }
}

}  // namespace mvreid
