// Writes the broken images of the malformed corpus (run once by hand; the outputs are committed):
//   g++ -std=c++17 generate_images.cpp -o /tmp/gen $(pkg-config --cflags --libs opencv4) && /tmp/gen images
#include <fstream>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : ".";
  cv::Mat img(240, 320, CV_8UC3);
  cv::randu(img, 0, 255);
  cv::GaussianBlur(img, img, cv::Size(9, 9), 3);
  std::vector<uchar> jpg;
  cv::imencode(".jpg", img, jpg, {cv::IMWRITE_JPEG_QUALITY, 60});
  std::ofstream(dir + "/truncated.jpg", std::ios::binary).write(reinterpret_cast<const char*>(jpg.data()), jpg.size() / 3);
  std::ofstream(dir + "/zero_size.jpg", std::ios::binary);
  std::ofstream(dir + "/not_an_image.png", std::ios::binary) << "this is text, not a PNG\n";
  cv::imwrite(dir + "/one_pixel.png", cv::Mat(1, 1, CV_8UC3, cv::Scalar(10, 20, 30)));
  cv::Mat deep;
  img(cv::Rect(0, 0, 64, 48)).convertTo(deep, CV_16UC3, 257);
  cv::imwrite(dir + "/sixteen_bit.png", deep);
  cv::Mat grey;
  cv::cvtColor(img(cv::Rect(0, 0, 64, 48)), grey, cv::COLOR_BGR2GRAY);
  cv::imwrite(dir + "/grey.png", grey);
  return 0;
}
