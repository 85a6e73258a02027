// Checkpoints and --resume on the real binary: runs killed (SIGKILL) at random moments, or by the
// test hook between a checkpoint's .tmp and its rename, then resumed, end with the file of the
// uninterrupted run, bit for bit but for the wall-clock attributes; foreign, other-scene and
// truncated checkpoints are refused with exit status 2 and nothing written.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <hdf5.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "h5_contents.hpp"
#include "io/h5_reader.hpp"
#include "scratch.hpp"

namespace fs = std::filesystem;

namespace chute {
namespace {

const std::set<std::string> kWallClock = {"/run@wall_seconds", "/run@measured_seconds",
                                          "/run@prepare_seconds"};

struct Outcome {
  int status = -1;  // exit status, or -signal when killed
  std::string err;
};

class Checkpoint : public ::testing::TestWithParam<int>, protected test::Scratch {
 protected:
  Checkpoint() : Scratch("chute_ckpt") {}
  void SetUp() override {
    const fs::path from = std::string(CHUTE_SOURCE_DIR) + "/sim/scenes/tests/checkpoint_" +
                          std::to_string(GetParam()) + "d.toml";
    scene_ = from.filename().string();
    fs::copy_file(from, work_ / scene_);
  }
  // Starts `chute run SCENE ARGS --quiet` in the work directory; `env` (NAME=VALUE) is added.
  pid_t start(const std::vector<std::string>& args, const std::string& env = "") const {
    std::vector<std::string> argv = {CHUTE_BINARY, "run", scene_};
    argv.insert(argv.end(), args.begin(), args.end());
    argv.push_back("--quiet");
    const std::string err = (root_ / "stderr").string();
    const pid_t pid = fork();
    if (pid == 0) {
      if (chdir(work_.c_str()) != 0) _exit(127);
      const int fd = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      dup2(fd, 2);
      if (!env.empty()) putenv(const_cast<char*>(env.c_str()));
      std::vector<char*> c;
      for (const std::string& a : argv) c.push_back(const_cast<char*>(a.c_str()));
      c.push_back(nullptr);
      execv(c[0], c.data());
      _exit(127);
    }
    return pid;
  }

  Outcome finish(pid_t pid) const {
    int w = 0;
    while (waitpid(pid, &w, 0) < 0 && errno == EINTR) {
    }
    Outcome r;
    r.status = WIFEXITED(w) ? WEXITSTATUS(w) : WIFSIGNALED(w) ? -WTERMSIG(w) : -1;
    r.err = test::slurp(root_ / "stderr");
    return r;
  }

  Outcome run(const std::vector<std::string>& args, const std::string& env = "") const {
    return finish(start(args, env));
  }

  // The uninterrupted run, as ref.h5; returns its wall-clock time in seconds.
  double reference() const {
    const auto t0 = std::chrono::steady_clock::now();
    const Outcome r = run({"-o", "ref.h5"});
    EXPECT_EQ(r.status, 0) << r.err;
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }

  // out.h5 equals ref.h5 in every dataset and attribute but the wall-clock ones.
  void expect_same_as_reference() const {
    auto a = test::h5_contents(path("ref.h5")), b = test::h5_contents(path("out.h5"));
    for (const std::string& k : kWallClock) {
      EXPECT_EQ(a.erase(k), 1u) << k;
      EXPECT_EQ(b.erase(k), 1u) << k;
    }
    ASSERT_EQ(a.size(), b.size());
    for (const auto& [name, value] : a) {
      const auto it = b.find(name);
      ASSERT_NE(it, b.end()) << name;
      EXPECT_TRUE(it->second == value) << "differs: " << name;
    }
  }

  // Stops a run by the test hook when its k-th checkpoint is written but not yet renamed.
  void kill_at_checkpoint(int k) const {
    const Outcome r = run({"-o", "out.h5"}, "CHUTE_TEST_KILL_BEFORE_RENAME=" + std::to_string(k));
    ASSERT_EQ(r.status, -SIGKILL) << r.err;
    ASSERT_TRUE(fs::exists(path("out.h5.ckpt.tmp")));
    ASSERT_EQ(fs::exists(path("out.h5.ckpt")), k > 1);
  }

  std::string scene_;
};

INSTANTIATE_TEST_SUITE_P(Dim, Checkpoint, ::testing::Values(2, 3),
                         [](const auto& info) { return std::to_string(info.param) + "D"; });

// SIGKILL after random delays, resumed each time with --resume; after at least three kills, one
// of them after a checkpoint, the next run that starts from a checkpoint is left to finish.
TEST_P(Checkpoint, KilledAndResumedRunsGiveTheUninterruptedFile) {
  const double wall = reference();
  std::mt19937 rng(GetParam());
  std::uniform_real_distribution<double> delay(0.15 * wall, 0.6 * wall);
  int kills = 0, resumed = 0;
  for (int round = 0;; ++round) {
    ASSERT_LT(round, 30) << "no run finished from a checkpoint";
    const bool had = fs::exists(path("out.h5.ckpt"));
    const bool last = kills >= 3 && resumed >= 1 && had;
    const pid_t pid = start({"-o", "out.h5", "--resume"});
    if (!last) {
      std::this_thread::sleep_for(std::chrono::duration<double>(delay(rng)));
      kill(pid, SIGKILL);
    }
    const Outcome r = finish(pid);
    if (last) {
      ASSERT_EQ(r.status, 0) << r.err;
      break;
    }
    if (r.status == 0) continue;  // it finished before the kill: the checkpoint is gone
    ASSERT_EQ(r.status, -SIGKILL) << r.err;
    ++kills;
    resumed += had;
  }
  expect_same_as_reference();
  EXPECT_EQ(files(),
            (std::set<std::string>{scene_, "ref.h5", "ref.h5.xmf", "out.h5", "out.h5.xmf"}));
}

// SIGTERM (or SIGUSR1, as a batch system sends before its time limit) mid-run: the run writes a
// checkpoint at its next clock rebase and exits with status 4; --resume then finishes it with
// the uninterrupted run's file.
TEST_P(Checkpoint, SignalledRunCheckpointsAndResumesExactly) {
  const double wall = reference();
  int stopped = 0;
  for (int sig : {SIGTERM, SIGUSR1}) {
    const pid_t pid = start({"-o", "out.h5"});
    std::this_thread::sleep_for(std::chrono::duration<double>(0.3 * wall));
    kill(pid, sig);
    const Outcome r = finish(pid);
    if (r.status == 0) continue;  // finished before the signal arrived: nothing to resume
    ASSERT_EQ(r.status, 4) << r.err;
    ++stopped;
    EXPECT_NE(r.err.find("stopped by a signal"), std::string::npos) << r.err;
    ASSERT_TRUE(fs::exists(path("out.h5.ckpt")));
    EXPECT_FALSE(fs::exists(path("out.h5")));
    const Outcome again = run({"-o", "out.h5", "--resume"});
    ASSERT_EQ(again.status, 0) << again.err;
    expect_same_as_reference();
    fs::remove(path("out.h5"));
    fs::remove(path("out.h5.xmf"));
  }
  EXPECT_GT(stopped, 0) << "every run finished before its signal";
}

// With no clock rebase in sight (rebase_every = 1e5), a SIGTERM still ends the run within the
// grace of 10 s of wall clock: the engine is rebased at once, the checkpoint written, exit
// status 4; the checkpoint resumes, later than where it stopped.
TEST_P(Checkpoint, SignalWithNoRebaseInSightStopsWithinTheGrace) {
  const std::vector<std::string> args = {
      "-o", "out.h5", "--set", "run.rebase_every=1e5", "--set", "run.duration=1e6"};
  double stopped_at = 0.0;
  for (const bool resume : {false, true}) {
    std::vector<std::string> a = args;
    if (resume) a.push_back("--resume");
    const pid_t pid = start(a);
    std::this_thread::sleep_for(std::chrono::seconds(1));
    const auto t0 = std::chrono::steady_clock::now();
    kill(pid, SIGTERM);
    const Outcome r = finish(pid);
    const double took =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ASSERT_EQ(r.status, 4) << r.err;
    EXPECT_LT(took, 15.0);
    const std::size_t at = r.err.find("checkpoint at t = ");
    ASSERT_NE(at, std::string::npos) << r.err;
    const double t = std::stod(r.err.substr(at + 18));
    EXPECT_GT(t, stopped_at);
    stopped_at = t;
    ASSERT_TRUE(fs::exists(path("out.h5.ckpt")));
    EXPECT_FALSE(fs::exists(path("out.h5")));
  }
}

// A kill between a checkpoint's .tmp and its rename leaves the previous checkpoint, which
// resumes (the final file keeps the preparation time it records) to the uninterrupted file.
// Checkpoints come at t = 1, 2, ..., 11, the warm-up ends at 4; k = 1: none yet, a fresh start.
TEST_P(Checkpoint, KillDuringTheWriteKeepsThePreviousCheckpoint) {
  reference();
  for (int k : {1, 3, 5, 11}) {
    kill_at_checkpoint(k);
    double prepare = -1.0;
    if (k > 1) {
      const H5Reader ckpt(path("out.h5.ckpt"));
      prepare = ckpt.attr_double("/progress", "prepare_seconds");
      EXPECT_EQ(ckpt.attr_double("/engine", "origin"), k - 1.0);
      EXPECT_EQ(ckpt.attr_int64("/progress", "measuring"), k - 1 >= 4) << k;
    }
    const Outcome r = run({"-o", "out.h5", "--resume"});
    ASSERT_EQ(r.status, 0) << r.err;
    if (k > 1) {
      EXPECT_EQ(read_attr_double(path("out.h5"), "/run", "prepare_seconds"), prepare);
    }
    expect_same_as_reference();
    EXPECT_EQ(files(),
              (std::set<std::string>{scene_, "ref.h5", "ref.h5.xmf", "out.h5", "out.h5.xmf"}));
  }
}

// Under the capped re-entry (the lid's layer only, so entries are blocked and reflected) a run
// killed between checkpoints resumes to the uninterrupted file, its blocked count included.
TEST_P(Checkpoint, CappedReentryKilledAndResumedGivesTheUninterruptedFile) {
  const std::vector<std::string> capped = {"--set", "walls.bottom.reentry=capped", "--set",
                                           "walls.bottom.entry_depth=0"};
  auto with = [&](std::vector<std::string> args) {
    args.insert(args.end(), capped.begin(), capped.end());
    return args;
  };
  ASSERT_EQ(run(with({"-o", "ref.h5"})).status, 0);
  EXPECT_GT(H5Reader(path("ref.h5")).attr_int64("/run", "sieve_blocked"), 0);
  const Outcome killed =
      run(with({"-o", "out.h5"}), "CHUTE_TEST_KILL_BEFORE_RENAME=6");  // after checkpoint 5
  ASSERT_EQ(killed.status, -SIGKILL) << killed.err;
  const Outcome r = run(with({"-o", "out.h5", "--resume"}));
  ASSERT_EQ(r.status, 0) << r.err;
  expect_same_as_reference();
}

// With profiles in time blocks (of 1.5: the checkpoint at t = 6 falls inside the block (5.5, 7],
// and the last of the 6 blocks is shorter) a run killed after that checkpoint resumes to the
// uninterrupted file, blocks included.
TEST_P(Checkpoint, ProfileBlocksKilledAndResumedGiveTheUninterruptedFile) {
  const std::vector<std::string> blocks = {"--set", "observe.profiles.block=1.5"};
  auto with = [&](std::vector<std::string> args) {
    args.insert(args.end(), blocks.begin(), blocks.end());
    return args;
  };
  ASSERT_EQ(run(with({"-o", "ref.h5"})).status, 0);
  std::vector<hsize_t> dims;
  read_doubles(path("ref.h5"), "/observers/profiles/blocks/phi", &dims);
  EXPECT_EQ(dims, (std::vector<hsize_t>{6, GetParam() == 2 ? 30u : 20u}));  // L_y / dy slabs
  const Outcome killed = run(with({"-o", "out.h5"}), "CHUTE_TEST_KILL_BEFORE_RENAME=7");
  ASSERT_EQ(killed.status, -SIGKILL) << killed.err;
  EXPECT_EQ(H5Reader(path("out.h5.ckpt")).attr_double("/engine", "origin"), 6.0);
  const Outcome r = run(with({"-o", "out.h5", "--resume"}));
  ASSERT_EQ(r.status, 0) << r.err;
  expect_same_as_reference();
}

// Without a checkpoint, --resume runs from the start.
TEST_P(Checkpoint, ResumeWithoutCheckpointRunsFromTheStart) {
  reference();
  const Outcome r = run({"-o", "out.h5", "--resume"});
  ASSERT_EQ(r.status, 0) << r.err;
  expect_same_as_reference();
}

// Exit 2 and a one-line message naming the checkpoint; the directory is left as it was.
void expect_refused(const Outcome& r, const std::set<std::string>& before,
                    const std::set<std::string>& after, const std::string& why,
                    const std::string& file = "out.h5.ckpt") {
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.err.rfind("chute: " + file + ": ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(why), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  EXPECT_EQ(after, before);
}

TEST_P(Checkpoint, CheckpointOfAnotherSceneIsRefused) {
  kill_at_checkpoint(3);
  fs::remove(path("out.h5.ckpt.tmp"));
  const auto before = files();
  const Outcome r = run({"-o", "out.h5", "--resume", "--seed", "2"});
  expect_refused(r, before, files(), "checkpoint of another scene");
  EXPECT_NE(r.err.find("seed = 2"), std::string::npos) << r.err;
}

// A checkpoint of another build (its root attribute git_commit rewritten) is refused.
TEST_P(Checkpoint, CheckpointOfAnotherBuildIsRefused) {
  kill_at_checkpoint(3);
  fs::remove(path("out.h5.ckpt.tmp"));
  const hid_t f = H5Fopen(path("out.h5.ckpt").c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  ASSERT_GE(H5Adelete(f, "git_commit"), 0);
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, 7);
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t a = H5Acreate2(f, "git_commit", type, space, H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(H5Awrite(a, type, "0ther00"), 0);
  H5Aclose(a), H5Sclose(space), H5Tclose(type), H5Fclose(f);
  const auto before = files();
  const Outcome r = run({"-o", "out.h5", "--resume"});
  expect_refused(r, before, files(), "checkpoint written by another build");
}

TEST_P(Checkpoint, ForeignFileIsRefused) {
  reference();
  fs::copy_file(path("ref.h5"), path("out.h5.ckpt"));
  auto before = files();
  Outcome r = run({"-o", "out.h5", "--resume"});
  expect_refused(r, before, files(), "not a chute checkpoint");
  std::ofstream(path("out.h5.ckpt"), std::ios::trunc) << "not hdf5\n";
  before = files();
  r = run({"-o", "out.h5", "--resume"});
  expect_refused(r, before, files(), "not an HDF5 file");
}

TEST_P(Checkpoint, TruncatedCheckpointIsRefused) {
  kill_at_checkpoint(3);
  fs::remove(path("out.h5.ckpt.tmp"));
  const auto size = fs::file_size(path("out.h5.ckpt"));
  for (const auto keep : {size / 2, size - 1, std::uintmax_t{4000}}) {
    fs::resize_file(path("out.h5.ckpt"), keep);
    const auto before = files();
    const Outcome r = run({"-o", "out.h5", "--resume"});
    expect_refused(r, before, files(), "out.h5.ckpt");
  }
}

// The scenes that keep a collision log (the 2D one).
class CheckpointWithLog : public Checkpoint {};
INSTANTIATE_TEST_SUITE_P(Dim, CheckpointWithLog, ::testing::Values(2),
                         [](const auto& info) { return std::to_string(info.param) + "D"; });

// The collision log's journal must hold the rows the checkpoint counts.
TEST_P(CheckpointWithLog, TruncatedOrMissingJournalIsRefused) {
  kill_at_checkpoint(7);
  const std::int64_t rows = read_attr_int64(path("out.h5.ckpt"), "/progress", "log_rows");
  ASSERT_GT(rows, 0);
  fs::resize_file(path("out.h5.ckpt.log"), static_cast<std::uintmax_t>(rows));  // < 1 byte a row
  auto before = files();
  Outcome r = run({"-o", "out.h5", "--resume"});
  expect_refused(r, before, files(), "shorter than the checkpoint", "out.h5.ckpt.log");
  fs::remove(path("out.h5.ckpt.log"));
  before = files();
  r = run({"-o", "out.h5", "--resume"});
  expect_refused(r, before, files(), "cannot read the collision log journal", "out.h5.ckpt.log");
}

}  // namespace
}  // namespace chute
