#pragma once
// A small scanner for attribute-style XML (Qualisys calibrations): a flat list of start,
// end and empty-element tags with their attributes. No DTDs, no entities beyond the five
// predefined ones; text content is ignored.

#include <string>
#include <utility>
#include <vector>

namespace mvreid {

struct XmlElement {
  std::string name;
  std::vector<std::pair<std::string, std::string>> attributes;
  bool closing = false;      // </name>
  bool selfClosing = false;  // <name ... />
  int line = 0;

  bool has(const std::string& key) const;
  std::string attribute(const std::string& key) const;  // empty if absent
  // The attribute as a finite number; throws Error(file, item, key, ...) otherwise.
  double number(const std::string& key, const std::string& file, const std::string& item) const;
};

// Throws Error naming the file and line for malformed markup.
std::vector<XmlElement> scanXmlElements(const std::string& text, const std::string& file);

}  // namespace mvreid
