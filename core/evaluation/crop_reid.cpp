#include "evaluation/crop_reid.hpp"

#include <algorithm>
#include <map>
#include <mutex>
#include <thread>

#include <opencv2/imgproc.hpp>

#include "util/error.hpp"
#include "util/image_file.hpp"

namespace mvreid {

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

namespace {
SkeletonSignature cropSignature(const PartsDetector& detector, const CropItem& item, const CropReidOptions& o,
                                bool& detected) {
  // The one checked image reader: a cut or corrupt crop is an error, not a grey picture.
  const cv::Mat crop = readColourImage(item.path);
  const CropDetection det = detectCropSkeleton(detector, crop, o.crop);
  detected = det.detected;
  return extractSignature({PersonView{item.camera, det.image, det.skeleton, std::nullopt}}, o.descriptor);
}
}  // namespace

CropReidResult evaluateCropReid(const PartsDetector& detector, const std::vector<CropItem>& query,
                                const std::vector<CropItem>& gallery, const CropReidOptions& options) {
  CropReidResult r;
  std::map<std::string, int> ids;
  for (const CropItem& g : gallery)
    if (!ids.count(g.identity)) ids.emplace(g.identity, static_cast<int>(ids.size()));
  for (const auto& [name, idx] : ids) r.identities.push_back(name);

  // Detection dominates: crops run on separate threads.
  std::vector<SkeletonSignature> gsig(gallery.size()), qsig(query.size());
  std::vector<char> gdet(gallery.size()), qdet(query.size());
  auto work = [&](std::size_t k, std::size_t step) {
    for (std::size_t i = k; i < gallery.size() + query.size(); i += step) {
      bool det = false;
      if (i < gallery.size()) {
        gsig[i] = cropSignature(detector, gallery[i], options, det);
        gdet[i] = det;
      } else {
        qsig[i - gallery.size()] = cropSignature(detector, query[i - gallery.size()], options, det);
        qdet[i - gallery.size()] = det;
      }
    }
  };
  const std::size_t threads = static_cast<std::size_t>(std::max(1, options.threads));
  std::vector<std::thread> pool;
  std::exception_ptr failure;
  std::mutex failureMutex;
  for (std::size_t k = 0; k < threads; ++k)
    pool.emplace_back([&, k] {
      try {
        work(k, threads);
      } catch (...) {
        std::lock_guard<std::mutex> lock(failureMutex);
        failure = std::current_exception();
      }
    });
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);

  Gallery g(options.matching.distance);
  for (std::size_t i = 0; i < gallery.size(); ++i) g.add(ids.at(gallery[i].identity), gsig[i], gallery[i].path.string());
  for (char d : gdet) r.undetected += !d;
  for (char d : qdet) r.undetected += !d;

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
  r.metrics = evaluateRankings(rankings);
  r.queryImages = static_cast<int>(query.size());
  r.galleryImages = static_cast<int>(gallery.size());
  return r;
}

}  // namespace mvreid
