#pragma once
// A cache of parts models in the user's cache folder, so a process that detects on one image
// does not spend most of its time reading the model: the original's .mat is a compressed
// MATLAB struct tree that takes tens of milliseconds to inflate, walk and convert, the cached
// copy (the converted model, raw little-endian numbers) about one.
//
// An entry is named after a hash of the model file's bytes (so an edited or replaced file never
// meets its old entry) and repeats that key, the file's size and a checksum of its own payload.
// It is used only when all of them match and the model it holds passes validatePartsModel;
// otherwise (stale, truncated, corrupt, another format version) the .mat is read as without a
// cache and the entry rewritten atomically. The cached model is the one readPartsModel returns,
// number for number, so the cache never changes a detection. A folder that cannot be written
// only costs the speed.

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "pose/parts_model.hpp"

namespace mvreid {

// $XDG_CACHE_HOME/mvreid/parts-models (an absolute XDG_CACHE_HOME only, as the XDG base
// directory specification asks), else $HOME/.cache/mvreid/parts-models; empty when neither is
// set or MVREID_NO_CACHE is set to anything but "" or "0".
std::filesystem::path partsModelCacheFolder();

// readPartsModel through the cache in `cacheFolder` (none when empty). Errors are those of
// readPartsModel: a bad model file is never cached.
PartsModel loadPartsModel(const std::filesystem::path& path, const std::filesystem::path& cacheFolder);
// The same with partsModelCacheFolder().
PartsModel loadPartsModel(const std::filesystem::path& path);

// 128-bit hash of bytes (not cryptographic): the key of a model file's content and the
// checksum of an entry's payload.
using ContentHash = std::array<std::uint64_t, 2>;
ContentHash contentHash(const std::string& bytes);

// The entry file of a model file's bytes in `cacheFolder`.
std::filesystem::path partsModelCacheEntry(const std::filesystem::path& cacheFolder, const std::string& modelBytes);

// An entry's bytes for a model read from a file of `modelBytes`, and back: nullopt unless the
// entry is whole, of this format version and of exactly these model bytes.
std::string encodePartsModelCacheEntry(const PartsModel& model, const std::string& modelBytes);
// The two halves of encodePartsModelCacheEntry, so the fuzz target can reach the payload reader
// behind the header's checks: a model's payload, and an entry around any payload.
std::string encodePartsModelCachePayload(const PartsModel& model);
std::string partsModelCacheEntryOfPayload(const std::string& payload, const std::string& modelBytes);
std::optional<PartsModel> decodePartsModelCacheEntry(const std::string& entry, const std::string& modelBytes);

}  // namespace mvreid
