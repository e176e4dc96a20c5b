#include "util/error.hpp"

namespace mvreid {
namespace {
std::string compose(const std::string& file, const std::string& item, const std::string& field,
                    const std::string& message) {
  std::string out;
  auto add = [&out](const std::string& part) {
    if (part.empty()) return;
    if (!out.empty()) out += ": ";
    out += part;
  };
  add(file);
  add(item);
  add(field);
  add(message);
  return out;
}
}  // namespace

Error::Error(std::string file, std::string item, std::string field, std::string message)
    : std::runtime_error(compose(file, item, field, message)),
      file_(std::move(file)),
      item_(std::move(item)),
      field_(std::move(field)),
      reason_(std::move(message)) {}

Error::Error(std::string message) : Error("", "", "", std::move(message)) {}

Error Error::inFile(const std::string& file) const { return Error(file, item_, field_, reason_); }

}  // namespace mvreid
