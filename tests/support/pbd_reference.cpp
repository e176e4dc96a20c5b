#include "support/pbd_reference.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace mvreid::test {

std::vector<ReferenceRow> readReferenceCsv(const std::filesystem::path& path) {
  const bool gz = path.extension() == ".gz";
  const std::string cmd = (gz ? "gzip -dc '" : "cat '") + path.string() + "'";
  std::vector<ReferenceRow> rows;
  FILE* f = ::popen(cmd.c_str(), "r");
  if (!f) return rows;
  std::string line;
  char buf[8192];
  while (std::fgets(buf, sizeof buf, f)) {
    line += buf;
    if (line.empty() || line.back() != '\n') continue;
    ReferenceRow r;
    std::stringstream ss(line);
    std::string t;
    while (std::getline(ss, t, ',')) r.push_back(std::stod(t));
    if (!r.empty()) rows.push_back(std::move(r));
    line.clear();
  }
  ::pclose(f);
  return rows;
}

bool sameAsReference(const PartsDetection& d, const ReferenceRow& r, std::string* why) {
  const int np = static_cast<int>(d.parts.size());
  if (static_cast<int>(r.size()) != np * 5 + 2) {
    if (why) *why = "row has " + std::to_string(r.size()) + " columns";
    return false;
  }
  for (int p = 0; p < np; ++p) {
    const auto& b = d.parts[p];
    const double* q = r.data() + 5 * p;
    if (std::abs(b.x1 - (q[0] - 1)) > 0.01 || std::abs(b.y1 - (q[1] - 1)) > 0.01 ||
        std::abs(b.x2 - (q[2] - 1)) > 0.01 || std::abs(b.y2 - (q[3] - 1)) > 0.01) {
      if (why) *why = "part " + std::to_string(p + 1) + " box differs";
      return false;
    }
    if (b.mixture != static_cast<int>(q[4]) - 1) {
      if (why) *why = "part " + std::to_string(p + 1) + " mixture differs";
      return false;
    }
  }
  if (d.component != static_cast<int>(r[np * 5]) - 1) {
    if (why) *why = "component differs";
    return false;
  }
  if (std::abs(d.score - r[np * 5 + 1]) > 1e-3) {
    if (why) *why = "score " + std::to_string(d.score) + " vs " + std::to_string(r[np * 5 + 1]);
    return false;
  }
  return true;
}

}  // namespace mvreid::test
