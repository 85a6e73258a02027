// The `chute` command line contract, on the real binary in a fresh directory per test: exit status
// 0/1/2/3 and the messages behind them, no output left by a failed run, help and version
// (the outputs of a good run: test_cli_output.cpp).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "cli.hpp"
#include "io/h5_reader.hpp"
#include "scratch.hpp"

namespace fs = std::filesystem;

namespace chute {
namespace {

TEST_F(Cli, GoodRunExitsZeroAndWritesTheContract) {
  for (int d : {2, 3}) {
    const std::string scene = copy_scene(chute_scene(d));
    const Result r = chute("run " + scene + " -o out.h5 " + kShort);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(files(), (std::set<std::string>{scene, "out.h5"}));
    const std::string f = path("out.h5");
    EXPECT_EQ(read_attr_int64(f, "/", "dimension"), d);
    EXPECT_EQ(read_attr_string(f, "/", "chute_version"), CHUTE_VERSION);
    EXPECT_EQ(read_attr_uint64(f, "/", "seed"), 1u);
    std::vector<hsize_t> dims;
    read_doubles(f, "/state/position", &dims);
    const std::int64_t n = d == 2 ? 300 : 400;
    EXPECT_EQ(dims, (std::vector<hsize_t>{static_cast<hsize_t>(n), static_cast<hsize_t>(d)}));
    EXPECT_EQ(read_doubles(f, "/state/velocity").size(), static_cast<std::size_t>(n * d));
    EXPECT_EQ(read_doubles(f, "/state/radius").size(), static_cast<std::size_t>(n));
    EXPECT_EQ(read_doubles(f, "/state/mass").size(), static_cast<std::size_t>(n));
    EXPECT_EQ(read_attr_double(f, "/run", "sim_time"), 5.0);
    EXPECT_GT(read_attr_int64(f, "/run", "events"), read_attr_int64(f, "/run", "collisions"));
    EXPECT_GT(read_attr_int64(f, "/run", "collisions"), 0);
    EXPECT_GE(read_attr_double(f, "/run", "wall_seconds"), 0.0);
    EXPECT_TRUE(has_object(f, "/faces/bottom/momentum"));
    EXPECT_FALSE(has_object(f, "/log"));
    fs::remove(work_ / scene);
    fs::remove(work_ / "out.h5");
  }
}

TEST_F(Cli, DefaultOutputIsTheSceneName) {
  const std::string scene = copy_scene(chute_scene(2));
  const Result r = chute("run " + scene + " " + kShort);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(files(), (std::set<std::string>{scene, "chute_small_2d.h5"}));
}

// Malformed scenes of the corpus (test_scene.cpp checks them all in-process): exit 2, the file and
// the reason on stderr, nothing written.
TEST_F(Cli, BadScenesExitTwo) {
  for (const char* name : {"syntax_error", "unknown_section", "sieve_p_range", "too_dense_3d",
                           "grain_overlap", "walls_z_in_2d", "wall_key_misspelt"}) {
    const std::string file = source_scene(std::string("tests/bad/") + name + ".toml");
    const std::string body = slurp(file);
    std::smatch expect;
    ASSERT_TRUE(std::regex_search(body, expect, std::regex("^# expect: (.*)\n"))) << file;
    for (const char* command : {"run", "check"}) {
      const Result r = chute(std::string(command) + " " + quote(file) +
                             (command == std::string("run") ? " -o out.h5 --quiet" : ""));
      EXPECT_EQ(r.status, 2) << file << ": " << r.err;
      EXPECT_NE(r.err.find(file), std::string::npos) << r.err;
      EXPECT_NE(r.err.find(expect[1].str()), std::string::npos) << r.err;
      EXPECT_TRUE(r.out.empty()) << r.out;
      EXPECT_TRUE(files().empty()) << file;
    }
  }
}

// An unknown key names the closest key of its table when close; a key far from all names none.
TEST_F(Cli, UnknownKeySuggestsTheClosestKey) {
  const std::string head =
      "dimension = 2\n\n[box]\nsize = [20.0, 40.0]\n\n[grains]\ncount = 10\nradius = 1.0\n\n";
  const std::vector<std::pair<std::string, std::string>> cases{
      {"[gravty]\ng = 1.0\n", "scene.toml:10: key 'gravty': unknown key; did you mean 'gravity'?"},
      {"[walls.bottom]\ntype = \"sieve\"\np = 0.5\ndorp = 2.0\n",
       "scene.toml:13: key 'walls.bottom.dorp': unknown key; did you mean 'drop'?"},
      {"[run]\nwarmpu = 1.0\n",
       "scene.toml:11: key 'run.warmpu': unknown key; did you mean 'warmup'?"},
      {"[run]\nfrobnicate = 1.0\n", "scene.toml:11: key 'run.frobnicate': unknown key"}};
  for (const auto& [tail, message] : cases) {
    write("scene.toml", head + tail);
    for (const char* command : {"run", "check"}) {
      const Result r = chute(std::string(command) + " scene.toml" +
                             (command == std::string("run") ? " -o out.h5 --quiet" : ""));
      EXPECT_EQ(r.status, 2) << tail;
      EXPECT_EQ(r.err, "chute: " + message + "\n") << tail;
      EXPECT_TRUE(r.out.empty()) << r.out;
      EXPECT_EQ(files(), std::set<std::string>{"scene.toml"});
    }
  }
  write("scene.toml", head);
  const Result set = chute("check scene.toml --set run.duratoin=3");
  EXPECT_EQ(set.status, 2);
  EXPECT_EQ(set.err, "chute: --set: key 'run.duratoin': unknown key; did you mean 'duration'?\n");
}

TEST_F(Cli, MissingSceneFileExitsTwo) {
  const Result r = chute("run no_such_scene.toml -o out.h5 --quiet");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("no_such_scene.toml: cannot read scene file"), std::string::npos) << r.err;
  EXPECT_TRUE(files().empty());
  EXPECT_EQ(chute("check no_such_scene.toml").status, 2);
}

TEST_F(Cli, BadCommandLineExitsTwo) {
  const std::string scene = copy_scene(chute_scene(2));
  for (const std::string& args : std::vector<std::string>{
           "run " + scene + " -o out.h5 --frobnicate", "run " + scene + " -o out.h5 -x",
           "frobnicate " + scene, "", "run", "run " + scene + " other.toml -o out.h5",
           "run " + scene + " -o", "check " + scene + " -o out.h5",
           "run " + scene + " -o out.h5 --set"}) {
    const Result r = chute(args);
    EXPECT_EQ(r.status, 2) << args << ": " << r.err;
    EXPECT_EQ(r.err.rfind("chute: ", 0), 0u) << args << ": " << r.err;
    EXPECT_EQ(files(), std::set<std::string>{scene}) << args;
  }
}

TEST_F(Cli, BadSeedExitsTwo) {
  const std::string scene = copy_scene(chute_scene(2));
  for (const std::string seed : {"abc", "-1", "1.5", "''", "1e3", "0x10", "99999999999999999999999",
                                 "9223372036854775808"}) {
    const Result r = chute("run " + scene + " -o out.h5 " + kShort + " --seed " + seed);
    EXPECT_EQ(r.status, 2) << seed << ": " << r.err;
    EXPECT_EQ(files(), std::set<std::string>{scene}) << seed;
  }
  const Result r = chute("run " + scene + " -o out.h5 --seed");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(files(), std::set<std::string>{scene});
}

TEST_F(Cli, BadSetExitsTwo) {
  const std::string scene = copy_scene(chute_scene(2));
  for (const std::string set : {"walls.bottom.p=1.5", "noequals", "=3", "run.nokey=1",
                                "run.duration=abc", "run.duration=", "'run.duration=[1'",
                                "grains.count=-1", "dimension=4", "walls.left.type=lossy"}) {
    for (const char* command : {"run", "check"}) {
      const Result r = chute(std::string(command) + " " + scene + " --set " + set +
                             (command == std::string("run") ? " -o out.h5 --quiet" : ""));
      EXPECT_EQ(r.status, 2) << command << " --set " << set << ": " << r.err;
      EXPECT_NE(r.err.find("--set"), std::string::npos) << r.err;
      EXPECT_EQ(files(), std::set<std::string>{scene}) << set;
    }
  }
}

// Two grains on an elastic floor with constant mu = 0.5 between them and no TC collapse.
TEST_F(Cli, BrokenInvariantExitsThree) {
  for (int d : {2, 3}) {
    const std::string scene = copy_scene("tests/collapse_" + std::to_string(d) + "d.toml");
    const Result r = chute("run " + scene + " -o out.h5 --quiet");
    EXPECT_EQ(r.status, 3) << r.err;
    EXPECT_NE(r.err.find("chute: broken invariant:"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("not advancing"), std::string::npos) << r.err;
    EXPECT_EQ(files(), std::set<std::string>{scene});
    fs::remove(work_ / scene);
  }
}

// A closed chute (p = 1) without the rest rule (sleep_speed = 0) settles into a pile whose
// grains, at rest on grains at rest, keep colliding: simulated time slows to a crawl. With a window
// of 1 s (and 3e3 events per grain per time unit, 30 times a flowing chute's) the stall is named
// within seconds: exit 3, the message says what happened and what may help, and a checkpoint is
// left from which --resume continues the same scene (and stalls again).
TEST_F(Cli, StalledPileExitsThreeWithACheckpoint) {
  for (int d : {2, 3}) {
    const std::string scene = copy_scene(chute_scene(d));
    const std::string sets =
        " --set walls.bottom.p=1.0 --set run.warmup=0 --set run.duration=10000"
        " --set run.stall_window=1 --set run.stall_rate=3e3 --set gravity.sleep_speed=0";
    const Result r = chute("run " + scene + " -o out.h5 --quiet" + sets);
    EXPECT_EQ(r.status, 3) << r.err;
    EXPECT_NE(r.err.find("chute: broken invariant: stalled at t = "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("events per grain per time unit"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("--resume"), std::string::npos) << r.err;
    EXPECT_EQ(files(), (std::set<std::string>{scene, "out.h5.ckpt"}));
    if (d == 2) {  // the checkpoint resumes (the same scene stalls again)
      const Result again = chute("run " + scene + " -o out.h5 --quiet --resume" + sets);
      EXPECT_EQ(again.status, 3) << again.err;
      EXPECT_NE(again.err.find("stalled"), std::string::npos) << again.err;
    }
    fs::remove(work_ / "out.h5.ckpt");
    fs::remove(work_ / scene);
  }
}

// An output that cannot be created is refused before the run (no progress or summary lines, not
// --quiet) in one line naming it and the reason; nothing is written.
TEST_F(Cli, OutputThatCannotBeCreatedExitsTwoBeforeTheRun) {
  const std::string scene = copy_scene(chute_scene(2));
  fs::create_directory(work_ / "sub");
  const std::vector<std::pair<std::string, std::string>> cases{
      {"no_such_dir/out.h5", "directory 'no_such_dir' does not exist"},
      {"/nonexistent/dir/out.h5", "directory '/nonexistent/dir' does not exist"},
      {scene + "/out.h5", "'" + scene + "' is not a directory"},
      {"sub", "'sub' is a directory"}};
  for (const auto& [output, why] : cases) {
    const Result r =
        chute("run " + scene + " -o " + quote(output) + " --set run.warmup=2 --set run.duration=3");
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(r.err, "chute: cannot create output '" + output + "': " + why + "\n");
    EXPECT_EQ(files(), (std::set<std::string>{scene, "sub"}));
    EXPECT_TRUE(fs::is_empty(work_ / "sub"));
  }
}

TEST_F(Cli, OutputInAReadOnlyDirectoryExitsTwo) {
  if (geteuid() == 0) GTEST_SKIP() << "root may write in a read-only directory";
  const std::string scene = copy_scene(chute_scene(2));
  fs::create_directory(work_ / "ro");
  fs::permissions(work_ / "ro", fs::perms::owner_read | fs::perms::owner_exec);
  const Result r = chute("run " + scene + " -o ro/out.h5 " + kShort);
  fs::permissions(work_ / "ro", fs::perms::owner_all);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.err, "chute: cannot create output 'ro/out.h5': permission denied\n");
  EXPECT_TRUE(fs::is_empty(work_ / "ro"));
}

// A killed run leaves no file under the final name (only OUT.tmp may remain).
TEST_F(Cli, KilledRunLeavesNoFinishedFile) {
  const std::string scene = copy_scene(chute_scene(3));
  const std::string cmd =
      "cd " + quote(work_.string()) + " && { " + quote(CHUTE_BINARY) + " run " + scene +
      " -o out.h5 --quiet --set run.duration=1e4 & pid=$!; sleep 0.5; kill -9 $pid; "
      "wait $pid; } 2>/dev/null";
  ASSERT_NE(std::system(cmd.c_str()), -1);
  EXPECT_FALSE(fs::exists(work_ / "out.h5"));
  for (const std::string& f : files()) EXPECT_TRUE(f == scene || f == "out.h5.tmp") << f;
}

TEST_F(Cli, HelpAndVersionExitZero) {
  const Result help = chute("--help");
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("usage: chute run SCENE.toml"), std::string::npos) << help.out;
  EXPECT_NE(help.out.find("chute check SCENE.toml"), std::string::npos) << help.out;
  EXPECT_NE(help.out.find("chute run --help"), std::string::npos) << help.out;
  const Result version = chute("--version");
  EXPECT_EQ(version.status, 0);
  EXPECT_EQ(version.out.rfind(std::string("chute ") + CHUTE_VERSION, 0), 0u) << version.out;
  EXPECT_TRUE(files().empty());
}

// Each command's help: exit 0, its usage and every option on stdout, the scene reference named (a
// file that exists), nothing run or written, also after a scene and other options.
TEST_F(Cli, CommandHelpExitsZeroAndDescribesEachOption) {
  const std::string scene = copy_scene(chute_scene(2));
  const std::string reference = "sim/scenes/REFERENCE.md";
  EXPECT_TRUE(fs::exists(fs::path(CHUTE_SOURCE_DIR) / reference));
  const std::vector<std::string> run_options{
      "-o OUT.h5", "--set key.path=value", "--seed N", "--quiet", "--resume", "-h, --help"};
  for (const std::string& args : std::vector<std::string>{
           "run --help", "run -h", "run " + scene + " -o out.h5 --seed 3 --help", "check --help",
           "check -h", "check " + scene + " --set run.seed=2 --help"}) {
    const bool run = args.rfind("run", 0) == 0;
    const Result r = chute(args);
    EXPECT_EQ(r.status, 0) << args << ": " << r.err;
    EXPECT_TRUE(r.err.empty()) << args << ": " << r.err;
    EXPECT_EQ(r.out.rfind(run ? "usage: chute run SCENE.toml" : "usage: chute check SCENE.toml", 0),
              0u)
        << args << ": " << r.out;
    EXPECT_NE(r.out.find(reference), std::string::npos) << args << ": " << r.out;
    for (const std::string& option : run_options) {
      const bool described = r.out.find("  " + option) != std::string::npos;  // an option line
      const bool applies = run || option == "--set key.path=value" || option == "-h, --help";
      EXPECT_EQ(described, applies) << args << ": " << option << "\n" << r.out;
    }
    EXPECT_EQ(r.out.find("[run] duration") != std::string::npos, run) << args;
    EXPECT_EQ(files(), std::set<std::string>{scene}) << args;
  }
}

// A refused command line points to the command's help.
TEST_F(Cli, BadOptionPointsToTheCommandHelp) {
  const std::string scene = copy_scene(chute_scene(2));
  for (const char* command : {"run", "check"}) {
    const Result r = chute(std::string(command) + " " + scene + " --frobnicate");
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find("unknown option '--frobnicate'"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(std::string("'chute ") + command + " --help'"), std::string::npos)
        << r.err;
  }
}

// The resolved scene parses again and is its own resolved scene (explicit grains, [grains], both D,
// periodic and lossy walls, the paper's sizes).

}  // namespace
}  // namespace chute
