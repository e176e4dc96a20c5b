#include "widgets/frameset_images.hpp"

#include <filesystem>

#include <QCoreApplication>

#include "widgets/annotation_session.hpp"
#include "widgets/camera_view.hpp"
#include "widgets/image_cache.hpp"

namespace mvreid {

FrameSetImages::FrameSetImages(AnnotationSession* session, const std::vector<CameraView*>& views, QObject* parent)
    : QObject(parent), session_(session), cache_(new ImageCache(this)), views_(views) {
  connect(cache_, &ImageCache::imageReady, this, &FrameSetImages::onImageReady);
}

void FrameSetImages::setDataset(const Dataset* dataset) {
  cache_->clear();
  problems_.clear();
  dataset_ = dataset;
  frameset_ = -1;
  if (!dataset_) return;
  // A quick look at every image at open: the views of a missing one are marked at once.
  std::vector<std::pair<int, std::size_t>> missing;
  for (const FrameSet& f : dataset_->framesets) {
    for (std::size_t c = 0; c < dataset_->rig.cameras.size(); ++c) {
      const std::filesystem::path file = dataset_->imagePath(f, dataset_->rig.cameras[c].id);
      std::error_code ec;
      if (std::filesystem::is_regular_file(file, ec)) continue;
      problems_[QString::fromStdString(file.string())] = tr("image missing: %1").arg(QString::fromStdString(file.string()));
      missing.emplace_back(f.index, c);
    }
  }
  session_->update([&](AnnotationTool& t) {
    for (const auto& [frameset, camera] : missing) t.setImageUnavailable(frameset, camera, true);
  });
}

QString FrameSetImages::pathOf(int frameset, std::size_t camera) const {
  if (!dataset_) return {};
  const FrameSet* fs = dataset_->findFrameSet(frameset);
  if (!fs || camera >= dataset_->rig.cameras.size()) return {};
  return QString::fromStdString(dataset_->imagePath(*fs, dataset_->rig.cameras[camera].id).string());
}

void FrameSetImages::show(int frameset) {
  frameset_ = frameset;
  for (std::size_t c = 0; c < views_.size(); ++c) {
    const QString path = pathOf(frameset_, c);
    const auto problem = problems_.find(path);
    views_[c]->setImageProblem(problem == problems_.end() ? QString() : problem->second);
    views_[c]->setImage(problem == problems_.end() ? cache_->request(path) : QImage());
  }
  // Look ahead one frame-set each way.
  if (const auto pos = dataset_ ? dataset_->frameSetPosition(frameset_) : std::nullopt) {
    for (int d : {1, -1}) {
      const long p = static_cast<long>(*pos) + d;
      if (p < 0 || p >= static_cast<long>(dataset_->framesets.size())) continue;
      for (std::size_t c = 0; c < views_.size(); ++c)
        cache_->prefetch(pathOf(dataset_->framesets[static_cast<std::size_t>(p)].index, c));
    }
  }
}

void FrameSetImages::onImageReady(const QString& path, const QImage& image, const QString& error) {
  if (!dataset_) return;
  if (image.isNull() && !problems_.count(path)) {
    problems_[path] = error.isEmpty() ? tr("cannot read %1").arg(path) : error;
    // The tool refuses to place anything on an image nobody can see.
    for (const FrameSet& f : dataset_->framesets)
      for (std::size_t c = 0; c < dataset_->rig.cameras.size(); ++c)
        if (pathOf(f.index, c) == path) session_->update([&](AnnotationTool& t) { t.setImageUnavailable(f.index, c, true); });
    emit problem(tr("Cannot show an image: %1").arg(problems_[path]));
  }
  for (std::size_t c = 0; c < views_.size(); ++c) {
    if (pathOf(frameset_, c) != path) continue;
    const auto problem = problems_.find(path);
    views_[c]->setImageProblem(problem == problems_.end() ? QString() : problem->second);
    views_[c]->setImage(image);
  }
}

void FrameSetImages::waitForIdle() {
  cache_->waitForIdle();
  QCoreApplication::processEvents();
}

}  // namespace mvreid
