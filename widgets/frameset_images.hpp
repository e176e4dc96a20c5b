#pragma once
// The images of the frame-set the views show: decoded in the background (ImageCache), the
// neighbouring frame-sets fetched ahead, and those that cannot be shown (missing when the dataset
// opened, or failing to decode) kept with the reason: their views draw a placeholder saying it,
// and the annotation tool places nothing on them.

#include <map>
#include <vector>

#include <QImage>
#include <QObject>
#include <QString>

#include "dataset/dataset.hpp"

namespace mvreid {

class AnnotationSession;
class CameraView;
class ImageCache;

class FrameSetImages : public QObject {
  Q_OBJECT
 public:
  // `views`: the window's camera views, one per rig camera, as they are at any time.
  FrameSetImages(AnnotationSession* session, const std::vector<CameraView*>& views, QObject* parent = nullptr);

  // The dataset whose images are shown (nullptr: none); every image is looked for once.
  void setDataset(const Dataset* dataset);
  // The frame-set's images into the views, as far as decoded (the rest as they arrive).
  void show(int frameset);
  // Images that cannot be shown, by path, with the reason.
  const std::map<QString, QString>& problems() const { return problems_; }
  // Blocks until every image asked for is decoded and shown (tests, screenshots).
  void waitForIdle();

 signals:
  void problem(const QString& message);  // an image that failed to decode, for the status bar

 private:
  QString pathOf(int frameset, std::size_t camera) const;
  void onImageReady(const QString& path, const QImage& image, const QString& error);

  AnnotationSession* session_;
  ImageCache* cache_;
  const Dataset* dataset_ = nullptr;
  int frameset_ = -1;
  const std::vector<CameraView*>& views_;
  std::map<QString, QString> problems_;
};

}  // namespace mvreid
