#pragma once
// matio, the reader of MATLAB .mat files, resolved with dlopen when a .mat file is first read
// instead of linked: it pulls in HDF5 and through it some thirty libraries (curl, TLS, Kerberos,
// LDAP) whose loading cost every start of the program about 10 ms of CPU, although a detection
// with a cached model reads no .mat file. matio.h gives the types; the functions come from here.

#include <matio.h>

#include <string>

namespace mvreid {

// The library loaded, by its soname (the one matio.h describes); MVREID_MATIO_LIBRARY names
// another file.
inline constexpr const char* kMatioLibraryName = "libmatio.so.11";

struct MatioLibrary {
  decltype(&::Mat_Open) open = nullptr;
  decltype(&::Mat_Close) close = nullptr;
  decltype(&::Mat_VarRead) varRead = nullptr;
  decltype(&::Mat_VarFree) varFree = nullptr;
  decltype(&::Mat_VarGetStructFieldByName) structField = nullptr;
  decltype(&::Mat_VarGetCell) cell = nullptr;
};

// matio, loaded once. `file` is the .mat file that needs it, named by the Error thrown when the
// library cannot be loaded: "m.mat: reading a .mat file needs the matio library libmatio.so.11,
// which cannot be loaded (...)".
const MatioLibrary& matioLibrary(const std::string& file);

// The last message matio logged on this thread (its logger is ours, so that nothing reaches
// stderr), and clearing it before a call.
const std::string& matioMessage();
void clearMatioMessage();

}  // namespace mvreid
