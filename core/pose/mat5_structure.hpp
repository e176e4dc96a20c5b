#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace mvreid {

// matio trusts the dimensions written in a .mat file and allocates for them before it
// reads the data, so a few flipped bytes can make it ask for tens of gigabytes. This walks
// the MATLAB 5 element tree first (inflating compressed variables under a size cap) and
// checks that every array's dimensions are backed by the bytes that follow them.
struct Mat5Limits {
  // The project's models inflate to about 1.2 MB; anything far beyond is not a model.
  std::uint64_t maxInflatedBytes = 256ull << 20;
  int maxDepth = 32;
};

// Whether the file starts with a MATLAB 5 header (version 0x0100, either byte order): the
// only format the walk below understands. Checked before matio opens anything, since matio
// reads other bytes as a headerless MATLAB 4 file and can spend minutes on them.
bool isMat5File(const std::filesystem::path& path);

// "" when the file is a structurally sound MATLAB 5 file, else why not, phrased to follow
// "the file " (e.g. "is truncated (...)", "declares a 1e12-element array in 40 bytes").
std::string mat5StructureProblem(const std::filesystem::path& path, const Mat5Limits& limits = {});

}  // namespace mvreid
