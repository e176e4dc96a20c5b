// mvreid demo: writes the built-in synthetic demo dataset (labelled "synthetic demo").

#include <charconv>
#include <chrono>
#include <cstdio>
#include <iostream>

#include "cli/command.hpp"
#include "synthetic/demo_people.hpp"
#include "synthetic/demo_rig.hpp"
#include "synthetic/synthetic_demo.hpp"
#include "util/error.hpp"

namespace mvreid::cli {
namespace {

// "WxH" into the demo's image size: two whole numbers and nothing else (sscanf's %d would wrap
// 4294967360 around to 64).
void parseSize(const std::string& text, DemoOptions& demo) {
  const std::size_t x = text.find_first_of("xX");
  int width = 0, height = 0;
  auto whole = [&](std::size_t from, std::size_t to, int& value) {
    const auto [end, error] = std::from_chars(text.data() + from, text.data() + to, value);
    return from < to && error == std::errc() && end == text.data() + to;
  };
  if (x == std::string::npos || !whole(0, x, width) || !whole(x + 1, text.size(), height) || width < 64 || height < 48 ||
      width > 8192 || height > 8192)
    throw Error("", "", "--size", "expected WIDTHxHEIGHT from 64x48 to 8192x8192 but got \"" + text + "\"");
  demo.width = width;
  demo.height = height;
}

void setupDemo(CLI::App& app) {
  struct Options {
    std::string output, size;
    bool quiet = false;
    DemoOptions demo;
  };
  auto options = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "demo", "Generate the built-in synthetic demo dataset (by default 3 cameras, 4 people, 20 frame-sets, 640x480)");
  cmd->add_option("--output,-o", options->output, "Dataset folder to write (must be empty, new, or a dataset)")
      ->required()
      ->check(CLI::Validator([](std::string& s) { return s.empty() ? std::string("an empty folder name") : std::string(); }, "FOLDER"));
  cmd->add_option("--seed", options->demo.seed, "Random seed (the demo is deterministic for a seed)")
      ->check(wholeNumberAtLeast(0))
      ->capture_default_str();
  cmd->add_option("--cameras", options->demo.cameras,
                  "Cameras around the room, all seeing the floor (up to 3: the classic demo's)")
      ->check(CLI::Range(1, synthetic::kMaxDemoCameras))
      ->capture_default_str();
  cmd->add_option("--people", options->demo.people,
                  "People walking (up to 4: each in a quarter of the room; more: a crowd on two ovals)")
      ->check(CLI::Range(1, synthetic::kMaxDemoPeople))
      ->capture_default_str();
  cmd->add_option("--framesets", options->demo.framesets, "Number of frame-sets (2 per second)")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  cmd->add_option("--size", options->size, "Image size WIDTHxHEIGHT (default 640x480; the field of view stays)");
  cmd->add_flag("--quiet,-q", options->quiet, "No progress on stderr");
  cmd->callback([options] {
    DemoOptions demo = options->demo;
    if (!options->size.empty()) parseSize(options->size, demo);
    const Progress progress = interruptibleProgress(options->quiet);
    const auto start = std::chrono::steady_clock::now();
    const Dataset d = writeDemoDataset(options->output, demo, progress);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    nlohmann::json summary = {{"dataset", d.folder.string()},
                              {"name", d.name},
                              {"synthetic", d.synthetic},
                              {"cameras", d.cameras},
                              {"framesets", d.framesets.size()},
                              {"persons", d.persons.size()},
                              {"seed", demo.seed},
                              {"seconds", seconds}};
    emitJson(summary, "-");
  });
}

}  // namespace
MVREID_CLI_COMMAND(setupDemo);
}  // namespace mvreid::cli
