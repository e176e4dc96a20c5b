// mvreid pck: accuracy of the parts-based detector on the PARSE benchmark (PCK and PCP).

#include <cstdio>
#include <memory>

#include <opencv2/core.hpp>

#include "cli/command.hpp"
#include "util/index_list.hpp"
#include "evaluation/parse_evaluation.hpp"
#include "pose/parts_detector.hpp"
#include "pose/parts_model_cache.hpp"
#include "util/error.hpp"
#include "util/image_file.hpp"

namespace mvreid::cli {
namespace {

struct PckOptions {
  std::string model, parse, split = "test", images, output;
  double threshold = -1.0;
  int threads = 2;
};

void runPck(const PckOptions& o) {
  std::vector<int> ids;
  if (!o.images.empty()) {
    checkIndexList(o.images, "--images");
  } else if (o.split == "test") {
    for (int i = 101; i <= 305; ++i) ids.push_back(i);
  } else if (o.split == "train") {
    for (int i = 1; i <= 100; ++i) ids.push_back(i);
  } else if (o.split == "all") {
    for (int i = 1; i <= 305; ++i) ids.push_back(i);
  } else {
    throw Error("", "", "--split", "expected test, train or all, got \"" + o.split + "\"");
  }
  const std::filesystem::path dir(o.parse);
  const auto labels = readParseLabels(dir / "labels.mat");
  if (!o.images.empty()) {
    std::vector<int> numbers;
    for (int i = 1; i <= static_cast<int>(labels.size()); ++i) numbers.push_back(i);
    ids = parseIndexList(o.images, "--images", &numbers, "image");
  }
  const PartsDetector detector(loadPartsModel(o.model));
  if (detector.model().partCount() != 26)
    throw Error(o.model, "", "model.components", "PARSE evaluation needs the 26-part full-body model");
  DetectOptions opt;
  opt.downscale = false;  // PARSE images are evaluated at their own size, as the original does
  opt.threshold = o.threshold;
  opt.topK = 1;
  opt.threads = o.threads;
  std::vector<ParsePose> truth, preds(ids.size());
  std::vector<const ParsePose*> predicted;
  nlohmann::json perImage = nlohmann::json::array();
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const int id = ids[k];
    if (id < 1 || id > static_cast<int>(labels.size()))
      throw Error((dir / "labels.mat").string(), "image " + std::to_string(id), "ptsAll", "no such image");
    char name[32];
    std::snprintf(name, sizeof name, "im%04d.jpg", id);
    const auto path = dir / name;
    // Grey images (the benchmark sets hold some) are converted to colour; truncated or
    // undecodable ones fail with the reason.
    const cv::Mat image = readColourImage(path);
    const auto cands = detector.detect(image, opt);
    truth.push_back(labels[id - 1]);
    if (cands.empty()) {
      predicted.push_back(nullptr);
      perImage.push_back({{"image", id}, {"score", nullptr}});
    } else {
      preds[k] = toParsePose(cands[0].skeleton);
      predicted.push_back(&preds[k]);
      perImage.push_back({{"image", id}, {"score", cands[0].score}});
    }
  }
  const ParseAccuracy acc = evaluateParse(predicted, truth);
  nlohmann::json j;
  j["model"] = o.model;
  j["images"] = acc.images;
  j["threshold"] = o.threshold;
  j["joint_order"] = parseJointNames();
  nlohmann::json pck;
  for (std::size_t a = 0; a < acc.alphas.size(); ++a) {
    nlohmann::json per;
    for (int i = 0; i < kParseJointCount; ++i) per[parseJointNames()[i]] = acc.pck[a][i];
    char key[32];
    std::snprintf(key, sizeof key, "alpha_%.1f", acc.alphas[a]);
    pck[key] = {{"per_joint", per}, {"mean", acc.pckMean[a]}};
  }
  j["pck"] = pck;
  j["pck"]["normalisation"] = "larger side of the ground-truth joints' bounding box";
  nlohmann::json ep, av;
  for (std::size_t s = 0; s < parseSticks().size(); ++s) {
    ep[parseSticks()[s].name] = acc.pcpEndpoint[s];
    av[parseSticks()[s].name] = acc.pcpAverage[s];
  }
  j["pcp"] = {{"endpoint_rule", {{"per_stick", ep}, {"mean", acc.pcpEndpointMean}}},
              {"average_endpoint_rule", {{"per_stick", av}, {"mean", acc.pcpAverageMean}}}};
  j["per_image"] = perImage;
  emitJson(j, o.output);
}

void setupPck(CLI::App& app) {
  auto o = std::make_shared<PckOptions>();
  auto* cmd = app.add_subcommand(
      "pck",
      "PCK (alpha 0.1 and 0.2, normalised by the larger side of the ground-truth bounding box) and PCP\n"
      "(endpoint rule: both stick ends within half the stick length; average-endpoint rule: their mean\n"
      "distance within half the length) of the best detection per PARSE image, as JSON.");
  cmd->add_option("--model", o->model, "Model .mat (PARSE_model.mat)")->required();
  cmd->add_option("--parse", o->parse, "PARSE folder with im0001.jpg .. im0305.jpg and labels.mat")->required();
  cmd->add_option("--split", o->split, "test (images 101-305), train (1-100) or all")->capture_default_str();
  cmd->add_option("--images", o->images, "Image numbers instead of a split, e.g. 101-110,120");
  cmd->add_option("--threshold", o->threshold, "Root score threshold")->capture_default_str();
  cmd->add_option("--threads", o->threads, "Threads")->capture_default_str();
  cmd->add_option("--output", o->output, "Write the JSON here instead of stdout")->check(outputFile());
  cmd->callback([o] { runPck(*o); });
}

MVREID_CLI_COMMAND(setupPck);

}  // namespace
}  // namespace mvreid::cli
