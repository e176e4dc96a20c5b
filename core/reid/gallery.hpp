#pragma once
// A gallery of model signatures (one or more per identity) and the fast matcher: the same
// distances as signatureDistance (signature_matching.hpp), with every descriptor prepared
// once for the chosen distance (centred and scaled for correlation, square roots for
// Bhattacharyya), stored contiguously and compared with float SIMD kernels on several threads.

#include <cstddef>
#include <string>
#include <vector>

#include "reid/signature_matching.hpp"

namespace mvreid {

struct GalleryEntry {
  int identity = 0;   // ground-truth identity (index into the caller's identity list)
  std::string label;  // e.g. "p2 @ frame-set 4"
};

struct GalleryMatch {
  int entry = 0;
  int identity = 0;
  double distance = 0.0;
};

class Gallery {
public:
  explicit Gallery(DistanceKind distance) : distance_(distance) {}

  DistanceKind distance() const { return distance_; }
  int dimension() const { return dim_; }
  std::size_t size() const { return entries_.size(); }
  const GalleryEntry& entry(std::size_t i) const { return entries_[i]; }

  // Room for `entries` models of about `descriptorsPerEntry` descriptors each.
  void reserve(std::size_t entries, std::size_t descriptorsPerEntry, int dimension);
  // Adds a model; returns its entry index. All descriptors must share one length.
  int add(int identity, const SkeletonSignature& model, std::string label = {});

  // Distance of the query to every entry, in entry order (+infinity where nothing is comparable).
  std::vector<double> distances(const SkeletonSignature& query, MatchingStrategy strategy, const JointTheta& theta,
                                int threads = 1) const;
  // Entries sorted by increasing distance (ties by entry index).
  std::vector<GalleryMatch> rank(const SkeletonSignature& query, MatchingStrategy strategy, const JointTheta& theta,
                                 int threads = 1) const;

  struct Descriptor {
    std::size_t offset = 0;  // into data_
    float scalar = 0.f;      // correlation: centred sum of squares; Bhattacharyya: sum
    int view = 0;
    int camera = 0;
  };
  struct Model {
    std::size_t jointBegin[kJointCount + 1] = {};  // into descriptors_
    int views = 0;
    std::vector<int> viewCameras;
  };

private:
  void distanceRange(const std::vector<Descriptor>& qd, const std::vector<float>& qdata, const std::vector<float>& qweight,
                     const Model& qmodel, MatchingStrategy strategy, const JointTheta& theta, std::size_t begin,
                     std::size_t end, double* out) const;

  DistanceKind distance_;
  int dim_ = 0;
  std::vector<GalleryEntry> entries_;
  std::vector<Model> models_;
  std::vector<Descriptor> descriptors_;
  std::vector<float> data_;
};

}  // namespace mvreid
