// Whether an output file can be created, asked before a run starts so that it does not fail at
// its end. Contract: output_problem(path) is "" when a file can be created in the directory of
// `path` (checked by creating and removing one, so nothing is left) and `path` is not a
// directory; otherwise a short reason: "directory 'd' does not exist", "'d' is not a directory",
// "'path' is a directory", "permission denied", "read-only file system", ...
#pragma once
#include <string>

namespace chute {

std::string output_problem(const std::string& path);

}  // namespace chute
