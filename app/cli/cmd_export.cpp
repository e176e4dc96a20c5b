// mvreid export: fused 3D people in other tools' formats (OpenSim TRC, anipose CSV, EasyMocap
// keypoints3d JSON); see core/fusion/fusion_export.hpp for each format's rules.

#include <iostream>

#include "cli/command.hpp"
#include "fusion/fusion_export.hpp"
#include "fusion/fusion_result_io.hpp"
#include "util/error.hpp"
#include "util/json_file.hpp"
#include "util/path_name.hpp"

namespace mvreid::cli {
namespace {

struct ExportOptions {
  std::string results, format, output;
  int person = 0;
};

void runExport(const ExportOptions& o) {
  const ExportFormat format = exportFormatFromName(o.format, "--format");
  const FusionResults results = loadFusionResults(o.results);
  if (!results.complete) std::cerr << "mvreid: " << o.results << " is a partial run (\"complete\": false)\n";
  namespace fs = std::filesystem;
  std::size_t files = 1;
  switch (format) {
    case ExportFormat::Trc: {
      TrcOptions trc;
      trc.person = o.person;
      trc.fileName = o.output == "-" ? "stdout.trc" : fs::path(o.output).filename().string();
      emitText(toTrc(results, trc), o.output);
      break;
    }
    case ExportFormat::Csv: emitText(toAniposeCsv(results), o.output); break;
    case ExportFormat::Json: {
      // A folder of per-frame files, as EasyMocap reads them, committed together.
      if (o.output == "-") throw Error("", "", "--output", "json writes a folder of files: give a folder, not -");
      std::error_code ec;
      if (fs::exists(fs::symlink_status(o.output, ec)) && !fs::is_directory(o.output, ec))
        throw Error(o.output, "", "--output", "exists and is not a folder (json writes a folder of files)");
      const bool created = fs::create_directories(o.output, ec);
      if (!fs::is_directory(o.output, ec)) throw Error(o.output, "", "--output", "cannot create the folder");
      try {
        const auto frames = toEasyMocapKeypoints3d(results);
        OutputTransaction staged;
        for (const auto& [name, json] : frames) {
          checkPathName(name, o.results, "", "frame-set");
          staged.stage(fs::path(o.output) / name, dumpJson(json, -1) + "\n");
        }
        if (interruptFlag()->load()) throw Cancelled();
        staged.commit();
        files = frames.size();
      } catch (...) {
        if (created) fs::remove(o.output, ec);  // a failed export leaves no folder it made
        throw;
      }
      break;
    }
  }
  if (o.output == "-") return;  // the export alone on standard output, no summary
  std::size_t people = 0;
  for (const auto& f : results.framesets) people += f.people.size();
  emitJson({{"output", o.output},
            {"format", o.format},
            {"framesets", results.framesets.size()},
            {"people", people},
            {"files", files},
            {"y_up", format == ExportFormat::Trc ? (results.floor ? "floor of the results" : "rig world turned (y down)")
                                                 : "rig world"}},
           "-");
}

void setupExport(CLI::App& app) {
  auto o = std::make_shared<ExportOptions>();
  CLI::App* cmd = app.add_subcommand("export", "Fused 3D people as OpenSim TRC, anipose CSV or EasyMocap keypoints3d JSON");
  cmd->add_option("--results,-r", o->results, "Fusion results (mvreid fuse --output)")->required();
  cmd->add_option("--format", o->format, "trc (OpenSim, Y up, metres) | csv (anipose) | json (EasyMocap, a folder)")
      ->required();
  cmd->add_option("--output,-o", o->output, "Output file (trc, csv; - for standard output) or folder (json)")
      ->required()
      ->check(CLI::Validator([](std::string& s) { return s.empty() ? std::string("an empty file name") : std::string(); }, "PATH"));
  cmd->add_option("--person", o->person, "trc: the person of each frame-set (its index in the frame-set)")
      ->check(wholeNumberAtLeast(0))
      ->capture_default_str();
  cmd->callback([o] { runExport(*o); });
}

}  // namespace
MVREID_CLI_COMMAND(setupExport);
}  // namespace mvreid::cli
