#pragma once
// Bounded nesting of structured text, checked by a scan before the parser sees it (the JSON and
// TOML libraries recurse once per level: a 2 MB file nested 10^6 deep would overflow the stack).

#include <string>

namespace mvreid {

// Nesting of JSON, TOML and YAML (arrays and objects or tables inside each other, and the parts of one
// dotted TOML key): no file mvreid reads needs more than a dozen levels, and the parsers recurse
// per level, so deeper text is refused before it is parsed (README "Limits").
inline constexpr int kMaxNestingDepth = 64;

// Throws Error naming `file` and the line and column where the JSON text goes deeper than
// kMaxNestingDepth, or holds a NUL byte (not text: a parser would stop there or read garbage
// after it as the rest of the document).
void checkJsonText(const std::string& bytes, const std::string& file);

// The same for TOML: nested arrays and inline tables, and the parts of a dotted key or table
// header ("a.b.c" is three levels).
void checkTomlText(const std::string& bytes, const std::string& file);

// The same for YAML (OpenCV's FileStorage recurses per level too): flow collections ('[', '{')
// and block levels (deeper indentation, and each "- " of a sequence nested on one line).
void checkYamlText(const std::string& bytes, const std::string& file);

}  // namespace mvreid
