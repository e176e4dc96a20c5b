#include "pose/matio_library.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <mutex>

#include "util/error.hpp"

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

template <typename F>
bool bind(void* handle, const char* symbol, F& f) {
  f = reinterpret_cast<F>(::dlsym(handle, symbol));
  return f != nullptr;
}

Loaded load() {
  Loaded l;
  const char* chosen = std::getenv("MVREID_MATIO_LIBRARY");
  const std::string name = chosen && *chosen ? chosen : kMatioLibraryName;
  void* handle = ::dlopen(name.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = ::dlerror();
    l.problem = "the matio library " + name + ", which cannot be loaded (" + (why ? why : "no reason given") + ")";
    return l;
  }
  MatioLibrary& m = l.library;
  decltype(&::Mat_LogInitFunc) logInit = nullptr;
  if (!bind(handle, "Mat_Open", m.open) || !bind(handle, "Mat_Close", m.close) || !bind(handle, "Mat_VarRead", m.varRead) ||
      !bind(handle, "Mat_VarFree", m.varFree) || !bind(handle, "Mat_VarGetStructFieldByName", m.structField) ||
      !bind(handle, "Mat_VarGetCell", m.cell) || !bind(handle, "Mat_LogInitFunc", logInit)) {
    l.problem = "the matio library " + name + ", which lacks the functions this program calls";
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
