// output_problem: the directory of the output is looked at with stat, then a probe file
// "<path>.XXXXXX" is created there (mkstemp) and removed at once.
#include "io/output_path.hpp"

#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>

namespace chute {

namespace {

std::string reason(int error) {
  std::string s = std::strerror(error);
  if (!s.empty()) s[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(s[0])));
  return s;
}

}  // namespace

std::string output_problem(const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  const std::string dir = parent.empty() ? "." : parent.string();
  struct stat st;
  if (::stat(dir.c_str(), &st) != 0) {
    if (errno == ENOENT) return "directory '" + dir + "' does not exist";
    if (errno == ENOTDIR) return "a part of '" + dir + "' is not a directory";
    return reason(errno);
  }
  if (!S_ISDIR(st.st_mode)) return "'" + dir + "' is not a directory";
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) return "'" + path + "' is a directory";
  std::string probe = path + ".XXXXXX";
  const int fd = ::mkstemp(probe.data());
  if (fd < 0) return reason(errno);
  ::close(fd);
  ::unlink(probe.c_str());
  return "";
}

}  // namespace chute
