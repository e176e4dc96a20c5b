#pragma once
// A gallery of model signatures (one or more per identity) and the fast matcher: the same
// distances as signatureDistance (signature_matching.hpp), with every descriptor prepared
// once for the chosen distance and stored contiguously, compared on several threads.
// Histograms (the four histogram distances; values must be >= 0) are stored sparse, as
// their non-zero bins: a joint patch of a few hundred pixels fills few of 512 bins, and
// every histogram distance splits into a sum over the model's non-zero bins plus terms of
// the query alone. SIFT/SURF (Euclidean) are stored dense and compared with SIMD kernels.

#include <cstddef>
#include <cstdint>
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
    std::size_t offset = 0;  // into data_ (dense) or index_/data_ (sparse)
    std::uint32_t count = 0; // stored values (dimension when dense, non-zero bins when sparse)
    float sum = 0.f;         // sum of the values
    float var = 0.f;         // sum of squares about the mean (correlation)
    float positive = 0.f;    // sum of the values above DBL_EPSILON (query side of chi-square)
    int view = 0;
    int camera = 0;
  };
  struct Model {
    std::size_t jointBegin[kJointCount + 1] = {};  // into descriptors_
    int views = 0;
    std::vector<int> viewCameras;
  };

private:
  struct Query;
  void distanceRange(const Query& query, MatchingStrategy strategy, const JointTheta& theta, std::size_t begin,
                     std::size_t end, double* out) const;
  double pair(const Query& query, std::size_t qi, const Descriptor& g) const;
  bool sparse() const { return distance_ != DistanceKind::Euclidean; }

  DistanceKind distance_;
  int dim_ = 0;
  std::vector<GalleryEntry> entries_;
  std::vector<Model> models_;
  std::vector<Descriptor> descriptors_;
  std::vector<float> data_;
  std::vector<std::uint16_t> index_;  // sparse bin indices, parallel to data_
};

}  // namespace mvreid
