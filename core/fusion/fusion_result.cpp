#include "fusion/fusion_result.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "util/error.hpp"

namespace mvreid {

const FrameSetFusionRecord* FusionResults::find(int frameset) const {
  for (const auto& f : framesets)
    if (f.frameset == frameset) return &f;
  return nullptr;
}

double medianFramePeriod(std::vector<double> times) {
  std::sort(times.begin(), times.end());
  std::vector<double> steps;
  for (std::size_t i = 1; i < times.size(); ++i)
    if (times[i] > times[i - 1]) steps.push_back(times[i] - times[i - 1]);
  if (steps.empty()) return 1.0;
  std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
  return steps[steps.size() / 2];
}

double FusionResults::framePeriod() const {
  std::vector<double> times;
  for (const auto& f : framesets)
    if (f.timestamp) times.push_back(*f.timestamp);
  return medianFramePeriod(std::move(times));
}

std::vector<Skeleton3D> FusionResults::skeletons() const {
  std::vector<Skeleton3D> out;
  for (const auto& f : framesets)
    for (const auto& p : f.people) out.push_back(p.pose.skeleton);
  return out;
}

FusedPersonRecord makePersonRecord(int index, const FusedPerson& person) {
  FusedPersonRecord r;
  r.person = index;
  r.pose = person.pose;
  r.associationErrorFraction = person.track.errorFraction;
  r.bestDetection.resize(person.candidates.size());
  r.sourcePerson.resize(person.candidates.size());
  for (std::size_t v = 0; v < person.candidates.size(); ++v)
    if (!person.candidates[v].empty()) r.bestDetection[v] = person.candidates[v].front().skeleton;
  return r;
}

std::string fusionDatasetLabel(const Dataset& dataset) {
  std::string label = dataset.name.empty() ? dataset.folder.filename().string() : dataset.name;
  if (dataset.isSynthetic()) label += " (" + dataset.synthetic + ")";
  return label;
}

void checkFusionResultsMatchDataset(const FusionResults& results, const Dataset& dataset, const std::string& file) {
  const std::string of = " of the dataset " + dataset.folder.string();
  // Two recordings of one rig share cameras and frame times (two demos of other seeds do).
  if (!results.dataset.empty() && results.dataset != fusionDatasetLabel(dataset))
    throw Error(file, "", "dataset",
                "\"" + results.dataset + "\", but the dataset " + dataset.folder.string() + " is \"" +
                    fusionDatasetLabel(dataset) + "\": results of another recording?");
  for (const auto& cam : results.cameras)
    if (!dataset.cameraIndex(cam)) throw Error(file, "camera \"" + cam + "\"", "cameras", "not a camera" + of);
  for (const auto& f : results.framesets) {
    const std::string item = "frame-set " + std::to_string(f.frameset);
    const FrameSet* fs = dataset.findFrameSet(f.frameset);
    if (!fs) throw Error(file, item, "frameset", "not a frame-set" + of);
    // Timestamps go through JSON unchanged; a microsecond covers any rounding on the way.
    if (f.timestamp && std::abs(*f.timestamp - fs->timestamp) > 1e-6) {
      const auto seconds = [](double t) {
        char text[64];
        std::snprintf(text, sizeof text, "%.6f s", t);
        return std::string(text);
      };
      throw Error(file, item, "timestamp",
                  seconds(*f.timestamp) + ", but the frame-set" + of + " was taken at " + seconds(fs->timestamp) +
                      ": results of another recording?");
    }
  }
}

}  // namespace mvreid
