// The parts-model cache's entry reader on hostile bytes (an entry is a file in the user's cache
// folder that anything may have written): a valid model or nullopt, nothing else. The bytes
// are tried as a whole entry (the header's checks) and spliced into the payload of a real
// model's entry with its header and checksum made to match, so that the payload reader and the
// model's validation see them too.

#include <cstdint>
#include <cstring>
#include <string>

#include "pose/parts_model.hpp"
#include "pose/parts_model_cache.hpp"
#include "util/error.hpp"

namespace {

// The entries are keyed by a few bytes instead of the model file's (any bytes are a key): each
// run then hashes only the payload.
struct RealEntry {
  std::string modelBytes = "model file", payload;
};

const RealEntry& realEntry() {
  static const RealEntry entry = [] {
    RealEntry e;
    try {
      e.payload = mvreid::encodePartsModelCachePayload(mvreid::readPartsModel(MVREID_FUZZ_MODEL));
    } catch (const mvreid::Error&) {
      // Without the shared model only the whole-entry half runs (the seed step fails in CI).
    }
    return e;
  }();
  return entry;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  const RealEntry& real = realEntry();
  (void)mvreid::decodePartsModelCacheEntry(bytes, real.modelBytes);
  if (real.payload.empty() || size < 5) return 0;
  // First four bytes: where in the payload; the fifth: overwrite, insert or cut there; the
  // rest: the bytes.
  std::uint32_t at;
  std::memcpy(&at, data, 4);
  at %= static_cast<std::uint32_t>(real.payload.size() + 1);
  const std::string splice = bytes.substr(5);
  std::string payload = real.payload;
  switch (data[4] % 3) {
    case 0: payload.replace(at, splice.size(), splice); break;
    case 1: payload.insert(at, splice); break;
    default: payload = payload.substr(0, at) + splice; break;
  }
  (void)mvreid::decodePartsModelCacheEntry(mvreid::partsModelCacheEntryOfPayload(payload, real.modelBytes), real.modelBytes);
  return 0;
}
