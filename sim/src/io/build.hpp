// From a validated Scene to what the engine is built from: World<D> (box, faces, laws) and the
// initial State<D> (explicit [[grain]] tables, or [grains] placed and grown from the seed).
#pragma once
#include "core/world.hpp"
#include "io/scene.hpp"

namespace chute {

template <int D>
World<D> build_world(const Scene& s);

// Radii from the seed by the scene's polydispersity form; mass = (r / a)^D.
template <int D>
State<D> initial_state(const Scene& s, const World<D>& w);

bool axis_periodic(const Scene& s, int axis);

}  // namespace chute
