#include "pose/matio_library.hpp"

#include <mutex>

#include "util/error.hpp"
#include "util/plugin_library.hpp"

namespace mvreid {
namespace {

thread_local std::string g_message;
void logMessage(int /*level*/, char* message) {
  if (message) g_message = message;
}

struct Loaded {
  MatioLibrary library;
  std::string problem;  // why it could not be loaded ("" when loaded)
};

Loaded load() {
  Loaded l;
  const PluginLibrary library = openSystemLibrary("the matio library", kMatioLibraryName, "MVREID_MATIO_LIBRARY");
  if (!library.problem.empty()) {
    l.problem = library.problem;
    return l;
  }
  MatioLibrary& m = l.library;
  decltype(&::Mat_LogInitFunc) logInit = nullptr;
  if (!bindPluginFunction(library, "Mat_Open", m.open) || !bindPluginFunction(library, "Mat_Close", m.close) ||
      !bindPluginFunction(library, "Mat_VarRead", m.varRead) || !bindPluginFunction(library, "Mat_VarFree", m.varFree) ||
      !bindPluginFunction(library, "Mat_VarGetStructFieldByName", m.structField) ||
      !bindPluginFunction(library, "Mat_VarGetCell", m.cell) || !bindPluginFunction(library, "Mat_LogInitFunc", logInit)) {
    l.problem = "the matio library " + library.file + ", which lacks the functions this program calls";
    return l;
  }
  logInit("mvreid", logMessage);
  return l;  // kept loaded for the life of the process
}

}  // namespace

const MatioLibrary& matioLibrary(const std::string& file) {
  static std::once_flag once;
  static Loaded l;
  std::call_once(once, [] { l = load(); });
  if (!l.problem.empty()) throw Error(file, "", "", "reading a .mat file needs " + l.problem);
  return l.library;
}

const std::string& matioMessage() { return g_message; }
void clearMatioMessage() { g_message.clear(); }

}  // namespace mvreid
