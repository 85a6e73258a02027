// The engines of dimension D = 2: every assembly of effects (effects/assembly.hpp) for each mode.
#include "effects/assembly.hpp"

namespace chute {

template std::unique_ptr<Kernel<2, Mode::free>> assemble<2, Mode::free>(const World<2>&,
                                                                        const State<2>&);
template std::unique_ptr<Kernel<2, Mode::free>> assemble<2, Mode::free>(const World<2>&,
                                                                        const EngineImage<2>&);
template std::unique_ptr<Kernel<2, Mode::gravity>> assemble<2, Mode::gravity>(const World<2>&,
                                                                              const State<2>&);
template std::unique_ptr<Kernel<2, Mode::gravity>> assemble<2, Mode::gravity>(
    const World<2>&, const EngineImage<2>&);
template std::unique_ptr<Kernel<2, Mode::growth>> assemble<2, Mode::growth>(const World<2>&,
                                                                            const State<2>&);

}  // namespace chute
