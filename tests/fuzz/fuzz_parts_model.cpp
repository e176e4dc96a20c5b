// The detector model loader on arbitrary bytes (MATLAB 5 .mat through matio): a valid
// model or mvreid::Error, nothing else.

#include <cstdint>

#include "fuzz_input.hpp"
#include "pose/parts_model.hpp"
#include "util/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto path = mvreid::fuzz::writeInput("model.mat", data, size);
  try {
    const mvreid::PartsModel model = mvreid::readPartsModel(path);
    mvreid::validatePartsModel(model);
  } catch (const mvreid::Error&) {
  }
  return 0;
}
