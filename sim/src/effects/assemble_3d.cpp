// The engines of dimension D = 3: every assembly of effects (effects/assembly.hpp) for each mode.
#include "effects/assembly.hpp"

namespace chute {

template std::unique_ptr<Kernel<3, Mode::free>> assemble<3, Mode::free>(const World<3>&,
                                                                        const State<3>&);
template std::unique_ptr<Kernel<3, Mode::free>> assemble<3, Mode::free>(const World<3>&,
                                                                        const EngineImage<3>&);
template std::unique_ptr<Kernel<3, Mode::gravity>> assemble<3, Mode::gravity>(const World<3>&,
                                                                              const State<3>&);
template std::unique_ptr<Kernel<3, Mode::gravity>> assemble<3, Mode::gravity>(
    const World<3>&, const EngineImage<3>&);
template std::unique_ptr<Kernel<3, Mode::growth>> assemble<3, Mode::growth>(const World<3>&,
                                                                            const State<3>&);

}  // namespace chute
