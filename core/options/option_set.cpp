#include "options/option_set.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace mvreid {
namespace {

// Numbers as a user writes them: the shortest text that reads back the same ("320", "0.1").
std::string numberText(double v) {
  char text[32];
  const auto [end, ec] = std::to_chars(text, text + sizeof text, v);
  return ec == std::errc() ? std::string(text, end) : std::to_string(v);
}

std::string inQuotes(std::string_view text) {
  return "\"" + std::string(text) + "\"";
}

std::string trimmed(std::string_view text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(" \t");
  return std::string(text.substr(first, last - first + 1));
}

// A whole number and nothing else ("3O5" and "1.5" are not).
std::optional<long long> wholeNumber(std::string_view text) {
  const std::string t = trimmed(text);
  long long v = 0;
  const char* begin = t.data();
  if (!t.empty() && t[0] == '+') ++begin;
  const auto [end, ec] = std::from_chars(begin, t.data() + t.size(), v);
  if (ec != std::errc() || end != t.data() + t.size() || begin == t.data() + t.size()) return std::nullopt;
  return v;
}

// A finite number and nothing else.
std::optional<double> finiteNumber(std::string_view text) {
  const std::string t = trimmed(text);
  if (t.empty()) return std::nullopt;
  double v = 0.0;
  const char* begin = t.data();
  if (t[0] == '+') ++begin;
  const auto [end, ec] = std::from_chars(begin, t.data() + t.size(), v);
  if (ec != std::errc() || end != t.data() + t.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::string choiceList(const OptionInfo& option) {
  std::string out;
  for (std::size_t i = 0; i < option.choices.size(); ++i) {
    if (i) out += i + 1 == option.choices.size() ? " or " : ", ";
    out += option.choices[i].value;
  }
  return out;
}

bool inRange(const OptionInfo& option, double v) {
  return (!option.minimum || v >= *option.minimum) && (!option.maximum || v <= *option.maximum);
}

}  // namespace

namespace option_detail {
void wrongKind(const std::string& option) {
  throw Error("", "", option, "a value of another kind");
}
}  // namespace option_detail

OptionInfo option(std::string name, OptionKind kind, std::string group, std::string label, std::string help) {
  OptionInfo o;
  o.name = std::move(name);
  o.kind = kind;
  o.group = std::move(group);
  o.label = std::move(label);
  o.help = std::move(help);
  return o;
}

bool onByDefault(const OptionInfo& option) {
  return option.kind == OptionKind::Flag && std::holds_alternative<bool>(option.defaultValue) &&
         std::get<bool>(option.defaultValue);
}

std::string optionValueText(const OptionInfo&, const OptionValue& value) {
  struct Text {
    std::string operator()(std::monostate) const { return {}; }
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(long long i) const { return std::to_string(i); }
    std::string operator()(double d) const { return numberText(d); }
    std::string operator()(const std::string& s) const { return s; }
    std::string operator()(const std::vector<double>& v) const {
      std::string out;
      for (std::size_t i = 0; i < v.size(); ++i) out += (i ? "," : "") + numberText(v[i]);
      return out;
    }
  };
  return std::visit(Text{}, value);
}

OptionValue parseOptionValue(const OptionInfo& option, std::string_view text) {
  const auto fail = [&](const std::string& expected) -> OptionValue {
    throw Error("", "", option.name, "expected " + expected + " but got " + inQuotes(text));
  };
  if (option.mayBeUnset() && trimmed(text).empty()) return std::monostate{};
  switch (option.kind) {
    case OptionKind::Flag: {
      const std::string t = trimmed(text);
      if (t == "true" || t == "1" || t == "yes" || t == "on") return true;
      if (t == "false" || t == "0" || t == "no" || t == "off") return false;
      return fail("true or false");
    }
    case OptionKind::Integer:
      if (const auto v = wholeNumber(text)) return *v;
      return fail("a whole number");
    case OptionKind::Number:
      if (const auto v = finiteNumber(text)) return *v;
      return fail("a number");
    case OptionKind::Text:
    case OptionKind::Path:
      return std::string(text);
    case OptionKind::Choice:
      // Checked by the option's own parser (its words) and by checkOptionValue.
      return trimmed(text);
    case OptionKind::Numbers: {
      std::vector<double> values;
      std::string_view rest = text;
      while (true) {
        const auto comma = rest.find(',');
        const auto v = finiteNumber(rest.substr(0, comma));
        if (!v) return fail("numbers separated by commas");
        values.push_back(*v);
        if (comma == std::string_view::npos) break;
        rest = rest.substr(comma + 1);
      }
      return values;
    }
  }
  return fail("a value");
}

std::string optionRangeText(const OptionInfo& option) {
  const bool whole = option.kind == OptionKind::Integer;
  const auto n = [](double v) { return numberText(v); };
  if (option.minimum && option.maximum)
    return whole ? n(*option.minimum) + " to " + n(*option.maximum)
                 : "a number in [" + n(*option.minimum) + ", " + n(*option.maximum) + "]";
  if (option.minimum) return (whole ? "at least " : "a number of at least ") + n(*option.minimum);
  if (option.maximum) return (whole ? "at most " : "a number of at most ") + n(*option.maximum);
  return {};
}

void checkOptionValue(const OptionInfo& option, const OptionValue& value) {
  const auto outside = [&](const std::string& got) {
    throw Error("", "", option.name, "expected " + optionRangeText(option) + " but got " + got);
  };
  const auto kindIs = [&](bool ok) {
    if (!ok) throw Error("", "", option.name, "a value of another kind");
  };
  if (std::holds_alternative<std::monostate>(value)) {
    kindIs(option.mayBeUnset());
    return;
  }
  switch (option.kind) {
    case OptionKind::Flag:
      kindIs(std::holds_alternative<bool>(value));
      break;
    case OptionKind::Integer: {
      kindIs(std::holds_alternative<long long>(value));
      const long long v = std::get<long long>(value);
      if (!inRange(option, static_cast<double>(v))) outside(std::to_string(v));
      break;
    }
    case OptionKind::Number: {
      const double* d = std::get_if<double>(&value);
      const long long* i = std::get_if<long long>(&value);
      kindIs(d || i);
      const double v = d ? *d : static_cast<double>(*i);
      if (!std::isfinite(v)) throw Error("", "", option.name, "expected a finite number");
      if (!inRange(option, v)) outside(numberText(v));
      break;
    }
    case OptionKind::Numbers: {
      const auto* v = std::get_if<std::vector<double>>(&value);
      kindIs(v != nullptr);
      for (double x : *v) {
        if (!std::isfinite(x)) throw Error("", "", option.name, "expected finite numbers");
        if (!inRange(option, x)) outside(numberText(x));
      }
      break;
    }
    case OptionKind::Choice: {
      const std::string* s = std::get_if<std::string>(&value);
      kindIs(s != nullptr);
      if (!option.choices.empty() && std::none_of(option.choices.begin(), option.choices.end(),
                                                  [&](const OptionChoice& c) { return c.value == *s; }))
        throw Error("", "", option.name, "expected " + choiceList(option) + " but got " + inQuotes(*s));
      break;
    }
    case OptionKind::Text:
    case OptionKind::Path:
      kindIs(std::holds_alternative<std::string>(value));
      break;
  }
}

Json optionValueToJson(const OptionInfo&, const OptionValue& value) {
  struct ToJson {
    Json operator()(std::monostate) const { return nullptr; }
    Json operator()(bool b) const { return b; }
    Json operator()(long long i) const { return i; }
    Json operator()(double d) const { return d; }
    Json operator()(const std::string& s) const { return s; }
    Json operator()(const std::vector<double>& v) const { return v; }
  };
  return std::visit(ToJson{}, value);
}

OptionValue optionValueFromJson(const OptionInfo& option, const Json& value, const std::string& file) {
  const auto fail = [&](const std::string& expected) -> OptionValue {
    throw Error(file, option.resultsSection, option.recordedName(), "expected " + expected);
  };
  if (value.is_null()) return option.mayBeUnset() ? OptionValue() : fail("a value");
  switch (option.kind) {
    case OptionKind::Flag:
      if (value.is_boolean()) return value.get<bool>();
      return fail("true or false");
    case OptionKind::Integer:
      if (value.is_number_integer()) return value.get<long long>();
      return fail("a whole number");
    case OptionKind::Number:
      if (value.is_number()) return value.get<double>();
      return fail("a number");
    case OptionKind::Numbers: {
      if (!value.is_array()) return fail("a list of numbers");
      std::vector<double> out;
      for (const Json& v : value) {
        if (!v.is_number()) return fail("a list of numbers");
        out.push_back(v.get<double>());
      }
      return out;
    }
    case OptionKind::Text:
    case OptionKind::Path:
    case OptionKind::Choice:
      if (value.is_string()) return value.get<std::string>();
      return fail("a text");
  }
  return fail("a value");
}

bool optionApplies(const OptionInfo& option, const OptionValues& values) {
  for (const OptionCondition& c : option.appliesWhen) {
    const auto it = values.find(c.option);
    if (it == values.end()) return false;
    const std::string text = optionValueText(option, it->second);
    if (std::find(c.values.begin(), c.values.end(), text) == c.values.end()) return false;
  }
  return true;
}

Json recordedOptions(const std::vector<const OptionInfo*>& options, const OptionValues& values) {
  Json out = Json::object();
  for (const OptionInfo* o : options) {
    if (o->resultsSection.empty() || !optionApplies(*o, values)) continue;
    const auto it = values.find(o->name);
    if (it == values.end()) continue;
    out[o->resultsSection][o->recordedName()] = optionValueToJson(*o, it->second);
  }
  return out;
}

std::string describeOptions(const std::vector<const OptionInfo*>& options, const OptionValues& values) {
  const auto valueOf = [&](const std::string& name) {
    const auto it = values.find(name);
    return it == values.end() ? std::string() : optionValueText(OptionInfo{}, it->second);
  };
  std::string out;
  for (const OptionInfo* o : options) {
    if ((o->describe.empty() && o->describeUnset.empty()) || !optionApplies(*o, values)) continue;
    const auto it = values.find(o->name);
    if (it == values.end()) continue;
    std::string piece;
    if (std::holds_alternative<std::monostate>(it->second)) {
      piece = o->describeUnset;
    } else if (o->kind == OptionKind::Flag) {
      if (!std::holds_alternative<bool>(it->second) || it->second == o->defaultValue) continue;  // on, or off by choice
      piece = o->describe;
    } else {
      if (!o->describeDefault && it->second == o->defaultValue) continue;
      piece = o->describe;
      if (const auto at = piece.find("%1"); at != std::string::npos)
        piece.replace(at, 2, optionValueText(*o, it->second));
      for (auto at = piece.find("%{"); at != std::string::npos; at = piece.find("%{", at)) {
        const auto end = piece.find('}', at);
        if (end == std::string::npos) break;
        const std::string other = valueOf(piece.substr(at + 2, end - at - 2));
        piece.replace(at, end - at + 1, other);
        at += other.size();
      }
    }
    if (piece.empty()) continue;
    if (!out.empty() && piece[0] != '+' && piece[0] != ',' && piece[0] != ':') out += ' ';
    out += piece;
  }
  return out;
}

}  // namespace mvreid
