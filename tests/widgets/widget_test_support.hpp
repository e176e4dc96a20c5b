#pragma once
// Helpers for the Qt Test widget tests: shared data lookup (skip locally, fail in CI) and
// pixel searches in rendered images.

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <optional>

#include <QColor>
#include <QImage>
#include <QPoint>
#include <QSettings>
#include <QStandardPaths>
#include <QString>
#include <QtTest>

#include "synthetic/synthetic_demo.hpp"
#include "support/test_support.hpp"
#include "widgets/main_window.hpp"

// Declares `var` as the path of a shared file, or skips the test (fails it when CI requires
// the shared data).
#define MVREID_QT_SHARED_FILE(var, relative)                                        \
  const std::filesystem::path var = ::mvreid::test::sharedFile(relative);           \
  if (var.empty()) {                                                                \
    if (::mvreid::test::sharedRequired()) {                                         \
      QFAIL("shared data missing (MVREID_REQUIRE_SHARED=1): " relative);           \
    } else {                                                                        \
      QSKIP("shared data not found: " relative);                                    \
    }                                                                               \
  }

namespace mvreid::test {

inline bool colorNear(QRgb pixel, int r, int g, int b, int tolerance) {
  return std::abs(qRed(pixel) - r) <= tolerance && std::abs(qGreen(pixel) - g) <= tolerance &&
         std::abs(qBlue(pixel) - b) <= tolerance;
}

// Pixels within `radius` of `centre` (image coordinates, y down) that satisfy `match`.
inline int countNear(const QImage& image, QPointF centre, int radius, const std::function<bool(QRgb)>& match) {
  int count = 0;
  const int cx = static_cast<int>(std::floor(centre.x()));
  const int cy = static_cast<int>(std::floor(centre.y()));
  for (int y = cy - radius; y <= cy + radius; ++y) {
    for (int x = cx - radius; x <= cx + radius; ++x) {
      if (x >= 0 && y >= 0 && x < image.width() && y < image.height() && (x - cx) * (x - cx) + (y - cy) * (y - cy) <= radius * radius &&
          match(image.pixel(x, y))) {
        ++count;
      }
    }
  }
  return count;
}

// Where image pixel `px` of `cam` lands in a fitted view: the fit transform computed here from
// the widget and image sizes (independently of CameraView's own).
inline QPointF fittedPoint(const QWidget* view, int imageWidth, int imageHeight, double x, double y) {
  const double s = std::min(view->width() / double(imageWidth), view->height() / double(imageHeight));
  const QPointF off((view->width() - imageWidth * s) / 2.0, (view->height() - imageHeight * s) / 2.0);
  return off + QPointF(x + 0.5, y + 0.5) * s;
}

// A widget test's start: settings in Qt's test location, cleared (no layout or recent
// datasets from an earlier run), and a fresh demo of `framesets` frame-sets in `temp`.
inline std::filesystem::path freshSettingsAndDemo(const TempDir& temp, int framesets) {
  QStandardPaths::setTestModeEnabled(true);
  QSettings().clear();
  const std::filesystem::path demo = temp.path() / "demo";
  DemoOptions options;
  options.framesets = framesets;
  writeDemoDataset(demo, options);
  return demo;
}

// Shows `window` at `size`, waits until it is on screen and opens `dataset`; false (with the
// reason in `error`) when any step fails, for QVERIFY2 at the caller.
[[nodiscard]] inline bool showWithDataset(MainWindow& window, const std::filesystem::path& dataset,
                                          QString* error = nullptr, QSize size = {1400, 900}) {
  window.resize(size);
  window.show();
  if (!QTest::qWaitForWindowExposed(&window)) {
    if (error) *error = QStringLiteral("the window was not exposed");
    return false;
  }
  return window.openDataset(QString::fromStdString(dataset.string()), error);
}

}  // namespace mvreid::test
