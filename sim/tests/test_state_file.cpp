// [state] file: a run starts from the final /state of an earlier output. The grains are taken bit
// for bit (positions, velocities, radii, masses r^D), grains across a periodic face included; an
// elastic box started from them keeps their kinetic energy; bad state files exit 2 naming the
// scene's file, line and key, and write nothing.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>

#include "io/build.hpp"
#include "io/h5_reader.hpp"
#include "io/scene.hpp"
#include "scratch.hpp"

namespace fs = std::filesystem;

namespace chute {
namespace {

using test::quote;

class StateFile : public ::testing::TestWithParam<int>, protected test::Scratch {
 protected:
  StateFile() : Scratch("chute_state") {}
  void SetUp() override {
    const int d = GetParam();
    const fs::path from = std::string(CHUTE_SOURCE_DIR) + "/sim/scenes/tests/chute_small_" +
                          std::to_string(d) + "d.toml";
    fs::copy_file(from, work_ / "chute.toml");
    ASSERT_EQ(chute("run chute.toml -o warm.h5 --quiet --set run.warmup=2 --set run.duration=3"), 0)
        << err();
  }
  // Runs `chute ARGS` in the work directory, stdout to `out` there; the exit status.
  int chute(const std::string& args, const std::string& out = "/dev/null") const {
    const std::string cmd = "cd " + quote(work_.string()) + " && " + quote(CHUTE_BINARY) + " " +
                            args + " >" + quote(out) + " 2>" + quote((root_ / "stderr").string());
    const int w = std::system(cmd.c_str());
    return w != -1 && WIFEXITED(w) ? WEXITSTATUS(w) : -1;
  }
  std::string err() const { return test::slurp(root_ / "stderr"); }

  // An elastic box of the test chute's size, walls of the chute's kind of axis, no gravity.
  std::string elastic_box(const std::string& file, const std::string& extra = "") const {
    const bool three = GetParam() == 3;
    return std::string("dimension = ") + (three ? "3" : "2") +
           "\n[box]\nsize = " + (three ? "[8.0, 60.0, 8.0]" : "[20.0, 80.0]") + "\n" + extra +
           "[state]\nfile = \"" + file + "\"\n" +
           (three ? "[walls.z]\ntype = \"periodic\"\n" : "") +
           "[run]\nwarmup = 0.0\nduration = 2.0\n";
  }
};

INSTANTIATE_TEST_SUITE_P(Dim, StateFile, ::testing::Values(2, 3),
                         [](const auto& info) { return std::to_string(info.param) + "d"; });

template <int D>
void expect_start_is_the_state(const std::string& scene, const std::string& warm) {
  const Scene s = parse_scene(scene);
  const State<D> st = initial_state<D>(s, build_world<D>(s));
  const auto r = read_doubles(warm, "/state/position"), v = read_doubles(warm, "/state/velocity");
  const auto radius = read_doubles(warm, "/state/radius"), mass = read_doubles(warm, "/state/mass");
  ASSERT_EQ(st.r.size(), radius.size());
  bool crosses_periodic_face = false;
  for (std::size_t i = 0; i < radius.size(); ++i) {
    for (int a = 0; a < D; ++a) {
      EXPECT_EQ(st.r[i][a], r[i * D + a]) << i;
      EXPECT_EQ(st.v[i][a], v[i * D + a]) << i;
    }
    EXPECT_EQ(st.radius[i], radius[i]);
    EXPECT_DOUBLE_EQ(st.mass[i], mass[i]);
    if (D == 3) {
      crosses_periodic_face |= st.r[i][2] < st.radius[i] || st.r[i][2] > 8.0 - st.radius[i];
    }
  }
  if (D == 3) {
    EXPECT_TRUE(crosses_periodic_face) << "the test should cover a grain across z = 0";
  }
}

double kinetic_energy(const std::string& file) {
  const auto v = read_doubles(file, "/state/velocity"), m = read_doubles(file, "/state/mass");
  const std::size_t D = v.size() / m.size();
  double e = 0.0;
  for (std::size_t i = 0; i < m.size(); ++i)
    for (std::size_t a = 0; a < D; ++a) e += 0.5 * m[i] * v[i * D + a] * v[i * D + a];
  return e;
}

TEST_P(StateFile, StartIsTheSavedStateBitForBit) {
  write("box.toml", elastic_box(path("warm.h5")));
  if (GetParam() == 2) {
    expect_start_is_the_state<2>(path("box.toml"), path("warm.h5"));
  } else {
    expect_start_is_the_state<3>(path("box.toml"), path("warm.h5"));
  }
}

TEST_P(StateFile, ElasticBoxKeepsTheStatesEnergy) {
  write("box.toml", elastic_box("warm.h5"));
  ASSERT_EQ(chute("run box.toml -o box.h5 --quiet"), 0) << err();
  const double e0 = kinetic_energy(path("warm.h5")), e1 = kinetic_energy(path("box.h5"));
  EXPECT_GT(read_attr_int64(path("box.h5"), "/run", "collisions"), 1000);
  EXPECT_NEAR(e1 / e0, 1.0, 1e-12);
}

TEST_P(StateFile, CheckRoundTripKeepsTheFile) {
  write("box.toml", elastic_box("warm.h5"));
  ASSERT_EQ(chute("check box.toml", "resolved.toml"), 0) << err();
  ASSERT_EQ(chute("check resolved.toml", "again.toml"), 0) << err();
  const auto slurp = [&](const std::string& name) { return test::slurp(work_ / name); };
  EXPECT_EQ(slurp("again.toml"), slurp("resolved.toml"));
  EXPECT_NE(slurp("resolved.toml").find("[state]\nfile = 'warm.h5'\n"), std::string::npos)
      << slurp("resolved.toml");
}

TEST_P(StateFile, BadStateFilesExitTwoAndWriteNothing) {
  write("text.h5", "not hdf5\n");
  const std::string other = GetParam() == 2 ? "chute_small_3d" : "chute_small_2d";
  fs::copy_file(std::string(CHUTE_SOURCE_DIR) + "/sim/scenes/tests/" + other + ".toml",
                work_ / "other.toml");
  ASSERT_EQ(chute("run other.toml -o other.h5 --quiet --set run.warmup=0 --set run.duration=0.1"),
            0)
      << err();
  const std::string grains = "[grains]\ncount = 10\n";
  struct Case {
    std::string scene, message;
  };
  const Case cases[] = {
      {elastic_box("missing.h5"), "missing.h5: no such file"},
      {elastic_box("text.h5"), "text.h5: not an HDF5 file"},
      {elastic_box("other.h5"), "D state, the scene is"},
      {elastic_box("warm.h5", grains), "key 'state': give one of [grains], [[grain]] tables"},
  };
  for (const Case& c : cases) {
    write("bad.toml", c.scene);
    const std::set<std::string> before = files();
    EXPECT_EQ(chute("run bad.toml -o out.h5 --quiet"), 2) << c.message;
    EXPECT_NE(err().find("bad.toml:"), std::string::npos) << err();
    EXPECT_NE(err().find(c.message), std::string::npos) << err();
    EXPECT_EQ(files(), before);
  }
  // A box smaller than the one the state came from leaves grains outside it.
  std::string small = elastic_box("warm.h5");
  small.replace(small.find(GetParam() == 2 ? "80.0" : "60.0"), 4, "30.0");
  write("bad.toml", small);
  EXPECT_EQ(chute("run bad.toml -o out.h5 --quiet"), 2);
  EXPECT_NE(err().find("key 'state.file'"), std::string::npos) << err();
  EXPECT_NE(err().find("is outside the box"), std::string::npos) << err();
}

}  // namespace
}  // namespace chute
