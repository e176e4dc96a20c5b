#include "pose/parts_model_cache.hpp"

#include <cstdlib>
#include <cstring>
#include <system_error>
#include <type_traits>
#include <vector>

#include "util/error.hpp"
#include "util/file_io.hpp"

namespace mvreid {
namespace {

namespace fs = std::filesystem;

// Entry layout: magic, format version, byte-order mark, the model file's size and hash, the
// payload's size and hash, then the payload (native byte order, hence the mark).
constexpr char kMagic[8] = {'M', 'V', 'R', 'P', 'M', 'C', 'H', 'E'};
constexpr std::uint32_t kFormatVersion = 1;
constexpr std::uint32_t kByteOrderMark = 0x01020304;
constexpr std::size_t kHeaderSize = sizeof kMagic + 2 * sizeof(std::uint32_t) + 6 * sizeof(std::uint64_t);

class Writer {
public:
  template <typename T>
  void put(T value) {
    static_assert(std::is_arithmetic_v<T>);
    const auto at = bytes.size();
    bytes.resize(at + sizeof(T));
    std::memcpy(bytes.data() + at, &value, sizeof(T));
  }
  template <typename T>
  void putVector(const std::vector<T>& values) {
    put<std::uint64_t>(values.size());
    const auto at = bytes.size();
    bytes.resize(at + values.size() * sizeof(T));
    if (!values.empty()) std::memcpy(bytes.data() + at, values.data(), values.size() * sizeof(T));
  }
  std::string bytes;
};

// Reads what Writer wrote; any read past the end or implausible count makes the entry unusable.
class Reader {
public:
  Reader(const char* data, std::size_t size) : data_(data), size_(size) {}
  struct Short {};

  template <typename T>
  T get() {
    if (size_ - at_ < sizeof(T)) throw Short{};
    T value;
    std::memcpy(&value, data_ + at_, sizeof(T));
    at_ += sizeof(T);
    return value;
  }
  template <typename T>
  std::vector<T> getVector() {
    const auto n = get<std::uint64_t>();
    if (n > (size_ - at_) / sizeof(T)) throw Short{};
    std::vector<T> values(n);
    if (n) std::memcpy(values.data(), data_ + at_, n * sizeof(T));
    at_ += n * sizeof(T);
    return values;
  }
  std::uint64_t count(std::size_t minimumBytesEach) {
    const auto n = get<std::uint64_t>();
    if (n > (size_ - at_) / minimumBytesEach) throw Short{};
    return n;
  }
  bool atEnd() const { return at_ == size_; }

private:
  const char* data_;
  std::size_t size_;
  std::size_t at_ = 0;
};

std::string payloadOf(const PartsModel& m) {
  Writer w;
  w.put<std::int32_t>(m.interval);
  w.put<std::int32_t>(m.sbin);
  w.put<std::int32_t>(m.maxsizeY);
  w.put<std::int32_t>(m.maxsizeX);
  w.put<double>(m.thresh);
  w.putVector(m.biases);
  w.put<std::uint64_t>(m.filters.size());
  for (const auto& f : m.filters) {
    w.put<std::int32_t>(f.sizy);
    w.put<std::int32_t>(f.sizx);
    w.putVector(f.w);
  }
  w.put<std::uint64_t>(m.defs.size());
  for (const auto& d : m.defs) {
    for (double x : d.w) w.put<double>(x);
    w.put<std::int32_t>(d.anchorX);
    w.put<std::int32_t>(d.anchorY);
    w.put<std::int32_t>(d.anchorScale);
  }
  w.put<std::uint64_t>(m.components.size());
  for (const auto& comp : m.components) {
    w.put<std::uint64_t>(comp.size());
    for (const auto& part : comp) {
      w.put<std::int32_t>(part.parent);
      w.put<std::int32_t>(part.parentMixtures);
      w.putVector(part.filterIds);
      w.putVector(part.defIds);
      w.putVector(part.biasIds);
    }
  }
  return std::move(w.bytes);
}

PartsModel decodePayload(Reader& r) {
  PartsModel m;
  m.interval = r.get<std::int32_t>();
  m.sbin = r.get<std::int32_t>();
  m.maxsizeY = r.get<std::int32_t>();
  m.maxsizeX = r.get<std::int32_t>();
  m.thresh = r.get<double>();
  m.biases = r.getVector<double>();
  m.filters.resize(r.count(16));
  for (auto& f : m.filters) {
    f.sizy = r.get<std::int32_t>();
    f.sizx = r.get<std::int32_t>();
    f.w = r.getVector<float>();
    if (f.sizy < 1 || f.sizx < 1 ||
        f.w.size() != static_cast<std::size_t>(f.sizy) * static_cast<std::size_t>(f.sizx) * kFeatureDims)
      throw Reader::Short{};
  }
  m.defs.resize(r.count(44));
  for (auto& d : m.defs) {
    for (double& x : d.w) x = r.get<double>();
    d.anchorX = r.get<std::int32_t>();
    d.anchorY = r.get<std::int32_t>();
    d.anchorScale = r.get<std::int32_t>();
  }
  m.components.resize(r.count(8));
  for (auto& comp : m.components) {
    comp.resize(r.count(32));
    for (auto& part : comp) {
      part.parent = r.get<std::int32_t>();
      part.parentMixtures = r.get<std::int32_t>();
      part.filterIds = r.getVector<int>();
      part.defIds = r.getVector<int>();
      part.biasIds = r.getVector<int>();
    }
  }
  if (!r.atEnd()) throw Reader::Short{};
  return m;
}

std::uint64_t mix(std::uint64_t h) {
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdULL;
  h ^= h >> 33;
  h *= 0xc4ceb9fe1a85ec53ULL;
  return h ^ (h >> 33);
}

std::string hex(std::uint64_t x) {
  static const char digits[] = "0123456789abcdef";
  std::string s(16, '0');
  for (int i = 15; i >= 0; --i, x >>= 4) s[i] = digits[x & 15];
  return s;
}

// An entry's bytes, or nullopt when it cannot be read or is larger than any model's entry. Not
// noted as an input of the run (protectInputs): an input is never rewritten, so a corrupt entry
// read by the CLI could not be rebuilt.
std::optional<std::string> readEntry(const fs::path& path) {
  try {
    return readFileBytesNotAnInput(path);
  } catch (const Error&) {
    return std::nullopt;
  }
}

bool enabledByEnvironment() {
  const char* off = std::getenv("MVREID_NO_CACHE");
  return !off || !*off || std::string(off) == "0";
}

}  // namespace

ContentHash contentHash(const std::string& bytes) {
  // Two lanes over 8-byte words with different odd multipliers, each word rotated into the
  // state; the length and a final avalanche close both.
  std::uint64_t a = 0x9e3779b97f4a7c15ULL, b = 0xc2b2ae3d27d4eb4fULL;
  const std::size_t words = bytes.size() / 8;
  for (std::size_t i = 0; i < words; ++i) {
    std::uint64_t w;
    std::memcpy(&w, bytes.data() + 8 * i, 8);
    a = ((a ^ w) * 0x100000001b3ULL);
    a = (a << 31) | (a >> 33);
    b = ((b + w) * 0xff51afd7ed558ccdULL);
    b = (b << 27) | (b >> 37);
  }
  std::uint64_t tail = 0;
  std::memcpy(&tail, bytes.data() + 8 * words, bytes.size() - 8 * words);
  a = mix(a ^ tail ^ bytes.size());
  b = mix(b + tail + 0x27d4eb2f165667c5ULL * bytes.size());
  return {a, b};
}

fs::path partsModelCacheFolder() {
  if (!enabledByEnvironment()) return {};
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  if (xdg && *xdg && fs::path(xdg).is_absolute()) return fs::path(xdg) / "mvreid" / "parts-models";
  const char* home = std::getenv("HOME");
  if (home && *home && fs::path(home).is_absolute()) return fs::path(home) / ".cache" / "mvreid" / "parts-models";
  return {};
}

fs::path partsModelCacheEntry(const fs::path& cacheFolder, const std::string& modelBytes) {
  const ContentHash key = contentHash(modelBytes);
  return cacheFolder / (hex(key[0]) + hex(key[1]) + ".bin");
}

std::string encodePartsModelCachePayload(const PartsModel& model) { return payloadOf(model); }

std::string encodePartsModelCacheEntry(const PartsModel& model, const std::string& modelBytes) {
  return partsModelCacheEntryOfPayload(payloadOf(model), modelBytes);
}

std::string partsModelCacheEntryOfPayload(const std::string& payload, const std::string& modelBytes) {
  const ContentHash key = contentHash(modelBytes), check = contentHash(payload);
  Writer w;
  w.bytes.assign(kMagic, sizeof kMagic);
  w.put<std::uint32_t>(kFormatVersion);
  w.put<std::uint32_t>(kByteOrderMark);
  w.put<std::uint64_t>(modelBytes.size());
  w.put<std::uint64_t>(key[0]);
  w.put<std::uint64_t>(key[1]);
  w.put<std::uint64_t>(payload.size());
  w.put<std::uint64_t>(check[0]);
  w.put<std::uint64_t>(check[1]);
  return w.bytes + payload;
}

std::optional<PartsModel> decodePartsModelCacheEntry(const std::string& entry, const std::string& modelBytes) {
  if (entry.size() < kHeaderSize || std::memcmp(entry.data(), kMagic, sizeof kMagic) != 0) return std::nullopt;
  try {
    Reader header(entry.data() + sizeof kMagic, kHeaderSize - sizeof kMagic);
    if (header.get<std::uint32_t>() != kFormatVersion || header.get<std::uint32_t>() != kByteOrderMark)
      return std::nullopt;
    const ContentHash key = contentHash(modelBytes);
    if (header.get<std::uint64_t>() != modelBytes.size() || header.get<std::uint64_t>() != key[0] ||
        header.get<std::uint64_t>() != key[1])
      return std::nullopt;
    const auto payloadSize = header.get<std::uint64_t>();
    if (payloadSize != entry.size() - kHeaderSize) return std::nullopt;
    const std::string payload = entry.substr(kHeaderSize);
    const ContentHash check = contentHash(payload);
    if (header.get<std::uint64_t>() != check[0] || header.get<std::uint64_t>() != check[1]) return std::nullopt;
    Reader body(payload.data(), payload.size());
    PartsModel model = decodePayload(body);
    validatePartsModel(model);
    return model;
  } catch (const Reader::Short&) {
    return std::nullopt;
  } catch (const Error&) {
    return std::nullopt;
  }
}

PartsModel loadPartsModel(const fs::path& path, const fs::path& cacheFolder) {
  std::error_code ec;
  if (cacheFolder.empty() || !fs::is_regular_file(path, ec)) return readPartsModel(path);
  std::string bytes;
  try {
    bytes = readFileBytes(path);
  } catch (const Error&) {
    return readPartsModel(path);  // its own message for a file it cannot read
  }
  const fs::path entry = partsModelCacheEntry(cacheFolder, bytes);
  if (fs::is_regular_file(entry, ec)) {
    const auto entryBytes = readEntry(entry);
    if (auto model = entryBytes ? decodePartsModelCacheEntry(*entryBytes, bytes) : std::nullopt) {
      model->source = path.string();
      return *std::move(model);
    }
  }
  PartsModel model = readPartsModel(path);
  try {
    // Only what was read is cached: a file replaced while it was read keeps no entry.
    if (readFileBytes(path) == bytes) {
      fs::create_directories(cacheFolder, ec);
      writeFileAtomic(entry, encodePartsModelCacheEntry(model, bytes));
    }
  } catch (const Error&) {
    // An unwritable cache folder only costs the speed.
  } catch (const fs::filesystem_error&) {
  }
  return model;
}

PartsModel loadPartsModel(const fs::path& path) { return loadPartsModel(path, partsModelCacheFolder()); }

}  // namespace mvreid
