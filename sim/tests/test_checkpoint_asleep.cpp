// A checkpoint of a settling pile, with sleeping grains (the rest rule), is read back whole and
// resumes the run exactly: the small 2D and 3D chutes closed at the bottom, settled for 60 time
// units, written as a checkpoint (io/checkpoint.hpp) and read again; the engine resumed from the
// file and the one resumed from the image in memory run on 20 time units to the same state.
#include <gtest/gtest.h>

#include <algorithm>

#include "helpers.hpp"
#include "io/checkpoint.hpp"
#include "scratch.hpp"

namespace chute {
namespace {

template <int D>
void asleep_checkpoint() {
  const char* name = D == 2 ? "tests/chute_small_2d.toml" : "tests/chute_small_3d.toml";
  const Scene sc = parse_scene(test::scene_path(name), {"walls.bottom.p=1.0"});
  const World<D> w = build_world<D>(sc);
  Engine<D, Mode::gravity> e(w, initial_state<D>(sc, w));
  e.run_until(60.0);
  EngineImage<D> im;
  e.on_rebase([&] { im = e.image(); });
  e.rebase_now();
  ASSERT_GT(std::count(im.resting.begin(), im.resting.end(), std::uint8_t{3}), 0);
  test::Scratch dir("chute_ckpt_asleep");
  const std::string path = dir.path("out.h5.ckpt");
  {
    H5Writer out(path);
    write_checkpoint_state<D>(out, sc, im);
    out.commit();
  }
  const EngineImage<D> back = read_image<D>(open_checkpoint(path, sc), im.size());
  EXPECT_EQ(back.resting, im.resting);
  Engine<D, Mode::gravity> from_file(w, back), from_memory(w, im);
  from_file.run_until(80.0);
  from_memory.run_until(80.0);
  const State<D> a = from_file.state(), b = from_memory.state();
  EXPECT_EQ(a.r, b.r);
  EXPECT_EQ(a.v, b.v);
  EXPECT_EQ(from_file.counters.events, from_memory.counters.events);
}

TEST(CheckpointAsleep, SettlingPileResumes2D) { asleep_checkpoint<2>(); }
TEST(CheckpointAsleep, SettlingPileResumes3D) { asleep_checkpoint<3>(); }

}  // namespace
}  // namespace chute
