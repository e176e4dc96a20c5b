#include "evaluation/metric_reid.hpp"

#include <map>

#include "reid/metric_gallery.hpp"
#include "reid/view_descriptors.hpp"
#include "util/error.hpp"

namespace mvreid {

std::vector<Eigen::MatrixXf> observationVectors(const std::vector<PersonObservation>& observations,
                                                const ViewVectorOptions& o) {
  std::vector<Eigen::MatrixXf> out;
  out.reserve(observations.size());
  if (!o.stripe) {
    for (const SkeletonSignature& s : extractSignatures(observations, o.joints)) out.push_back(jointVectors(s, o.joints));
    return out;
  }
  checkStripeDescriptorOptions(o.stripeOptions);
  const int length = stripeDescriptorLength(o.stripeOptions);
  for (const PersonObservation& obs : observations) {
    std::vector<std::vector<float>> rows;
    for (const PersonView& v : obs.views)
      if (auto d = personViewStripe(v, o.stripeOptions)) rows.push_back(std::move(*d));
    Eigen::MatrixXf m(static_cast<Eigen::Index>(rows.size()), length);
    for (std::size_t r = 0; r < rows.size(); ++r)
      m.row(static_cast<Eigen::Index>(r)) = Eigen::Map<const Eigen::RowVectorXf>(rows[r].data(), length);
    out.push_back(std::move(m));
  }
  return out;
}

LearnedMetric trainOnObservations(const std::vector<PersonObservation>& observations,
                                  const std::vector<Eigen::MatrixXf>& vectors, const std::vector<int>& which,
                                  const MetricTrainingOptions& options) {
  Eigen::Index rows = 0, cols = 0;
  for (int i : which) {
    rows += vectors[static_cast<std::size_t>(i)].rows();
    if (vectors[static_cast<std::size_t>(i)].rows()) cols = vectors[static_cast<std::size_t>(i)].cols();
  }
  Eigen::MatrixXf x(rows, cols);
  std::vector<int> labels;
  std::map<std::string, int> ids;
  Eigen::Index r = 0;
  for (int i : which) {
    const Eigen::MatrixXf& v = vectors[static_cast<std::size_t>(i)];
    const auto id = ids.emplace(observations[static_cast<std::size_t>(i)].person, static_cast<int>(ids.size())).first->second;
    for (Eigen::Index k = 0; k < v.rows(); ++k, ++r) {
      x.row(r) = v.row(k);
      labels.push_back(id);
    }
  }
  return trainMetric(x, labels, options);
}

MetricForGallery fixedMetric(std::shared_ptr<const LearnedMetric> metric) {
  return [metric](const GalleryModelsOf&) { return metric; };
}

MetricForGallery metricTrainedOnGallery(const std::vector<PersonObservation>& observations,
                                        const std::vector<Eigen::MatrixXf>& vectors, MetricTrainingOptions options) {
  return [&observations, &vectors, options](const GalleryModelsOf& models) {
    std::vector<int> which;
    for (const auto& [person, used] : models) which.insert(which.end(), used.begin(), used.end());
    return std::make_shared<const LearnedMetric>(trainOnObservations(observations, vectors, which, options));
  };
}

namespace {

class MetricRanker : public GalleryRanker {
public:
  MetricRanker(std::shared_ptr<const LearnedMetric> metric, const std::vector<Eigen::MatrixXf>& vectors,
               const GalleryModelsOf& models, int threads)
      : gallery_(std::move(metric)), vectors_(vectors), threads_(threads) {
    int index = 0;
    for (const auto& [person, used] : models) {
      Eigen::Index rows = 0;
      for (int i : used) rows += vectors[static_cast<std::size_t>(i)].rows();
      Eigen::MatrixXf views(rows, gallery_.inputDimension());
      Eigen::Index r = 0;
      for (int i : used) {
        const Eigen::MatrixXf& v = vectors[static_cast<std::size_t>(i)];
        views.middleRows(r, v.rows()) = v;
        r += v.rows();
      }
      gallery_.add(index++, views, person);
    }
  }
  std::vector<GalleryMatch> rank(std::size_t observation) const override {
    return gallery_.rank(vectors_[observation], threads_);
  }

private:
  MetricGallery gallery_;
  const std::vector<Eigen::MatrixXf>& vectors_;
  int threads_;
};

}  // namespace

ReidEvaluation evaluateReidWithMetric(const std::vector<PersonObservation>& observations,
                                      const std::vector<Eigen::MatrixXf>& vectors, const GallerySelection& gallery,
                                      const MetricForGallery& metric, int threads) {
  if (vectors.size() != observations.size())
    throw Error("", "re-identification", "signatures", "one set of view vectors per observation expected");
  std::vector<bool> usable(vectors.size());
  for (std::size_t i = 0; i < vectors.size(); ++i) usable[i] = vectors[i].rows() > 0;
  return evaluateReidWith(observations, usable, gallery, [&](const GalleryModelsOf& models) {
    return std::make_unique<MetricRanker>(metric(models), vectors, models, threads);
  });
}

}  // namespace mvreid
