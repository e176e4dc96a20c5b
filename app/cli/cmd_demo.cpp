// mvreid demo: writes the built-in synthetic demo dataset (labelled "synthetic demo").

#include <chrono>
#include <iostream>

#include "cli/command.hpp"
#include "dataset/synthetic_demo.hpp"

namespace mvreid::cli {
namespace {

void setupDemo(CLI::App& app) {
  struct Options {
    std::string output;
    std::uint64_t seed = 1;
    int framesets = 20;
    bool quiet = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("demo", "Generate the built-in synthetic demo dataset (3 cameras, 4 people)");
  cmd->add_option("--output,-o", options->output, "Dataset folder to write (must be empty, new, or a dataset)")->required();
  cmd->add_option("--seed", options->seed, "Random seed (the demo is deterministic for a seed)")->check(wholeNumberAtLeast(0));
  cmd->add_option("--framesets", options->framesets, "Number of frame-sets (2 per second)")->check(CLI::Range(1, 10000));
  cmd->add_flag("--quiet,-q", options->quiet, "No progress on stderr");
  cmd->callback([options] {
    DemoOptions demo;
    demo.seed = options->seed;
    demo.framesets = options->framesets;
    Progress progress;
    if (!options->quiet) {
      progress.report = [](std::size_t done, std::size_t total, const std::string& label) {
        std::cerr << "\r" << label << " " << done << "/" << total << std::flush;
        if (done == total) std::cerr << "\n";
      };
    }
    const auto start = std::chrono::steady_clock::now();
    const Dataset d = writeDemoDataset(options->output, demo, progress);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    nlohmann::json summary = {{"dataset", d.folder.string()},
                              {"name", d.name},
                              {"synthetic", d.synthetic},
                              {"cameras", d.cameras},
                              {"framesets", d.framesets.size()},
                              {"persons", d.persons.size()},
                              {"seed", options->seed},
                              {"seconds", seconds}};
    emitJson(summary, "-");
  });
}

}  // namespace
MVREID_CLI_COMMAND(setupDemo);
}  // namespace mvreid::cli
