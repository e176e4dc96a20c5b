#include "util/plugin_library.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <vector>

namespace mvreid {
namespace fs = std::filesystem;

namespace {

fs::path executableFolder() {
  std::vector<char> buf(4096);
  const ssize_t n = ::readlink("/proc/self/exe", buf.data(), buf.size() - 1);
  if (n <= 0) return {};
  return fs::path(std::string(buf.data(), static_cast<std::size_t>(n))).parent_path();
}

std::vector<fs::path> candidates(const std::string& name, const char* environment, const std::string& buildDir) {
  if (const char* chosen = std::getenv(environment); chosen && *chosen) return {fs::path(chosen)};
  std::vector<fs::path> out;
  const fs::path exe = executableFolder();
  if (!exe.empty()) {
    out.push_back(exe / name);
    out.push_back(exe / ".." / MVREID_INSTALL_LIBDIR / "mvreid" / name);
  }
  out.push_back(fs::path(buildDir) / name);
  return out;
}

}  // namespace

PluginLibrary openPluginLibrary(const std::string& what, const std::string& name, const char* environment,
                                const std::string& buildDir, bool global) {
  PluginLibrary p;
  std::string looked;
  for (const fs::path& file : candidates(name, environment, buildDir)) {
    looked += (looked.empty() ? "" : ", ") + file.string();
    std::error_code ec;
    if (!fs::exists(file, ec)) continue;
    p.file = file.string();
    p.handle = ::dlopen(file.c_str(), RTLD_NOW | (global ? RTLD_GLOBAL : RTLD_LOCAL));
    if (!p.handle) {
      const char* why = ::dlerror();
      p.problem = what + " " + p.file + ", which cannot be loaded (" + (why ? why : "no reason given") + ")";
    }
    return p;
  }
  p.problem = what + " " + name + ", which was not found (looked for " + looked + ")";
  return p;
}

PluginLibrary openSystemLibrary(const std::string& what, const std::string& soname, const char* environment) {
  PluginLibrary p;
  const char* chosen = std::getenv(environment);
  p.file = chosen && *chosen ? chosen : soname;
  p.handle = ::dlopen(p.file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!p.handle) {
    const char* why = ::dlerror();
    p.problem = what + " " + p.file + ", which cannot be loaded (" + (why ? why : "no reason given") + ")";
  }
  return p;
}

void* pluginSymbol(const PluginLibrary& plugin, const char* symbol) {
  return plugin.handle ? ::dlsym(plugin.handle, symbol) : nullptr;
}

std::string pluginInterfaceProblem(const std::string& what, const PluginLibrary& plugin, bool bound, long long version,
                                   long long expected) {
  if (!bound) return what + " " + plugin.file + ", which lacks the plugin's functions";
  if (version != expected)
    return what + " " + plugin.file + ", which is of another version (interface " + std::to_string(version) +
           ", expected " + std::to_string(expected) + ")";
  return "";
}

}  // namespace mvreid
