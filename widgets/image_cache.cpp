#include "image_cache.hpp"

#include <QCoreApplication>
#include <QMetaObject>
#include <QPointer>

#include "util/image_file.hpp"

namespace mvreid {

ImageCache::ImageCache(QObject* parent, qint64 maxBytes) : QObject(parent) {
  cache_.setMaxCost(static_cast<qsizetype>(maxBytes >> 10));  // cost in KiB
  pool_.setMaxThreadCount(2);
}

ImageCache::~ImageCache() {
  pool_.clear();
  pool_.waitForDone();
}

QImage ImageCache::request(const QString& path) {
  if (const QImage* img = cache_.object(path)) return *img;
  schedule(path);
  return {};
}

void ImageCache::prefetch(const QString& path) {
  if (!cache_.contains(path)) schedule(path);
}

void ImageCache::clear() {
  pool_.clear();
  cache_.clear();
  pending_.clear();
}

void ImageCache::waitForIdle() {
  pool_.waitForDone();
  QCoreApplication::processEvents();
}

void ImageCache::schedule(const QString& path) {
  if (pending_.contains(path)) return;
  pending_.insert(path);
  QPointer<ImageCache> self(this);
  pool_.start([self, path] {
    // The core's checked reader, as the CLI reads the same file: a hostile size, a cut or corrupt
    // file gives no image (and the reason) rather than an allocation without end or a grey
    // picture; grey, 16-bit and alpha images are converted as the detector sees them.
    QImage image;
    QString error;
    try {
      const cv::Mat bgr = readColourImage(path.toStdString());
      image = QImage(bgr.data, bgr.cols, bgr.rows, static_cast<qsizetype>(bgr.step), QImage::Format_BGR888)
                  .convertToFormat(QImage::Format_RGB32);
    } catch (const std::exception& e) {
      error = QString::fromStdString(e.what());
    }
    if (!self) return;
    QMetaObject::invokeMethod(self, [self, path, image, error] {
      if (self) self->store(path, image, error);
    }, Qt::QueuedConnection);
  });
}

void ImageCache::store(const QString& path, const QImage& image, const QString& error) {
  pending_.remove(path);
  if (!image.isNull()) {
    cache_.insert(path, new QImage(image), static_cast<qsizetype>(std::max<qint64>(1, image.sizeInBytes() >> 10)));
  }
  emit imageReady(path, image, error);
}

}  // namespace mvreid
