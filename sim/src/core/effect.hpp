// The one interface between the event loop (core/loop.hpp) and an effect. An effect is a type
// with any of the hooks below; the loop calls each hook of each effect of its assembly
// (effects/assembly.hpp) in the assembly's order, and compiles nothing for a hook no effect has.
// No hook is virtual. L is the loop: a Kernel<D, M> (core/kernel.hpp) that also has collide(i, j),
// restitution(i, j, v_n), contact(i, j) and schedule<E>(i, t); i, j are grains in storage order.
//
//   face response  static constexpr WallKind kind; bool respond(L&, int i, const Face&, double
//                  rho_dot): grain i is on a face of that kind and comes in (rho_dot: the growth of
//                  its radius): set its velocity; false when it left the box instead (the sieve)
//   pair           bool pair(L&, int i, int j): before a pair collision, both grains at their
//                  last event; true when the effect took the collision over (a sleeping partner)
//   restitution    void restitution(L&, int i, int j, double v_n, double& mu): mu of a pair
//                  collision at approach speed v_n; it starts at 1 (the law sets it, TC resets it)
//   contact        void contact(L&, int i, int j): after the impulse of a pair collision
//   settle         void settle(L&, int i, const Face&, double rho): after a face response, grain
//                  i of radius rho on the face's plane (the floor's rest rule)
//   after          void after(L&, int i): after any pair collision or face hit of grain i, before
//                  it predicts again (the rest rule of grains on grains)
//   event          void event(L&, int i): the event the effect scheduled for grain i is due
//   resync         void resync(L&): every event was predicted afresh from the state (a rebase)
//
// An effect with per-grain state declares it, and the kernel keeps it (core/columns.hpp):
//   columns        static constexpr GrainColumn columns[]: name, initial value, whether it holds
//                  times on the rebased clock, units; read and written as L::column<E>(k)[i]
//
// An effect is built from the world, E(const World<D>&), or default-constructed.
#pragma once
#include <concepts>
#include <cstddef>
#include <iterator>

#include "core/columns.hpp"
#include "core/walls.hpp"

namespace chute {

template <class... E>
struct List {};  // effect types, as the assembly lists them

template <class E>
concept HasColumns = requires {
  { std::size(E::columns) } -> std::convertible_to<std::size_t>;
  { E::columns[0] } -> std::convertible_to<GrainColumn>;
};
template <class E, class L>
concept FaceResponse = requires(E& e, L& l, const Face& f) {
  { E::kind } -> std::convertible_to<WallKind>;
  { e.respond(l, 0, f, 0.0) } -> std::same_as<bool>;
};
template <class E, class L>
concept PairHook = requires(E& e, L& l) {
  { e.pair(l, 0, 0) } -> std::same_as<bool>;
};
template <class E, class L>
concept RestitutionHook = requires(E& e, L& l, double& mu) {
  e.restitution(l, 0, 0, 0.0, mu);
};
template <class E, class L>
concept ContactHook = requires(E& e, L& l) {
  e.contact(l, 0, 0);
};
template <class E, class L>
concept SettleHook = requires(E& e, L& l, const Face& f) {
  e.settle(l, 0, f, 0.0);
};
template <class E, class L>
concept AfterHook = requires(E& e, L& l) {
  e.after(l, 0);
};
template <class E, class L>
concept EventHook = requires(E& e, L& l) {
  e.event(l, 0);
};
template <class E, class L>
concept ResyncHook = requires(E& e, L& l) {
  e.resync(l);
};

}  // namespace chute
