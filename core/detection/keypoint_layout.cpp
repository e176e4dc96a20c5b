#include "detection/keypoint_layout.hpp"

#include <algorithm>
#include <array>

#include "util/error.hpp"

namespace mvreid {
namespace {

using Names = std::vector<std::string>;

// OpenPose's output documentation (BODY_25, COCO) and its experimental BODY_25B model; the COCO
// keypoint order of MMPose/Detectron2; Halpe's 26 body keypoints as RTMPose and AlphaPose write them.
const Names& names(KeypointLayout layout) {
  static const Names body25 = {"nose",          "neck",           "right_shoulder", "right_elbow",    "right_wrist",
                               "left_shoulder", "left_elbow",     "left_wrist",     "mid_hip",        "right_hip",
                               "right_knee",    "right_ankle",    "left_hip",       "left_knee",      "left_ankle",
                               "right_eye",     "left_eye",       "right_ear",      "left_ear",       "left_big_toe",
                               "left_small_toe", "left_heel",     "right_big_toe",  "right_small_toe", "right_heel"};
  static const Names coco17 = {"nose",          "left_eye",       "right_eye",      "left_ear",      "right_ear",
                               "left_shoulder", "right_shoulder", "left_elbow",     "right_elbow",   "left_wrist",
                               "right_wrist",   "left_hip",       "right_hip",      "left_knee",     "right_knee",
                               "left_ankle",    "right_ankle"};
  static const Names body25b = [] {
    Names n = coco17;
    for (const char* s : {"upper_neck", "head_top", "left_big_toe", "left_small_toe", "left_heel", "right_big_toe",
                          "right_small_toe", "right_heel"})
      n.push_back(s);
    return n;
  }();
  static const Names coco18 = {"nose",       "neck",      "right_shoulder", "right_elbow", "right_wrist",
                               "left_shoulder", "left_elbow", "left_wrist",  "right_hip",   "right_knee",
                               "right_ankle", "left_hip",  "left_knee",      "left_ankle",  "right_eye",
                               "left_eye",    "right_ear", "left_ear"};
  static const Names halpe26 = [] {
    Names n = coco17;
    for (const char* s : {"head_top", "neck", "mid_hip", "left_big_toe", "right_big_toe", "left_small_toe",
                          "right_small_toe", "left_heel", "right_heel"})
      n.push_back(s);
    return n;
  }();
  switch (layout) {
    case KeypointLayout::Body25: return body25;
    case KeypointLayout::Body25B: return body25b;
    case KeypointLayout::Coco18: return coco18;
    case KeypointLayout::Halpe26: return halpe26;
    case KeypointLayout::Coco17: return coco17;
  }
  return coco17;
}

constexpr std::array<KeypointLayout, 5> kLayouts = {KeypointLayout::Body25, KeypointLayout::Body25B,
                                                    KeypointLayout::Coco18, KeypointLayout::Halpe26,
                                                    KeypointLayout::Coco17};

// Per joint the alternatives, first found wins; an alternative is one keypoint or the midpoint
// of several, all of which must be found.
using Rule = std::vector<std::vector<int>>;

std::array<Rule, kJointCount> rulesFor(const Names& layout) {
  auto index = [&](const std::string& name) {
    const auto it = std::find(layout.begin(), layout.end(), name);
    return it == layout.end() ? -1 : static_cast<int>(it - layout.begin());
  };
  auto has = [&](const std::string& name) { return index(name) >= 0; };
  std::array<Rule, kJointCount> rules;
  // Chosen per layout, not per detection, so a joint does not jump between two definitions.
  if (has("head_top")) {
    rules[0] = {{index("head_top")}};
  } else {
    rules[0] = {{index("left_ear"), index("right_ear")}, {index("left_eye"), index("right_eye")}, {index("nose")}};
  }
  if (has("neck")) {
    rules[1] = {{index("neck")}};
  } else if (has("upper_neck")) {
    rules[1] = {{index("upper_neck")}};
  } else {
    rules[1] = {{index("left_shoulder"), index("right_shoulder")}};
  }
  for (int j = 2; j < kJointCount; ++j) rules[j] = {{index(std::string(jointName(j)))}};
  return rules;
}

Skeleton2D applyRules(const std::array<Rule, kJointCount>& rules, const std::vector<Keypoint>& keypoints) {
  Skeleton2D s;
  for (int j = 0; j < kJointCount; ++j) {
    for (const auto& alternative : rules[j]) {
      Eigen::Vector2d sum = Eigen::Vector2d::Zero();
      double confidence = 1.0;
      bool found = !alternative.empty();
      for (int k : alternative) {
        if (k < 0 || k >= static_cast<int>(keypoints.size()) || !(keypoints[k].confidence > 0)) {
          found = false;
          break;
        }
        sum += Eigen::Vector2d(keypoints[k].x, keypoints[k].y);
        confidence = std::min(confidence, keypoints[k].confidence);
      }
      if (!found) continue;
      s.joints[j] = sum / static_cast<double>(alternative.size());
      s.valid[j] = true;
      s.confidence[j] = confidence;
      break;
    }
    if (!s.valid[j]) s.confidence[j] = 0.0;
  }
  return s;
}

}  // namespace

std::string_view keypointLayoutName(KeypointLayout layout) {
  switch (layout) {
    case KeypointLayout::Body25: return "body_25";
    case KeypointLayout::Body25B: return "body_25b";
    case KeypointLayout::Coco18: return "coco_18";
    case KeypointLayout::Halpe26: return "halpe_26";
    case KeypointLayout::Coco17: return "coco_17";
  }
  return "coco_17";
}

KeypointLayout keypointLayoutFromName(std::string_view name, const std::string& field) {
  std::string known;
  for (KeypointLayout l : kLayouts) {
    if (name == keypointLayoutName(l)) return l;
    known += (known.empty() ? "" : ", ") + std::string(keypointLayoutName(l));
  }
  throw Error("", "", field, "expected one of " + known + " but got \"" + std::string(name) + "\"");
}

int keypointCount(KeypointLayout layout) { return static_cast<int>(names(layout).size()); }

const std::vector<std::string>& keypointNames(KeypointLayout layout) { return names(layout); }

Skeleton2D mapKeypoints(KeypointLayout layout, const std::vector<Keypoint>& keypoints) {
  static const auto rules = [] {
    std::array<std::array<Rule, kJointCount>, kLayouts.size()> r;
    for (std::size_t i = 0; i < kLayouts.size(); ++i) r[i] = rulesFor(names(kLayouts[i]));
    return r;
  }();
  if (static_cast<int>(keypoints.size()) != keypointCount(layout))
    throw Error("", "", "keypoints",
                "expected " + std::to_string(keypointCount(layout)) + " keypoints for " +
                    std::string(keypointLayoutName(layout)) + " but got " + std::to_string(keypoints.size()));
  return applyRules(rules[static_cast<std::size_t>(layout)], keypoints);
}

Skeleton2D mapNamedKeypoints(const KeypointMapping& mapping, const std::vector<std::string>& names,
                             const std::vector<Keypoint>& keypoints) {
  std::array<Rule, kJointCount> rules;
  for (int j = 0; j < kJointCount; ++j) {
    std::vector<int> alternative;
    for (const auto& n : mapping.sources[j]) {
      const auto it = std::find(names.begin(), names.end(), n);
      alternative.push_back(it == names.end() ? -1 : static_cast<int>(it - names.begin()));
    }
    if (!alternative.empty()) rules[j] = {alternative};
  }
  return applyRules(rules, keypoints);
}

}  // namespace mvreid
