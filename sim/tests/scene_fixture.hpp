// SceneTest: the fixture of the scene-parsing tests (test_scene.cpp, test_scene_observe.cpp):
// scene files written to a fresh directory per test, and the message parse_scene refuses one with.
#pragma once
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "io/scene.hpp"

namespace chute::test {

namespace fs = std::filesystem;

// A 3D chute with every observer section, shared by the round-trip and observe tests.
inline const char* const observe_scene = R"(dimension = 3

[box]
size = [32.0, 400.0, 32.0]

[grains]
count = 100

[run]
warmup = 10.0
duration = 100.0

[observe.profiles]
dy = 1.5
every = 0.5

[observe.width]
heights = [50, 200.5]
half_height = 3
dx = 0.5
every = 1

[observe.collision_times]
tau_min = 1e-6
tau_max = 1e3
per_decade = 30
linear_max = 10
linear_bins = 100
impulse_min = 1e-6
impulse_max = 10
blocks = 5
cutoffs = [0.1, 0.5]

[[observe.collision_times.region]]
name = "glass"
x = [14.5, 17.5]
y = [2, 40]

[[observe.collision_times.region]]
name = "Fluid_1"
x = [0, 32]
y = [100, 150]

[observe.snapshots]
times = [10.5, 50, 110]
)";

class SceneTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("chute_scene_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const fs::path path = dir_ / name;
    std::ofstream(path) << text;
    return path.string();
  }
  std::string error_of(const std::string& path, const std::vector<std::string>& sets = {}) {
    try {
      parse_scene(path, sets);
    } catch (const InputError& e) {
      return e.what();
    }
    return "(no error)";
  }
  fs::path dir_;
};

}  // namespace chute::test
