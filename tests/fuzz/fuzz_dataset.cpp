// dataset.json, annotations.json and stored detections parsing on arbitrary bytes: a value or mvreid::Error.

#include <cstdint>
#include <string>

#include "dataset/annotations.hpp"
#include "dataset/dataset.hpp"
#include "detection/detection_source_io.hpp"
#include "util/error.hpp"
#include "util/json_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace mvreid;
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  Json json;
  try {
    json = parseJson(bytes, "fuzz.json");
  } catch (const Error&) {
    return 0;
  }
  try {
    const Dataset d = datasetFromJson(json, "dataset.json");
    DatasetLoadOptions noImages;
    noImages.checkImages = false;
    noImages.checkImageSizes = false;
    validateDataset(d, noImages);
  } catch (const Error&) {
  }
  try {
    const Annotations a = annotationsFromJson(json, "annotations.json");
    (void)annotationsToJson(a);
  } catch (const Error&) {
  }
  try {
    const DetectionSource s = detectionSourceFromJson(json, "detections.json");
    (void)detectionSourceToJson(s);
  } catch (const Error&) {
  }
  return 0;
}
