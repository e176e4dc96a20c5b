#include "util/nesting.hpp"

#include <algorithm>
#include <cstddef>
#include <vector>

#include "util/error.hpp"

namespace mvreid {
namespace {

// Line and column (1-based) of byte `at`.
std::string position(const std::string& bytes, std::size_t at) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < at && i < bytes.size(); ++i) {
    if (bytes[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

[[noreturn]] void tooDeep(const std::string& bytes, std::size_t at, const std::string& file, const char* what) {
  throw Error(file, "", "",
              std::string(what) + " deeper than " + std::to_string(kMaxNestingDepth) + " levels at " + position(bytes, at) +
                  " (refused before parsing: no file of mvreid needs that)");
}

void checkNul(const std::string& bytes, const std::string& file) {
  const std::size_t nul = bytes.find('\0');
  if (nul != std::string::npos)
    throw Error(file, "", "", "holds a NUL byte at " + position(bytes, nul) + ": not a text file (or text with garbage after it)");
}

}  // namespace

void checkJsonText(const std::string& bytes, const std::string& file) {
  checkNul(bytes, file);
  int depth = 0;
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    const char c = bytes[i];
    if (c == '"') {
      for (++i; i < bytes.size() && bytes[i] != '"'; ++i)
        if (bytes[i] == '\\') ++i;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxNestingDepth) tooDeep(bytes, i, file, "nested");
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
}

void checkTomlText(const std::string& bytes, const std::string& file) {
  checkNul(bytes, file);
  std::string open;       // the arrays ('[') and inline tables ('{') a value has open
  int keyParts = 1;       // parts of the key (or header) being read
  bool inKey = true;      // reading a key: at a line's start outside values, or in an inline table
  bool inHeader = false;  // inside [table] or [[array of tables]]
  const std::size_t n = bytes.size();
  for (std::size_t i = 0; i < n; ++i) {
    const char c = bytes[i];
    if (c == '#') {
      while (i + 1 < n && bytes[i + 1] != '\n') ++i;
    } else if (c == '"' || c == '\'') {
      const bool triple = i + 2 < n && bytes[i + 1] == c && bytes[i + 2] == c;
      if (triple) {
        for (i += 3; i + 2 < n && !(bytes[i] == c && bytes[i + 1] == c && bytes[i + 2] == c); ++i)
          if (c == '"' && bytes[i] == '\\') ++i;
        i += 2;
      } else {
        for (++i; i < n && bytes[i] != c && bytes[i] != '\n'; ++i)
          if (c == '"' && bytes[i] == '\\') ++i;
      }
    } else if (c == '\n') {
      if (open.empty()) {
        inKey = true;
        inHeader = false;
        keyParts = 1;
      }
    } else if (inHeader || inKey) {
      if (c == '.') {
        if (++keyParts > kMaxNestingDepth) tooDeep(bytes, i, file, "a dotted key");
      } else if (c == '=' && !inHeader) {
        inKey = false;
      } else if (c == '[' && inKey && open.empty()) {
        inHeader = true;
        inKey = false;
      } else if (c == '}' && inKey && !open.empty()) {  // an empty inline table, or a trailing ','
        open.pop_back();
        inKey = false;
      }
    } else if (c == '[' || c == '{') {
      open.push_back(c);
      if (static_cast<int>(open.size()) > kMaxNestingDepth) tooDeep(bytes, i, file, "nested");
      if (c == '{') {
        inKey = true;
        keyParts = 1;
      }
    } else if (c == ']' || c == '}') {
      if (!open.empty()) open.pop_back();
    } else if (c == ',' && !open.empty() && open.back() == '{') {
      inKey = true;
      keyParts = 1;
    }
  }
}

void checkYamlText(const std::string& bytes, const std::string& file) {
  checkNul(bytes, file);
  const std::size_t n = bytes.size();
  std::vector<std::size_t> blocks;  // indentation of the open block levels
  int flow = 0;                      // open flow collections
  std::size_t scalarIndent = std::string::npos;  // a block scalar's ('|', '>') owner line's indentation
  std::size_t i = 0;
  while (i < n) {
    // A line: its indentation, then the block levels it opens.
    std::size_t lineEnd = bytes.find('\n', i);
    if (lineEnd == std::string::npos) lineEnd = n;
    std::size_t at = i;
    while (at < lineEnd && bytes[at] == ' ') ++at;
    const std::size_t indent = at - i;
    const bool blank = at == lineEnd || bytes[at] == '\r' || bytes[at] == '#';
    if (scalarIndent != std::string::npos && (blank || indent > scalarIndent)) {
      i = lineEnd + 1;  // the text of a block scalar
      continue;
    }
    scalarIndent = std::string::npos;
    if (!blank && flow == 0) {
      while (!blocks.empty() && blocks.back() >= indent) blocks.pop_back();
      blocks.push_back(indent);
      // "- - - x" opens a sequence per dash.
      while (at + 1 < lineEnd && bytes[at] == '-' && bytes[at + 1] == ' ') {
        for (at += 2; at < lineEnd && bytes[at] == ' '; ++at) {
        }
        blocks.push_back(at - i);
        if (blocks.size() > static_cast<std::size_t>(kMaxNestingDepth)) tooDeep(bytes, at, file, "nested");
      }
      if (blocks.size() > static_cast<std::size_t>(kMaxNestingDepth)) tooDeep(bytes, at, file, "nested");
    }
    // The rest of the line: quotes, comments and flow collections.
    char last = ' ';
    for (; at < lineEnd; ++at) {
      const char c = bytes[at];
      if (c == '#' && (at == i || bytes[at - 1] == ' ' || bytes[at - 1] == '\t')) break;
      if (c == '"' || c == '\'') {
        for (++at; at < n && bytes[at] != c; ++at)
          if (c == '"' && bytes[at] == '\\') ++at;
        if (at >= lineEnd) {  // a quoted scalar over several lines
          lineEnd = bytes.find('\n', std::min(at, n));
          if (lineEnd == std::string::npos) lineEnd = n;
        }
      } else if (c == '[' || c == '{') {
        if (++flow + static_cast<int>(blocks.size()) > kMaxNestingDepth) tooDeep(bytes, at, file, "nested");
      } else if ((c == ']' || c == '}') && flow > 0) {
        --flow;
      }
      if (c != ' ' && c != '\t' && c != '\r') last = c;
    }
    if (flow == 0 && (last == '|' || last == '>')) scalarIndent = indent;
    i = lineEnd + 1;
  }
}

}  // namespace mvreid
