#pragma once
// Names that become file or folder names (camera ids become datasets' image folders, file names
// in CSV rows and dataset.json join a folder): one check, so that no name from a file or the
// command line can point outside the folder it is joined to.

#include <string>

namespace mvreid {

// Why `name` cannot be one path component ("" when it can): empty, "." or "..", a "/" or "\",
// a control character, or longer than 255 bytes.
std::string pathNameProblem(const std::string& name);

// Throws Error(file, item, field, ...) when `name` is not a single safe path component.
void checkPathName(const std::string& name, const std::string& file, const std::string& item,
                   const std::string& field);

// Throws Error(file, item, field, ...) unless `relative` is a relative path whose every
// component is safe (no "..", no absolute root): a path inside the folder it is joined to.
void checkRelativePath(const std::string& relative, const std::string& file, const std::string& item,
                       const std::string& field);

}  // namespace mvreid
