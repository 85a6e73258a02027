// The `chute` command line: run | check (each with --help) | --help | --version. Exit status: 0
// done, 2 bad input (an output that cannot be created included, checked before the run), 3 broken
// invariant (a stall included), 4 stopped by SIGTERM or SIGUSR1 after a checkpoint (resume me), 1
// anything else (e.g. the output cannot be written: disk full).
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "app/run.hpp"
#include "app/watch.hpp"
#include "core/world.hpp"
#include "help.hpp"
#include "io/h5_writer.hpp"
#include "io/output_path.hpp"
#include "io/scene.hpp"
#include "io/version.hpp"

namespace {

using chute::cli::kUsage;

struct Args {
  std::string command, scene, output;
  std::vector<std::string> sets;
  bool quiet = false, resume = false, help = false;  // help: print help(command), nothing else
};

// The usage line of the command and where its options are described, for refusals.
std::string usage_of(const std::string& command) {
  return std::string(command == "run" ? chute::cli::kRunUsage : chute::cli::kCheckUsage) +
         "'chute " + command + " --help' describes the options.";
}

Args parse_args(int argc, char** argv) {
  Args a;
  if (argc < 2) throw chute::InputError(std::string("missing command\n") + kUsage);
  a.command = argv[1];
  if (a.command != "run" && a.command != "check")
    throw chute::InputError("unknown command '" + a.command + "'\n" + kUsage);
  for (int k = 2; k < argc; ++k) {
    const std::string s = argv[k];
    auto value = [&](const char* what) {
      if (k + 1 >= argc) throw chute::InputError(s + ": missing " + what);
      return std::string(argv[++k]);
    };
    if (s == "--help" || s == "-h") {
      a.help = true;
      return a;
    }
    if (s == "-o" && a.command == "run")
      a.output = value("output file");
    else if (s == "--set")
      a.sets.push_back(value("key.path=value"));
    else if (s == "--seed" && a.command == "run") {
      const std::string v = value("seed");
      if (v.empty() || v.find_first_not_of("0123456789") != std::string::npos)
        throw chute::InputError("--seed: expected a non-negative integer, got '" + v + "'");
      a.sets.push_back("run.seed=" + v);
    } else if (s == "--quiet" && a.command == "run")
      a.quiet = true;
    else if (s == "--resume" && a.command == "run")
      a.resume = true;
    else if (!s.empty() && s[0] == '-')
      throw chute::InputError("unknown option '" + s + "'\n" + usage_of(a.command));
    else if (a.scene.empty())
      a.scene = s;
    else
      throw chute::InputError("unexpected argument '" + s + "'\n" + usage_of(a.command));
  }
  if (a.scene.empty()) throw chute::InputError("missing scene file\n" + usage_of(a.command));
  return a;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 2 && (!std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h"))) {
    std::fputs(kUsage, stdout);
    return 0;
  }
  if (argc >= 2 && !std::strcmp(argv[1], "--version")) {
    std::printf("chute %s (%s)\n", CHUTE_VERSION, chute::git_describe());
    return 0;
  }
  try {
    const Args a = parse_args(argc, argv);
    if (a.help) {
      std::fputs(chute::cli::help(a.command).c_str(), stdout);
      return 0;
    }
    const chute::Scene scene = chute::parse_scene(a.scene, a.sets);
    if (a.command == "check") {
      std::fputs(scene.resolved_toml.c_str(), stdout);
      if (!scene.resolved_toml.empty() && scene.resolved_toml.back() != '\n')
        std::fputc('\n', stdout);
      return 0;
    }
    chute::RunOptions o;
    o.output = a.output.empty() ? scene.name + ".h5" : a.output;
    if (const std::string why = chute::output_problem(o.output); !why.empty())
      throw chute::InputError("cannot create output '" + o.output + "': " + why);
    o.quiet = a.quiet;
    o.resume = a.resume;
    chute::run_scene(scene, o);
    return 0;
  } catch (const chute::InputError& e) {
    std::fprintf(stderr, "chute: %s\n", e.what());
    return 2;
  } catch (const chute::Interrupted& e) {
    std::fprintf(stderr, "chute: %s\n", e.what());
    return chute::kExitInterrupted;
  } catch (const chute::InvariantError& e) {
    std::fprintf(stderr, "chute: broken invariant: %s\n", e.what());
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "chute: %s\n", e.what());
    return 1;
  }
}
