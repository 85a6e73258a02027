// Builds the observers a scene names under [observe.*]; an absent section builds nothing.
#include "observers/collision_times.hpp"
#include "observers/observer.hpp"
#include "observers/profiles.hpp"
#include "observers/snapshots.hpp"
#include "observers/width.hpp"

namespace chute {

template <int D>
std::vector<std::unique_ptr<Observer<D>>> make_observers(const Scene& s, const Window<D>& w) {
  std::vector<std::unique_ptr<Observer<D>>> out;
  if (s.observe.profiles) out.push_back(std::make_unique<Profiles<D>>(*s.observe.profiles, w));
  if (s.observe.width) out.push_back(std::make_unique<WidthProfiles<D>>(*s.observe.width, w));
  if (s.observe.collision_times)
    out.push_back(std::make_unique<CollisionTimes<D>>(*s.observe.collision_times, w));
  if (s.observe.snapshots) out.push_back(std::make_unique<Snapshots<D>>(*s.observe.snapshots, w));
  return out;
}

template std::vector<std::unique_ptr<Observer<2>>> make_observers<2>(const Scene&,
                                                                     const Window<2>&);
template std::vector<std::unique_ptr<Observer<3>>> make_observers<3>(const Scene&,
                                                                     const Window<3>&);

}  // namespace chute
