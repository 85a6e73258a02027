// Which effects an engine is assembled from, chosen from its world (and its start, whose waiting
// grains need a waiting line), in the order the loop calls their hooks:
//   face responses    Reflect, Lossy (effects/responses.hpp): always;
//   pair law          PairLaw<Constant> or PairLaw<VelocityDependent>; none when elastic;
//   TC model          Tc, when World::tc > 0;
//   sieve             Sieve, when a face is a sieve or a grain starts waiting;
//   under gravity     FloorRest always, Sleep when World::sleep_speed > 0.
// During growth (preparation) only the responses: every face then reflects elastically.
// Each optional effect doubles the assemblies compiled: 12 without gravity, 24 with, 1 for growth,
// per dimension (assemble_2d.cpp, assemble_3d.cpp).
#pragma once
#include <algorithm>

#include "core/assemble.hpp"
#include "core/loop.hpp"
#include "effects/floor_rest.hpp"
#include "effects/pair_law.hpp"
#include "effects/responses.hpp"
#include "effects/sieve.hpp"
#include "effects/sleep.hpp"
#include "effects/tc.hpp"

namespace chute::assembly {

// f(List<Fx..., E>) when on, else f(List<Fx...>): both are compiled.
template <class E, class... Fx, class F>
auto maybe(bool on, List<Fx...>, F&& f) {
  return on ? f(List<Fx..., E>{}) : f(List<Fx...>{});
}

template <class E, class... Fx>
List<Fx..., E> append(List<Fx...>) {
  return {};
}

template <int D>
bool has_sieve(const World<D>& w) {
  return std::any_of(w.faces.begin(), w.faces.end(),
                     [](const Face& f) { return f.kind == Sieve::kind; });
}
template <int D, Mode M>
bool has_waiting(const State<D>& s) {
  return std::any_of(s.waiting.begin(), s.waiting.end(), [](auto x) { return x != 0; });
}
template <int D, Mode M>
bool has_waiting(const EngineImage<D>& im) {
  return std::count(im.resting.begin(), im.resting.end(), Kernel<D, M>::kWaiting) > 0;
}

template <int D, Mode M, class Start>
std::unique_ptr<Kernel<D, M>> build(const World<D>& w, const Start& s) {
  auto make = [&]<class... Fx>(List<Fx...>) -> std::unique_ptr<Kernel<D, M>> {
    return std::make_unique<Loop<D, M, Fx...>>(w, s);
  };
  const Responses base{};
  if constexpr (M == Mode::growth) {
    return make(base);
  } else {
    auto rest = [&](auto fx) {
      return maybe<Sieve>(has_sieve(w) || has_waiting<D, M>(s), fx, [&](auto fx1) {
        if constexpr (M == Mode::gravity)
          return maybe<Sleep>(w.sleep_speed > 0.0, append<FloorRest>(fx1), make);
        else
          return make(fx1);
      });
    };
    auto with_tc = [&](auto fx) { return maybe<Tc>(w.tc > 0.0, fx, rest); };
    switch (w.law.law) {
      case LawKind::constant:
        return with_tc(append<PairLaw<Constant>>(base));
      case LawKind::velocity_dependent:
        return with_tc(append<PairLaw<VelocityDependent>>(base));
      case LawKind::elastic:
        break;
    }
    return with_tc(base);
  }
}

}  // namespace chute::assembly

namespace chute {

template <int D, Mode M>
std::unique_ptr<Kernel<D, M>> assemble(const World<D>& w, const State<D>& s) {
  return assembly::build<D, M>(w, s);
}
template <int D, Mode M>
std::unique_ptr<Kernel<D, M>> assemble(const World<D>& w, const EngineImage<D>& im) {
  return assembly::build<D, M>(w, im);
}

}  // namespace chute
