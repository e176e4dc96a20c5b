#pragma once
// Decodes dataset images on worker threads and keeps the most recent ones, so moving between
// frame-sets stays fluid. Results arrive through a queued signal on the GUI thread. Decoding is
// core's (readColourImage): a missing, truncated or unreadable file comes back as a null image
// with the reason, never as a silently grey picture.

#include <QCache>
#include <QImage>
#include <QObject>
#include <QSet>
#include <QString>
#include <QThreadPool>

namespace mvreid {

class ImageCache : public QObject {
  Q_OBJECT
public:
  explicit ImageCache(QObject* parent = nullptr, qint64 maxBytes = 512ll << 20);
  ~ImageCache() override;

  // The image if cached; otherwise schedules decoding (imageReady follows) and returns null.
  QImage request(const QString& path);
  // Schedules decoding without waiting for the result (look-ahead).
  void prefetch(const QString& path);
  bool contains(const QString& path) const { return cache_.contains(path); }
  void clear();
  // Blocks until every scheduled decode has finished (tests, screenshots).
  void waitForIdle();

signals:
  // `error` says why `image` is null (empty when it is not).
  void imageReady(const QString& path, const QImage& image, const QString& error);

private:
  void schedule(const QString& path);
  void store(const QString& path, const QImage& image, const QString& error);

  QCache<QString, QImage> cache_;
  QSet<QString> pending_;
  QThreadPool pool_;
};

}  // namespace mvreid
