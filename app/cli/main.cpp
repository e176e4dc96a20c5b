// mvreid: the command-line driver. Subcommands register themselves (command.hpp).

#include <charconv>
#include <iostream>
#include <system_error>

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

CLI::Validator wholeNumberAtLeast(long long minimum) {
  return CLI::Validator(
      [minimum](std::string& text) -> std::string {
        const char* begin = text.data();
        const char* end = begin + text.size();
        // Unsigned parsing for the non-negative ones, so 64-bit seeds fit.
        bool fits = false;
        if (!text.empty() && text[0] == '-') {
          long long value = 0;
          const auto [stop, error] = std::from_chars(begin, end, value);
          fits = error == std::errc() && stop == end && value >= minimum;
        } else {
          unsigned long long value = 0;
          const auto [stop, error] = std::from_chars(begin, end, value);
          fits = error == std::errc() && stop == end && (minimum <= 0 || value >= static_cast<unsigned long long>(minimum));
        }
        return fits ? std::string() : "expected a whole number >= " + std::to_string(minimum) + " but got \"" + text + "\"";
      },
      "INT>=" + std::to_string(minimum));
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
