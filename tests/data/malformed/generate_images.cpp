// Writes the broken images of the malformed corpus (run once by hand; the outputs are committed):
//   g++ -std=c++17 generate_images.cpp -o /tmp/gen $(pkg-config --cflags --libs opencv4) -lz && /tmp/gen images
#include <zlib.h>

#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace {

void put32(std::string& s, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) s += static_cast<char>((v >> shift) & 0xFF);
}

// One PNG chunk with its CRC.
std::string chunk(const std::string& type, const std::string& data) {
  std::string c;
  put32(c, static_cast<std::uint32_t>(data.size()));
  const std::string body = type + data;
  c += body;
  put32(c, static_cast<std::uint32_t>(crc32(0, reinterpret_cast<const Bytef*>(body.data()), static_cast<uInt>(body.size()))));
  return c;
}

// A PNG whose IHDR declares width x height (8-bit RGB) but whose data is one small zlib stream.
std::string declaredPng(std::uint32_t width, std::uint32_t height) {
  std::string ihdr;
  put32(ihdr, width);
  put32(ihdr, height);
  ihdr += std::string("\x08\x02\x00\x00\x00", 5);
  std::string raw(4096, '\0');
  uLongf size = compressBound(static_cast<uLong>(raw.size()));
  std::string packed(size, '\0');
  compress(reinterpret_cast<Bytef*>(packed.data()), &size, reinterpret_cast<const Bytef*>(raw.data()), static_cast<uLong>(raw.size()));
  packed.resize(size);
  return std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", ihdr) + chunk("IDAT", packed) + chunk("IEND", "");
}

void write(const std::string& path, const std::string& bytes) { std::ofstream(path, std::ios::binary) << bytes; }

}  // namespace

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

  // Declared sizes far beyond what the file holds: refused before anything is allocated.
  write(dir + "/declares_20000x20000.png", declaredPng(20000, 20000));
  write(dir + "/declares_0x0.png", declaredPng(0, 0));
  {
    // The header of a real JPEG up to its scan, the frame size patched to 30000x30000, then EOI.
    std::string bytes(jpg.begin(), jpg.end());
    const std::size_t sos = bytes.find("\xFF\xDA");
    std::string head = bytes.substr(0, sos + 64);
    const std::size_t sof = head.find("\xFF\xC0");
    head[sof + 5] = static_cast<char>(30000 >> 8);
    head[sof + 6] = static_cast<char>(30000 & 0xFF);
    head[sof + 7] = static_cast<char>(30000 >> 8);
    head[sof + 8] = static_cast<char>(30000 & 0xFF);
    write(dir + "/declares_30000x30000.jpg", head + "\xFF\xD9");
    // Two thirds of the scan cut out, the end marker kept: OpenCV alone decodes it as grey.
    const std::size_t scan = sos + 2 + ((static_cast<unsigned char>(bytes[sos + 2]) << 8) | static_cast<unsigned char>(bytes[sos + 3]));
    const std::size_t keep = (bytes.size() - 2 - scan) / 3;
    write(dir + "/scan_cut.jpg", bytes.substr(0, scan + keep) + "\xFF\xD9");
  }
  {
    // A real PNG with its image data damaged (CRC recomputed, so only the zlib stream is wrong).
    std::vector<uchar> png;
    cv::imencode(".png", img(cv::Rect(0, 0, 64, 48)), png);
    std::string bytes(png.begin(), png.end());
    const std::size_t idat = bytes.find("IDAT");
    const std::uint32_t length = (static_cast<unsigned char>(bytes[idat - 4]) << 24) | (static_cast<unsigned char>(bytes[idat - 3]) << 16) |
                                 (static_cast<unsigned char>(bytes[idat - 2]) << 8) | static_cast<unsigned char>(bytes[idat - 1]);
    std::string data = bytes.substr(idat + 4, length);
    for (std::size_t i = 2; i < data.size(); i += 7) data[i] = static_cast<char>(data[i] ^ 0x5A);
    write(dir + "/corrupt_data.png", bytes.substr(0, idat - 4) + chunk("IDAT", data) + bytes.substr(idat + 4 + length + 4));
    // The same PNG cut in the middle of its image data.
    write(dir + "/cut_in_data.png", bytes.substr(0, idat + 4 + length / 2));
  }
  return 0;
}
