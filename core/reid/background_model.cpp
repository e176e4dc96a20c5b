#include "reid/background_model.hpp"

#include <algorithm>

#include <opencv2/imgproc.hpp>

#include "util/error.hpp"
#include "util/image_file.hpp"

namespace mvreid {

const cv::Mat& BackgroundModel::image(std::size_t camera) const {
  static const cv::Mat none;
  return camera < images.size() ? images[camera] : none;
}

cv::Mat medianImage(const std::vector<cv::Mat>& images, const std::vector<cv::Mat>& exclude) {
  if (images.empty()) throw Error("", "background", "images", "no image to take the median of");
  for (const cv::Mat& m : images)
    if (m.type() != CV_8UC3 || m.size() != images.front().size())
      throw Error("", "background", "images", "every image must be 8-bit BGR and of one size");
  if (!exclude.empty() && exclude.size() != images.size())
    throw Error("", "background", "exclude", "one mask per image expected");
  for (const cv::Mat& m : exclude)
    if (!m.empty() && (m.type() != CV_8UC1 || m.size() != images.front().size()))
      throw Error("", "background", "exclude", "every mask must be 8-bit and of the images' size");
  const std::size_t n = images.size();
  const int rows = images.front().rows, cols = images.front().cols;
  cv::Mat out(images.front().size(), CV_8UC3);
  std::vector<const uchar*> in(n), out_(n);
  std::vector<uchar> v(n);
  std::vector<std::size_t> use(n);
  for (int y = 0; y < rows; ++y) {
    for (std::size_t i = 0; i < n; ++i) {
      in[i] = images[i].ptr<uchar>(y);
      out_[i] = exclude.empty() || exclude[i].empty() ? nullptr : exclude[i].ptr<uchar>(y);
    }
    uchar* o = out.ptr<uchar>(y);
    for (int x = 0; x < cols; ++x) {
      std::size_t m = 0;
      for (std::size_t i = 0; i < n; ++i)
        if (!out_[i] || !out_[i][x]) use[m++] = i;
      if (m == 0)
        for (std::size_t i = 0; i < n; ++i) use[m++] = i;
      for (int c = 0; c < 3; ++c) {
        for (std::size_t k = 0; k < m; ++k) v[k] = in[use[k]][3 * x + c];
        const auto mid = v.begin() + static_cast<std::ptrdiff_t>((m - 1) / 2);
        std::nth_element(v.begin(), mid, v.begin() + static_cast<std::ptrdiff_t>(m));
        o[3 * x + c] = *mid;
      }
    }
  }
  return out;
}

BackgroundModel medianBackground(const Dataset& dataset, int maxFrames, const Progress& progress,
                                 const OccupiedPixels& occupied) {
  const std::size_t count = std::min(dataset.framesets.size(), static_cast<std::size_t>(std::max(maxFrames, 0)));
  if (count < 3)
    throw Error(dataset.folder.string(), "background", "frame-sets",
                "a median background needs at least 3 frame-sets (the dataset has " +
                    std::to_string(dataset.framesets.size()) + ", at most " + std::to_string(maxFrames) +
                    " asked); give empty-scene images instead");
  std::vector<std::size_t> chosen;
  for (std::size_t i = 0; i < count; ++i) chosen.push_back(i * (dataset.framesets.size() - 1) / std::max<std::size_t>(count - 1, 1));
  BackgroundModel model;
  model.source = "median of " + std::to_string(count) + " frame-sets" + (occupied ? ", people left out" : "");
  for (std::size_t c = 0; c < dataset.cameras.size(); ++c) {
    progress(c, dataset.cameras.size(), "background of camera " + dataset.cameras[c]);
    std::vector<cv::Mat> frames, people;
    for (std::size_t i : chosen) {
      progress.throwIfCancelled();
      const FrameSet& fs = dataset.framesets[i];
      if (!fs.images.count(dataset.cameras[c])) continue;
      frames.push_back(loadDatasetImage(dataset, fs, dataset.cameras[c]));
      people.push_back(occupied ? occupied(fs, c) : cv::Mat());
    }
    model.images.push_back(frames.size() >= 3 ? medianImage(frames, people) : cv::Mat());
  }
  progress(dataset.cameras.size(), dataset.cameras.size(), "background done");
  return model;
}

BackgroundModel backgroundFromFolder(const Dataset& dataset, const std::filesystem::path& folder) {
  BackgroundModel model;
  model.source = "empty-scene images in " + folder.string();
  for (std::size_t c = 0; c < dataset.cameras.size(); ++c) {
    const std::string& camera = dataset.cameras[c];
    std::filesystem::path path;
    for (const char* ext : {".png", ".jpg", ".jpeg"})
      if (std::filesystem::is_regular_file(folder / (camera + ext))) {
        path = folder / (camera + ext);
        break;
      }
    if (path.empty())
      throw Error(folder.string(), "camera \"" + camera + "\"", "background", "no " + camera + ".png or " + camera + ".jpg");
    cv::Mat image = readColourImage(path);
    const Camera& cam = dataset.rig.cameras.at(c);
    if (image.cols != cam.width || image.rows != cam.height)
      throw Error(path.string(), "camera \"" + camera + "\"", "background",
                  "is " + std::to_string(image.cols) + "x" + std::to_string(image.rows) + " but the camera is " +
                      std::to_string(cam.width) + "x" + std::to_string(cam.height));
    model.images.push_back(std::move(image));
  }
  return model;
}

cv::Mat foregroundMask(const cv::Mat& image, const cv::Mat& background, const ForegroundOptions& options) {
  if (image.type() != CV_8UC3 || background.type() != CV_8UC3 || image.size() != background.size())
    throw Error("", "foreground", "background", "image and background must be 8-bit BGR and of one size");
  cv::Mat diff, sum;
  cv::absdiff(image, background, diff);
  cv::transform(diff, sum, cv::Matx13f(1.f, 1.f, 1.f));  // CV_8U saturates at 255, far above any threshold
  cv::blur(sum, sum, cv::Size(5, 5));
  cv::Mat mask = sum > options.threshold;
  cv::morphologyEx(mask, mask, cv::MORPH_OPEN, cv::Mat::ones(3, 3, CV_8U));
  return mask;
}

}  // namespace mvreid
