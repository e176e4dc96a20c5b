#include "evaluation/crop_reid.hpp"

#include <algorithm>
#include <cstdlib>
#include <map>

#include <opencv2/imgproc.hpp>

#include "util/error.hpp"
#include "util/image_file.hpp"
#include "util/parallel_items.hpp"

namespace mvreid {

std::filesystem::path defaultCropPartsModel() {
  const char* shared = std::getenv("MVREID_SHARED");
  return std::filesystem::path(shared && *shared ? shared : "../shared") / "models" / "PARSE_model.mat";
}

CropDetection detectCropSkeleton(const PartsDetector& detector, const cv::Mat& crop, const CropOptions& options) {
  CropDetection out;
  const double scale = options.personHeight / std::max(1, crop.rows);
  cv::resize(crop, out.image, cv::Size(), scale, scale, scale > 1 ? cv::INTER_LINEAR : cv::INTER_AREA);
  const int pad = static_cast<int>(std::lround(options.padFraction * out.image.rows));
  cv::Mat padded;
  cv::copyMakeBorder(out.image, padded, pad, pad, pad, pad, cv::BORDER_REPLICATE);
  DetectOptions d;
  d.threshold = options.threshold;
  d.downscale = false;
  d.topK = 1;
  d.threads = 1;
  const ViewCandidates candidates = detector.detect(padded, d);
  if (candidates.empty()) return out;
  out.detected = true;
  out.score = candidates.front().score;
  out.skeleton = candidates.front().skeleton;
  for (int j = 0; j < kJointCount; ++j) {
    out.skeleton.joints[j] -= Eigen::Vector2d(pad, pad);
    const Eigen::Vector2d& p = out.skeleton.joints[j];
    if (p.x() < 0 || p.y() < 0 || p.x() > out.image.cols - 1 || p.y() > out.image.rows - 1) out.skeleton.valid[j] = false;
  }
  return out;
}

std::vector<CropItem> listCropSet(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(dir)) throw Error(dir.string(), "", "", "not a folder of <identity>/<camera>_<angle> images");
  std::vector<CropItem> items;
  for (const auto& person : fs::directory_iterator(dir)) {
    if (!person.is_directory()) continue;
    for (const auto& file : fs::directory_iterator(person.path())) {
      const std::string ext = file.path().extension().string();
      if (ext != ".png" && ext != ".jpg" && ext != ".jpeg") continue;
      CropItem it;
      it.path = file.path();
      it.identity = person.path().filename().string();
      it.view = file.path().stem().string();
      const auto us = it.view.find('_');
      try {
        it.camera = std::stoi(it.view.substr(0, us));
      } catch (const std::exception&) {
        throw Error(it.path.string(), "", "file name", "expected <camera>_<angle>, e.g. 01_3.png");
      }
      items.push_back(std::move(it));
    }
  }
  if (items.empty()) throw Error(dir.string(), "", "", "no images under <identity>/ folders");
  std::sort(items.begin(), items.end(), [](const CropItem& a, const CropItem& b) { return a.path < b.path; });
  return items;
}

std::vector<CropDetection> detectCrops(const PartsDetector& detector, const std::vector<CropItem>& items,
                                       const CropOptions& options, int threads, const Progress& progress) {
  std::vector<CropDetection> out(items.size());
  forEachItem(items.size(), threads, progress, "detecting people in the crops", [&](std::size_t i) {
    out[i] = detectCropSkeleton(detector, readColourImage(items[i].path), options);
  });
  return out;
}

std::vector<SkeletonSignature> cropSignatures(const std::vector<CropDetection>& detections,
                                              const std::vector<CropItem>& items, const DescriptorOptions& options) {
  std::vector<SkeletonSignature> out;
  out.reserve(detections.size());
  for (std::size_t i = 0; i < detections.size(); ++i)
    out.push_back(extractSignature({PersonView{items[i].camera, detections[i].image, detections[i].skeleton, std::nullopt}},
                                   options));
  return out;
}

ReidMetrics rankCropSignatures(const std::vector<SkeletonSignature>& qsig, const std::vector<CropItem>& query,
                               const std::vector<SkeletonSignature>& gsig, const std::vector<CropItem>& gallery,
                               const CropReidOptions& options) {
  std::map<std::string, int> ids;
  for (const CropItem& g : gallery)
    if (!ids.count(g.identity)) ids.emplace(g.identity, static_cast<int>(ids.size()));
  Gallery g(options.matching.distance);
  for (std::size_t i = 0; i < gallery.size(); ++i) g.add(ids.at(gallery[i].identity), gsig[i], gallery[i].path.string());
  std::vector<QueryRanking> rankings;
  for (std::size_t q = 0; q < query.size(); ++q) {
    const CropItem& qi = query[q];
    const auto ranked = g.rank(qsig[q], options.matching.strategy, options.matching.theta, options.threads);
    QueryRanking qr;
    const auto it = ids.find(qi.identity);
    qr.identity = it == ids.end() ? -1 : it->second;
    for (const GalleryMatch& m : ranked) {
      const CropItem& gi = gallery[static_cast<std::size_t>(m.entry)];
      if (gi.identity == qi.identity && (gi.view == qi.view || (options.crossCamera && gi.camera == qi.camera))) continue;
      qr.rankedIdentities.push_back(m.identity);
    }
    rankings.push_back(std::move(qr));
  }
  return evaluateRankings(rankings);
}

CropReidResult evaluateCropReid(const PartsDetector& detector, const std::vector<CropItem>& query,
                                const std::vector<CropItem>& gallery, const CropReidOptions& options) {
  CropReidResult r;
  std::map<std::string, int> ids;
  for (const CropItem& g : gallery) ids.emplace(g.identity, 0);
  for (const auto& [name, idx] : ids) r.identities.push_back(name);
  // Detection dominates: crops run on separate threads.
  std::vector<CropItem> all = gallery;
  all.insert(all.end(), query.begin(), query.end());
  const std::vector<CropDetection> detections = detectCrops(detector, all, options.crop, options.threads);
  for (const CropDetection& d : detections) r.undetected += !d.detected;
  const std::vector<SkeletonSignature> signatures = cropSignatures(detections, all, options.descriptor);
  const std::vector<SkeletonSignature> gsig(signatures.begin(), signatures.begin() + static_cast<std::ptrdiff_t>(gallery.size()));
  const std::vector<SkeletonSignature> qsig(signatures.begin() + static_cast<std::ptrdiff_t>(gallery.size()), signatures.end());
  r.metrics = rankCropSignatures(qsig, query, gsig, gallery, options);
  r.queryImages = static_cast<int>(query.size());
  r.galleryImages = static_cast<int>(gallery.size());
  return r;
}

}  // namespace mvreid
