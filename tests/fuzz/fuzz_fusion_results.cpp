// The fusion results reader (fuse's output, read by eval-pose, reid and the studio) on arbitrary
// bytes: results or mvreid::Error, never a crash or another exception (nlohmann's type errors
// included).

#include <cstdint>
#include <string>

#include "fusion/fusion_result_io.hpp"
#include "util/error.hpp"
#include "util/json_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace mvreid;
  try {
    const Json json = parseJson(std::string(reinterpret_cast<const char*>(data), size), "results.json");
    const FusionResults results = fusionResultsFromJson(json, "results.json");
    (void)dumpJson(fusionResultsToJson(results));
  } catch (const Error&) {
  }
  return 0;
}
