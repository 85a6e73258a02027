// The worked example of docs/adding-an-effect.md: Wear, a pair law with a parameter and a
// per-grain column, defined and assembled here in the test only. Each pair collision wears both
// grains: a collision of grains that have had h_i and h_j pair collisions before has its
// restitution divided by 1 + rate (h_i + h_j) (after the pair law, which sets mu). The column
// `wear_hits` (h) is the kernel's to keep: it moves with the grains when a rebase sorts them by
// cell, stays as it is at a rebase (it is not a time), and goes into the image and a checkpoint
// by name. Checked: a head-on pair in a box, whose second collision is softer; a gas with a clock
// rebase every 0.5, whose column equals each grain's pair collisions as a sink counts them; an
// engine resumed from the image, and from a checkpoint file, continues bit for bit.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "core/loop.hpp"
#include "effects/pair_law.hpp"
#include "effects/responses.hpp"
#include "helpers.hpp"
#include "io/checkpoint.hpp"
#include "scratch.hpp"

namespace chute {
namespace {

// --- the effect: one type, its column and its parameter ---
struct Wear {
  static constexpr GrainColumn columns[] = {{"wear_hits", 0.0, false, "count"}};
  double rate;
  template <int D>
  explicit Wear(const World<D>& w) : rate(w.param("wear.rate")) {}
  template <class L>
  void restitution(L& e, int i, int j, double, double& mu) const {
    const double* hits = e.template column<Wear>(0);
    mu /= 1.0 + rate * (hits[i] + hits[j]);
  }
  template <class L>
  void contact(L& e, int i, int j) const {
    double* hits = e.template column<Wear>(0);
    hits[i] += 1.0;
    hits[j] += 1.0;
  }
};

// --- its assembly, here by hand: the responses, the constant law, then Wear ---
template <int D>
using Worn = Loop<D, Mode::free, Reflect, Lossy, PairLaw<Constant>, Wear>;

template <int D>
World<D> worn_world(const Vec<D>& L, double mu, double rate) {
  World<D> w = test::box_world<D>(L);
  w.law.law = LawKind::constant;
  w.law.mu_const = mu;
  w.params = {{"wear.rate", rate}};
  return w;
}

template <int D>
const ImageColumn& hits_of(const EngineImage<D>& im) {
  const ImageColumn* c = im.column("wear_hits");
  if (c == nullptr) throw std::runtime_error("no column wear_hits");
  return *c;
}

// Two grains of radius 1 meet head-on at x = 5 at t = 1 (mu = 0.8: they part at 0.8), bounce off
// the elastic x faces and meet again at t = 8.5, now worn once each: mu = 0.8 / (1 + 0.5 * 2).
template <int D>
void head_on() {
  const World<D> w = worn_world<D>(Vec<D>::Constant(10.0), 0.8, 0.5);
  test::Grains<D> g;
  Vec<D> r = Vec<D>::Constant(5.0), v = Vec<D>::Zero();
  r[0] = 3.0, v[0] = 1.0;
  g.add(r, v, 1.0);
  r[0] = 7.0, v[0] = -1.0;
  g.add(r, v, 1.0);
  Worn<D> e(w, g.s);
  e.run_until(4.0);  // before either reaches its x face (t = 4.75)
  EXPECT_NEAR(e.state().v[0][0], -0.8, 1e-12);
  EXPECT_NEAR(e.state().v[1][0], 0.8, 1e-12);
  e.run_until(9.0);
  EXPECT_EQ(e.counters.collisions, 2);
  EXPECT_NEAR(e.state().v[0][0], -0.32, 1e-12);
  EXPECT_NEAR(e.state().v[1][0], 0.32, 1e-12);
  e.rebase(e.now);
  const EngineImage<D> im = e.image();
  const ImageColumn& hits = hits_of(im);
  EXPECT_EQ(hits.values, (std::vector<double>{2.0, 2.0}));
  EXPECT_FALSE(hits.clock);
}

TEST(Wear, SecondCollisionIsSofter2D) { head_on<2>(); }
TEST(Wear, SecondCollisionIsSofter3D) { head_on<3>(); }

// Pair collisions per grain identity, as the engine reports them.
struct PerGrain : EventSink {
  std::map<int, double> hits;
  void pair(const PairHit& h) override {
    hits[h.i] += 1.0;
    hits[h.j] += 1.0;
  }
};

// 200 grains in a periodic box at phi = 0.3, nearly elastic, rebased (sorted by cell) every 0.5.
template <int D>
World<D> gas_world() {
  World<D> w = test::periodic_world<D>(test::box_side<D>(200, 0.3), 0.4, 7);
  w.law.law = LawKind::constant;
  w.law.mu_const = 0.99;
  w.params = {{"wear.rate", 1e-3}};
  w.rebase_every = 0.5;
  return w;
}

template <int D>
void column_follows_the_grains() {
  const World<D> w = gas_world<D>();
  Worn<D> e(w, test::gas<D>(200, w));
  PerGrain sink;
  e.pair_sinks.push_back(&sink);
  e.run_until(3.0);
  e.rebase(e.now);
  const EngineImage<D> im = e.image();
  ASSERT_GT(e.counters.rebases, 6);
  ASSERT_GT(e.counters.collisions, 300);
  const ImageColumn& hits = hits_of(im);
  for (int k = 0; k < im.size(); ++k) EXPECT_EQ(hits.values[k], sink.hits[im.id[k]]) << k;
}

TEST(Wear, ColumnFollowsTheGrainsThroughRebases2D) { column_follows_the_grains<2>(); }
TEST(Wear, ColumnFollowsTheGrainsThroughRebases3D) { column_follows_the_grains<3>(); }

// Resumed from the image at t = 1.5, directly and through a checkpoint file, the engine ends at
// t = 3 exactly as the uninterrupted one.
template <int D>
void resumes_bit_for_bit() {
  const World<D> w = gas_world<D>();
  const State<D> start = test::gas<D>(200, w);
  Worn<D> straight(w, start);
  straight.run_until(3.0);
  Worn<D> first(w, start);
  first.run_until(1.5);
  first.rebase(first.now);
  const EngineImage<D> im = first.image();
  const test::Scratch dir("wear");
  const std::string file = dir.path("wear.h5.ckpt");
  {
    H5Writer out(file);
    write_checkpoint_state<D>(out, Scene{}, im);
    out.commit();
  }
  const EngineImage<D> read = read_image<D>(H5Reader(file), im.size());
  EXPECT_EQ(hits_of(read).values, hits_of(im).values);
  for (const EngineImage<D>* from : {&im, &read}) {
    Worn<D> resumed(w, *from);
    resumed.run_until(3.0);
    const State<D> a = straight.state(), b = resumed.state();
    EXPECT_EQ(resumed.counters.collisions, straight.counters.collisions);
    for (int i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a.r[i], b.r[i]) << i;
      EXPECT_EQ(a.v[i], b.v[i]) << i;
    }
  }
}

TEST(Wear, ResumesBitForBit2D) { resumes_bit_for_bit<2>(); }
TEST(Wear, ResumesBitForBit3D) { resumes_bit_for_bit<3>(); }

}  // namespace
}  // namespace chute
