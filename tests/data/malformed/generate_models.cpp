// Writes the broken detector models and the truncated video of the malformed corpus (run once by
// hand; the outputs are committed):
//   g++ -std=c++17 generate_models.cpp -o /tmp/genm $(pkg-config --cflags --libs matio opencv4) && /tmp/genm .
// Every model is a tiny 3-part tree built from scratch (3x3 filters, one mixture per part) with one
// defect, so each case fails for exactly the reason it is named after.
#include <matio.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

namespace fs = std::filesystem;

namespace {

constexpr std::size_t kChannels = 32;  // HOG feature dimensions the detector expects

matvar_t* array(std::vector<std::size_t> dims, const std::vector<double>& v) {
  return Mat_VarCreate(nullptr, MAT_C_DOUBLE, MAT_T_DOUBLE, static_cast<int>(dims.size()), dims.data(),
                       const_cast<double*>(v.data()), 0);
}
matvar_t* scalar(double x) { return array({1, 1}, {x}); }

// 1 x n struct array; elems[i][f] is field names[f] of element i (ownership passes to the struct).
matvar_t* structArray(const std::vector<std::string>& names, const std::vector<std::vector<matvar_t*>>& elems,
                      const char* varName = nullptr) {
  std::vector<const char*> cn;
  for (const auto& n : names) cn.push_back(n.c_str());
  std::size_t dims[2] = {1, elems.size()};
  matvar_t* s = Mat_VarCreateStruct(varName, 2, dims, cn.data(), static_cast<unsigned>(cn.size()));
  for (std::size_t i = 0; i < elems.size(); ++i)
    for (std::size_t f = 0; f < names.size(); ++f) Mat_VarSetStructFieldByName(s, cn[f], i, elems[i][f]);
  return s;
}

struct Spec {
  std::vector<int> parents = {0, 1, 2};           // 1-based, 0 = root (MATLAB convention)
  std::vector<int> filterIds = {1, 2, 3};         // 1-based into filters
  std::vector<std::size_t> channels = {kChannels, kChannels, kChannels};
  std::size_t defWeights = 4;
  bool withFilters = true;
};

// model.{bias, filters, defs, components, maxsize, interval, sbin, thresh}; part k>1 uses bias k and
// deformation k-1 (1x1 pair tables: one mixture each).
matvar_t* model(const Spec& s) {
  const std::size_t n = s.parents.size();
  std::vector<std::vector<matvar_t*>> filters, bias, defs, parts;
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<double> w(3 * 3 * s.channels[i]);
    for (std::size_t j = 0; j < w.size(); ++j) w[j] = 0.01 * static_cast<double>((j * 7 + i) % 11) - 0.05;
    filters.push_back({array({3, 3, s.channels[i]}, w)});
    bias.push_back({scalar(i == 0 ? 0.5 : -0.1 * static_cast<double>(i))});
    if (i > 0) {
      std::vector<double> dw = {0.01, 0, 0.01, 0, 0};
      dw.resize(s.defWeights);
      defs.push_back({array({1, s.defWeights}, dw), array({1, 3}, {1, 2, 0})});
    }
    const bool root = i == 0;
    parts.push_back({scalar(static_cast<double>(i + 1)), scalar(s.filterIds[i]),
                     root ? array({0, 0}, {}) : scalar(static_cast<double>(i)), scalar(s.parents[i])});
  }
  std::size_t one[2] = {1, 1};
  matvar_t* cell = Mat_VarCreate(nullptr, MAT_C_CELL, MAT_T_CELL, 2, one, nullptr, 0);
  Mat_VarSetCell(cell, 0, structArray({"biasid", "filterid", "defid", "parent"}, parts));
  std::vector<std::string> names = {"bias", "defs", "components", "maxsize", "interval", "sbin", "thresh"};
  std::vector<matvar_t*> values = {structArray({"w"}, bias), structArray({"w", "anchor"}, defs), cell,
                                   array({1, 2}, {3, 3}), scalar(5), scalar(4), scalar(-1)};
  if (s.withFilters) {
    names.push_back("filters");
    values.push_back(structArray({"w"}, filters));
  } else {
    for (auto& f : filters) Mat_VarFree(f[0]);
  }
  return structArray(names, {values}, "model");
}

void write(const fs::path& path, matvar_t* var) {
  mat_t* mat = Mat_CreateVer(path.c_str(), nullptr, MAT_FT_MAT5);
  Mat_VarWrite(mat, var, MAT_COMPRESSION_NONE);
  Mat_VarFree(var);
  Mat_Close(mat);
}

void truncate(const fs::path& path, double fraction) {
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(bytes.size() * fraction));
}

std::uint32_t be32(const std::string& b, std::size_t at) {
  return (std::uint32_t(std::uint8_t(b[at])) << 24) | (std::uint32_t(std::uint8_t(b[at + 1])) << 16) |
         (std::uint32_t(std::uint8_t(b[at + 2])) << 8) | std::uint32_t(std::uint8_t(b[at + 3]));
}
void putBe32(std::string& b, std::size_t at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) b[at + i] = static_cast<char>((v >> (24 - 8 * i)) & 0xFF);
}

// Adds `shift` to every chunk offset (stco) below the atoms in [begin, end).
void shiftChunkOffsets(std::string& b, std::size_t begin, std::size_t end, std::uint32_t shift) {
  for (std::size_t at = begin; at + 8 <= end;) {
    const std::uint32_t size = be32(b, at);
    const std::string type = b.substr(at + 4, 4);
    if (size < 8) break;
    if (type == "trak" || type == "mdia" || type == "minf" || type == "stbl") shiftChunkOffsets(b, at + 8, at + size, shift);
    if (type == "stco") {
      const std::uint32_t n = be32(b, at + 12);
      for (std::uint32_t i = 0; i < n; ++i) putBe32(b, at + 16 + 4 * i, be32(b, at + 16 + 4 * i) + shift);
    }
    at += size;
  }
}

// Moves the index (moov) in front of the frames (mdat), as streaming-friendly writers do, so a file
// cut short still opens and the loss shows only as missing frames.
void moveIndexToFront(const fs::path& path) {
  std::string b;
  {
    std::ifstream in(path, std::ios::binary);
    b.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  std::string head, moov, rest;
  for (std::size_t at = 0; at + 8 <= b.size();) {
    const std::uint32_t size = be32(b, at);
    const std::string atom = b.substr(at, size);
    const std::string type = atom.substr(4, 4);
    if (type == "ftyp") head += atom;
    else if (type == "moov") moov = atom;
    else rest += atom;
    at += size;
  }
  shiftChunkOffsets(moov, 8, moov.size(), static_cast<std::uint32_t>(moov.size()));
  std::ofstream(path, std::ios::binary | std::ios::trunc) << head << moov << rest;
}

}  // namespace

int main(int argc, char** argv) {
  const fs::path root = argc > 1 ? argv[1] : ".";
  const fs::path dir = root / "model";
  fs::create_directories(dir);

  write(dir / "valid_tiny.mat", model({}));  // the base every case is a variant of (must load)

  write(dir / "truncated.mat", model({}));
  truncate(dir / "truncated.mat", 0.6);

  Spec s;
  s.withFilters = false;
  write(dir / "missing_filters.mat", model(s));

  s = {};
  s.channels[1] = 31;
  write(dir / "filter_wrong_size.mat", model(s));

  s = {};
  s.parents = {0, 3, 2};  // part 2 -> part 3 -> part 2
  write(dir / "tree_cycle.mat", model(s));

  s = {};
  s.parents = {0, 1, 7};
  write(dir / "parent_out_of_range.mat", model(s));

  s = {};
  s.parents = {1, 1, 2};
  write(dir / "root_has_parent.mat", model(s));

  s = {};
  s.filterIds = {1, 2, 9};
  write(dir / "filterid_out_of_range.mat", model(s));

  s = {};
  s.defWeights = 3;
  write(dir / "deformation_wrong_size.mat", model(s));

  {
    matvar_t* v = scalar(1);
    v->name = strdup("model");
    write(dir / "model_not_a_struct.mat", v);
  }
  {
    matvar_t* v = scalar(1);
    v->name = strdup("weights");
    write(dir / "no_model_variable.mat", v);
  }
  std::ofstream(dir / "not_a_mat_file.mat") << "This is a text file with a .mat name, not a MATLAB MAT-file; it is long enough "
                                              "to fill the 128-byte header a MAT-file would start with................\n";

  // Pose2Sim recordings whose only video is cut short: once with the index at the end (recording
  // stopped before it was written: the file does not open), once with the index in front (the
  // file opens but frames are missing). Both share the calibration written by hand.
  const bool keep = argc > 2 && std::string(argv[2]) == "--keep-video";  // to check whole videos import
  for (const bool indexFirst : {false, true}) {
    const fs::path rec = root / (indexFirst ? "video/truncated_frames" : "video/truncated_video");
    fs::create_directories(rec / "videos");
    if (indexFirst) {
      fs::create_directories(rec / "calibration");
      fs::copy_file(root / "video/truncated_video/calibration/Calib.qca.txt", rec / "calibration/Calib.qca.txt",
                    fs::copy_options::overwrite_existing);
    }
    const fs::path video = rec / "videos/cam01.mp4";
    {
      cv::VideoWriter w(video.string(), cv::VideoWriter::fourcc('m', 'p', '4', 'v'), 10, cv::Size(64, 48));
      if (!w.isOpened()) {
        std::fprintf(stderr, "cannot write %s\n", video.c_str());
        return 1;
      }
      for (int i = 0; i < 20; ++i) {
        cv::Mat frame(48, 64, CV_8UC3, cv::Scalar(40, 80, 120));
        cv::circle(frame, cv::Point(8 + 2 * i, 24), 6, cv::Scalar(255, 255, 255), -1);
        w.write(frame);
      }
    }
    if (indexFirst) moveIndexToFront(video);
    if (!keep) truncate(video, indexFirst ? 0.7 : 0.5);
  }
  return 0;
}
