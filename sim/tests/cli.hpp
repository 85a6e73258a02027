// The command-line fixture of the CLI tests: runs the built `chute` in a scratch directory and
// keeps its exit status, stdout and stderr.
#pragma once
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "scratch.hpp"

namespace chute {

namespace fs = std::filesystem;

using test::quote;
using test::slurp;

struct Result {
  int status = -1;  // exit status; -1 when the process did not exit normally
  std::string out, err;
};

inline std::string source_scene(const std::string& name) {
  return std::string(CHUTE_SOURCE_DIR) + "/sim/scenes/" + name;
}

// A few simulated time units of a test chute: well under a second.
inline const char* const kShort = "--quiet --set run.warmup=2 --set run.duration=3";

inline std::string chute_scene(int d) {
  return d == 2 ? "tests/chute_small_2d.toml" : "tests/chute_small_3d.toml";
}

class Cli : public ::testing::Test, protected test::Scratch {
 protected:
  Cli() : Scratch("chute_cli") {}

  // Runs `chute ARGS` in the work directory; stdout and stderr are kept outside it.
  Result chute(const std::string& args) const {
    const std::string cmd = "cd " + quote(work_.string()) + " && " + quote(CHUTE_BINARY) + " " +
                            args + " >" + quote((root_ / "stdout").string()) + " 2>" +
                            quote((root_ / "stderr").string());
    const int w = std::system(cmd.c_str());
    Result r;
    if (w != -1 && WIFEXITED(w)) r.status = WEXITSTATUS(w);
    r.out = slurp(root_ / "stdout");
    r.err = slurp(root_ / "stderr");
    return r;
  }

  // Copies a committed scene into the work directory under its own file name.
  std::string copy_scene(const std::string& name) const {
    const fs::path from = source_scene(name);
    fs::copy_file(from, work_ / from.filename(), fs::copy_options::overwrite_existing);
    return from.filename().string();
  }
};

}  // namespace chute
