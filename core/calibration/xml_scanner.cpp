#include "calibration/xml_scanner.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>

#include "util/error.hpp"

namespace mvreid {

bool XmlElement::has(const std::string& key) const {
  for (const auto& [k, v] : attributes)
    if (k == key) return true;
  return false;
}

std::string XmlElement::attribute(const std::string& key) const {
  for (const auto& [k, v] : attributes)
    if (k == key) return v;
  return {};
}

double XmlElement::number(const std::string& key, const std::string& file, const std::string& item) const {
  if (!has(key)) throw Error(file, item, name + "." + key, "missing");
  const std::string v = attribute(key);
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  if (v.empty() || end != v.c_str() + v.size()) throw Error(file, item, name + "." + key, "expected a number, got \"" + v + "\"");
  if (!std::isfinite(x)) throw Error(file, item, name + "." + key, "not finite");
  return x;
}

namespace {
std::string unescape(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '&') {
      out += s[i];
      continue;
    }
    static const std::pair<const char*, char> entities[] = {{"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}};
    bool matched = false;
    for (const auto& [e, c] : entities) {
      const std::string es(e);
      if (s.compare(i, es.size(), es) == 0) {
        out += c;
        i += es.size() - 1;
        matched = true;
        break;
      }
    }
    if (!matched) out += '&';
  }
  return out;
}
}  // namespace

std::vector<XmlElement> scanXmlElements(const std::string& text, const std::string& file) {
  std::vector<XmlElement> out;
  int line = 1;
  std::size_t i = 0;
  const std::size_t n = text.size();
  auto fail = [&](const std::string& why) { throw Error(file, "", "line " + std::to_string(line), why); };
  auto advance = [&](std::size_t to) {
    for (; i < to && i < n; ++i)
      if (text[i] == '\n') ++line;
  };
  while (i < n) {
    const std::size_t lt = text.find('<', i);
    if (lt == std::string::npos) break;
    advance(lt);
    if (text.compare(i, 4, "<!--") == 0) {
      const std::size_t end = text.find("-->", i);
      if (end == std::string::npos) fail("unterminated comment");
      advance(end + 3);
      continue;
    }
    if (text.compare(i, 2, "<?") == 0 || text.compare(i, 2, "<!") == 0) {
      const std::size_t end = text.find('>', i);
      if (end == std::string::npos) fail("unterminated declaration");
      advance(end + 1);
      continue;
    }
    XmlElement e;
    e.line = line;
    ++i;
    if (i < n && text[i] == '/') {
      e.closing = true;
      ++i;
    }
    const std::size_t nameStart = i;
    while (i < n && (std::isalnum(static_cast<unsigned char>(text[i])) || text[i] == '_' || text[i] == '-' || text[i] == ':' || text[i] == '.')) ++i;
    e.name = text.substr(nameStart, i - nameStart);
    if (e.name.empty()) fail("malformed tag");
    for (;;) {
      while (i < n && std::isspace(static_cast<unsigned char>(text[i]))) advance(i + 1);
      if (i >= n) fail("unterminated tag <" + e.name + ">");
      if (text[i] == '>') {
        ++i;
        break;
      }
      if (text[i] == '/') {
        if (i + 1 >= n || text[i + 1] != '>') fail("malformed tag <" + e.name + ">");
        e.selfClosing = true;
        i += 2;
        break;
      }
      const std::size_t keyStart = i;
      while (i < n && text[i] != '=' && text[i] != '>' && !std::isspace(static_cast<unsigned char>(text[i]))) ++i;
      const std::string key = text.substr(keyStart, i - keyStart);
      while (i < n && std::isspace(static_cast<unsigned char>(text[i]))) advance(i + 1);
      if (i >= n || text[i] != '=') fail("attribute \"" + key + "\" of <" + e.name + "> has no value");
      ++i;
      while (i < n && std::isspace(static_cast<unsigned char>(text[i]))) advance(i + 1);
      if (i >= n || (text[i] != '"' && text[i] != '\'')) fail("attribute \"" + key + "\" of <" + e.name + "> is not quoted");
      const char quote = text[i++];
      const std::size_t end = text.find(quote, i);
      if (end == std::string::npos) fail("unterminated attribute \"" + key + "\"");
      e.attributes.emplace_back(key, unescape(text.substr(i, end - i)));
      advance(end + 1);
    }
    out.push_back(std::move(e));
  }
  // Tags must nest: an unbalanced file is truncated or broken.
  std::vector<std::string> stack;
  for (const auto& e : out) {
    if (e.selfClosing) continue;
    if (!e.closing) {
      stack.push_back(e.name);
    } else {
      if (stack.empty() || stack.back() != e.name)
        throw Error(file, "", "line " + std::to_string(e.line), "closing tag </" + e.name + "> does not match");
      stack.pop_back();
    }
  }
  if (!stack.empty()) throw Error(file, "", "", "element <" + stack.back() + "> is never closed (truncated file?)");
  return out;
}

}  // namespace mvreid
