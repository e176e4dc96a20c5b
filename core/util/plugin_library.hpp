#pragma once
// The one loader of optional libraries: the project's own plugins (libmvreid_*.so), libraries whose
// dependencies are too costly to load at every start of the program, and system libraries loaded
// for the same reason (matio), each with dlopen when first needed. A plugin is looked for in
// the file named by its environment variable if that is set, else beside the executable, in the
// installed library folder (../<libdir>/mvreid from the executable's folder, /usr/lib/mvreid for
// the package) and in the build tree.

#include <string>

namespace mvreid {

struct PluginLibrary {
  void* handle = nullptr;  // dlopen's, kept for the life of the process; nullptr when not loaded
  std::string file;        // the file loaded
  // Why it could not be loaded, after `what` ("OpenCV's codecs plugin x.so, which was not found
  // (looked for ...)"); "" when loaded.
  std::string problem;
};

// `what` names the plugin in problems ("OpenCV's codecs plugin"), `name` is its file name,
// `environment` the variable that names another file, `buildDir` the folder the build puts it in.
// `global` makes its symbols and its libraries' visible to libraries loaded later (Open MPI's
// components, which it loads itself, expect libmpi's symbols there).
PluginLibrary openPluginLibrary(const std::string& what, const std::string& name, const char* environment,
                                const std::string& buildDir, bool global = false);

// A library of the system (matio), by its soname through the dynamic linker's own search, or the
// file named by `environment` when that is set; problems read as openPluginLibrary's.
PluginLibrary openSystemLibrary(const std::string& what, const std::string& soname, const char* environment);

void* pluginSymbol(const PluginLibrary& plugin, const char* symbol);

// The function `symbol` of a loaded plugin; false when it lacks it.
template <typename F>
bool bindPluginFunction(const PluginLibrary& plugin, const char* symbol, F& f) {
  f = reinterpret_cast<F>(pluginSymbol(plugin, symbol));
  return f != nullptr;
}

// Why a loaded plugin cannot serve, after `what` as in PluginLibrary::problem: it lacks one of its
// functions (`bound` false), or its interface version (`abi()`) is not `expected`; "" when it can.
std::string pluginInterfaceProblem(const std::string& what, const PluginLibrary& plugin, bool bound, long long version,
                                   long long expected);
template <typename Abi>
std::string pluginInterfaceProblem(const std::string& what, const PluginLibrary& plugin, bool bound, const Abi& abi,
                                   long long expected) {
  return pluginInterfaceProblem(what, plugin, bound, bound ? static_cast<long long>(abi()) : expected, expected);
}

}  // namespace mvreid
