// Initial grains from the seed: radii by the polydispersity form, positions by random sequential
// addition at a dilute radius scale s0, then Lubachevsky-Stillinger growth s0 -> 1 (elastic, no
// gravity, thermostatted) so dense states are disordered fluids, not lattices (core/prepare.cpp).
#pragma once
#include <string>

#include "core/grains.hpp"
#include "core/world.hpp"

namespace chute {

// The grains of g in the world w, from w.seed; InputError naming `file` when they do not fit.
template <int D>
State<D> prepare_grains(const GrainsSpec& g, const World<D>& w, const std::string& file);

}  // namespace chute
