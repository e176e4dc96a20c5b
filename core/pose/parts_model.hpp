#pragma once
// The flexible-mixtures-of-parts model (Yang & Ramanan) as stored by the original's
// MATLAB release: biases, HOG filters, quadratic deformations with anchors, and per
// component a tree of parts whose mixtures point into those tables. Indices here are
// 0-based; the file's are 1-based.

#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace mvreid {

struct PartsFilter {
  int sizy = 0, sizx = 0;  // in HOG cells
  // Weights in [y][x][channel] order (channel fastest), kFeatureDims channels.
  std::vector<float> w;
};

struct PartsDeformation {
  // Score of a child displaced by (dx, dy) from its anchor: -(w[0] dx^2 + w[1] dx + w[2] dy^2 + w[3] dy).
  std::array<double, 4> w{};
  // Anchor of the child relative to its parent, as in the file (1-based cells), and the
  // pyramid-level offset ds (child at 2^ds the parent's resolution).
  int anchorX = 0, anchorY = 0, anchorScale = 0;
};

struct PartsModelPart {
  std::vector<int> filterIds;  // one per own mixture (0-based into PartsModel::filters)
  int parent = -1;             // 0-based part index, -1 for the root
  // Pair tables over (parent mixture l, own mixture k), row-major [l * mixtures() + k]:
  // the deformation and co-occurrence bias of that pair, -1 where the file has 0 (pair not
  // allowed). For the root: one row, biasIds of size 1 (shared) or mixtures(); defIds empty.
  std::vector<int> defIds;
  std::vector<int> biasIds;
  int parentMixtures = 1;
  int mixtures() const { return static_cast<int>(filterIds.size()); }
};

struct PartsModel {
  std::vector<double> biases;
  std::vector<PartsFilter> filters;
  std::vector<PartsDeformation> defs;
  std::vector<std::vector<PartsModelPart>> components;
  int interval = 5;
  int sbin = 4;
  int maxsizeY = 5, maxsizeX = 5;  // largest filter, in cells
  double thresh = 0.0;             // the model's own detection threshold
  std::string source;              // file it was read from

  int partCount() const { return components.empty() ? 0 : static_cast<int>(components.front().size()); }
};

constexpr int kFeatureDims = 32;

// Reads the struct `model` of a MATLAB 5 .mat file (as saved by the original release).
// Throws mvreid::Error naming the file and the field for unreadable, truncated or
// differently structured files.
PartsModel readPartsModel(const std::filesystem::path& path);

// Checks indices, sizes and the tree (parents before children); throws Error naming the field.
void validatePartsModel(const PartsModel& model);

}  // namespace mvreid
