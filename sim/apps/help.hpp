// Help texts of the `chute` command line. Contract: help(command) is the usage line of `command`
// ("run" or "check"), one line per option, the pointer to the scene reference and the exit status.
#pragma once
#include <string>
#include <string_view>

namespace chute::cli {

inline constexpr const char* kRunUsage =
    "usage: chute run SCENE.toml [-o OUT.h5] [--set key.path=value]... [--seed N] [--quiet] "
    "[--resume]\n";
inline constexpr const char* kCheckUsage =
    "usage: chute check SCENE.toml [--set key.path=value]...\n";

inline constexpr const char* kUsage =
    "usage: chute run SCENE.toml [-o OUT.h5] [--set key.path=value]... [--seed N] [--quiet] "
    "[--resume]\n"
    "       chute check SCENE.toml [--set key.path=value]...\n"
    "       chute --help | --version\n"
    "'chute run --help' and 'chute check --help' describe the options.\n"
    "Exit status: 0 done, 2 bad input, 3 broken invariant (a stall included), 4 stopped by\n"
    "SIGTERM or SIGUSR1 after a checkpoint (run again with --resume), 1 other failure.\n";

inline constexpr const char* kSetHelp =
    "  --set key.path=value  put one TOML value into the scene before it is checked\n"
    "                        (repeatable): --set walls.bottom.p=0.5; a bare word is a string\n";

inline constexpr const char* kReference =
    "Scene keys, units, defaults and messages: sim/scenes/REFERENCE.md in the chute sources.\n";

inline std::string help(std::string_view command) {
  if (command == "check")
    return std::string(kCheckUsage) +
           "Checks SCENE.toml and prints the resolved scene (every default written out) on\n"
           "stdout; runs nothing.\n\noptions:\n" +
           kSetHelp + "  -h, --help            print this help\n\n" + kReference +
           "Exit status: 0 valid scene, 2 bad input.\n";
  return std::string(kRunUsage) +
         "Prepares the grains of SCENE.toml, runs the warm-up ([run] warmup, nothing measured)\n"
         "and the measured [run] duration, and writes one HDF5 file.\n\noptions:\n"
         "  -o OUT.h5             output file (written as OUT.h5.tmp, renamed when complete);\n"
         "                        default: the scene file's name with .h5, in this directory\n" +
         kSetHelp +
         "  --seed N              override [run] seed (as --set run.seed=N); N >= 0\n"
         "  --quiet               no progress lines or final summary on stderr\n"
         "  --resume              continue from the checkpoint OUT.h5.ckpt when it exists,\n"
         "                        start afresh when it does not\n"
         "  -h, --help            print this help\n\n" +
         kReference +
         "Exit status: 0 done, 2 bad input, 3 broken invariant (a stall included), 4 stopped by\n"
         "SIGTERM or SIGUSR1 after a checkpoint (run again with --resume), 1 other failure.\n";
}

}  // namespace chute::cli
