// The engine of a world: a Kernel with the event loop of exactly the effects the world has
// (effects/assembly.hpp; instantiated in assemble_2d.cpp, assemble_3d.cpp).
#pragma once
#include <memory>

#include "core/engine_image.hpp"
#include "core/kernel.hpp"
#include "core/world.hpp"

namespace chute {

template <int D, Mode M>
std::unique_ptr<Kernel<D, M>> assemble(const World<D>& w, const State<D>& s);
template <int D, Mode M>
std::unique_ptr<Kernel<D, M>> assemble(const World<D>& w, const EngineImage<D>& im);

}  // namespace chute
