#pragma once
// A dataset of two 64x48 cameras (camA, camB) and two frame-sets, its images not needed (tests
// load it without them): for the tests of what is written into a dataset folder.

#include <filesystem>
#include <string>

#include "dataset/dataset.hpp"

namespace mvreid::test {

inline Dataset twoCameraDataset(const std::filesystem::path& folder, const std::string& name) {
  Dataset d;
  d.folder = folder;
  d.name = name;
  d.cameras = {"camA", "camB"};
  for (const char* id : {"camA", "camB"}) {
    Camera c;
    c.id = id;
    c.width = 64;
    c.height = 48;
    d.rig.cameras.push_back(c);
  }
  for (int i = 0; i < 2; ++i) {
    FrameSet f;
    f.index = i;
    f.timestamp = i;
    for (const char* id : {"camA", "camB"}) f.images[id] = std::string(id) + ".png";
    d.framesets.push_back(f);
  }
  return d;
}

}  // namespace mvreid::test
