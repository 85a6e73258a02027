#include "core/engine.hpp"

#include "core/assemble.hpp"

namespace chute {

template <int D, Mode M>
Engine<D, M>::Engine(const World<D>& w, const State<D>& s)
    : k_(assemble<D, M>(w, s)), counters(k_->counters), tally(k_->tally) {}

template <int D, Mode M>
Engine<D, M>::Engine(const World<D>& w, const EngineImage<D>& im) requires(M != Mode::growth)
    : k_(assemble<D, M>(w, im)), counters(k_->counters), tally(k_->tally) {}

template <int D, Mode M>
Engine<D, M>::~Engine() = default;

template <int D, Mode M>
void Engine<D, M>::run_until(double t) {
  k_->run_until(t);
}
template <int D, Mode M>
double Engine<D, M>::time() const {
  return k_->time();
}
template <int D, Mode M>
State<D> Engine<D, M>::state() const {
  return k_->state();
}
template <int D, Mode M>
EngineImage<D> Engine<D, M>::image() const {
  return k_->image();
}
template <int D, Mode M>
void Engine<D, M>::on_rebase(std::function<void()> hook) {
  k_->on_rebase = std::move(hook);
}
template <int D, Mode M>
void Engine<D, M>::on_tick(std::function<void()> hook) {
  k_->on_ticks.push_back(std::move(hook));
}
template <int D, Mode M>
void Engine<D, M>::rebase_now() {
  k_->rebase(k_->now);
}
template <int D, Mode M>
void Engine<D, M>::add_sink(EventSink* sink, bool pairs, bool faces) {
  if (pairs) k_->pair_sinks.push_back(sink);
  if (faces) k_->face_sinks.push_back(sink);
}
template <int D, Mode M>
int Engine<D, M>::waiting() const {
  return k_->n_waiting;
}
template <int D, Mode M>
double Engine<D, M>::waiting_integral(bool by_mass) const {
  return k_->waiting_integral(by_mass);
}

template class Engine<2, Mode::free>;
template class Engine<2, Mode::gravity>;
template class Engine<2, Mode::growth>;
template class Engine<3, Mode::free>;
template class Engine<3, Mode::gravity>;
template class Engine<3, Mode::growth>;

}  // namespace chute
