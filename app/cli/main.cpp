// mvreid: the command-line driver. Subcommands register themselves (command.hpp).

#include <iostream>

#include <opencv2/core/utility.hpp>

#include "cli/command.hpp"
#include "util/error.hpp"
#include "util/json_file.hpp"

namespace mvreid::cli {

std::vector<Setup>& commandRegistry() {
  static std::vector<Setup> registry;
  return registry;
}

void emitJson(const nlohmann::json& json, const std::string& output) {
  if (output.empty() || output == "-") {
    std::cout << json.dump(2) << "\n";
  } else {
    writeJsonFileAtomic(output, json);
  }
}

}  // namespace mvreid::cli

int main(int argc, char** argv) {
  CLI::App app{"mvreid: people re-identification in calibrated multi-camera networks"};
  app.set_version_flag("--version", std::string("mvreid ") + MVREID_VERSION);
  app.require_subcommand(1);
  app.fallthrough(false);
  for (const auto& setup : mvreid::cli::commandRegistry()) setup(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const mvreid::Cancelled&) {
    std::cerr << "mvreid: cancelled\n";
    return 130;
  } catch (const mvreid::Error& e) {
    std::cerr << "mvreid: " << e.what() << "\n";
    return 1;
  } catch (const cv::Exception& e) {
    std::cerr << "mvreid: OpenCV: " << e.err << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "mvreid: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
