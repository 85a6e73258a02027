// Builds the observers a scene names under [observe.*]; an absent section builds nothing.
#include "observers/observer.hpp"
#if __has_include("observers/collision_times.hpp")
#include "observers/collision_times.hpp"
#define CHUTE_HAS_COLLISION_TIMES
#endif
#if __has_include("observers/profiles.hpp")
#include "observers/profiles.hpp"
#define CHUTE_HAS_PROFILES
#endif
#if __has_include("observers/snapshots.hpp")
#include "observers/snapshots.hpp"
#define CHUTE_HAS_SNAPSHOTS
#endif
#if __has_include("observers/width.hpp")
#include "observers/width.hpp"
#define CHUTE_HAS_WIDTH
#endif

namespace chute {

template <int D>
std::vector<std::unique_ptr<Observer<D>>> make_observers(const Scene& s, const Window<D>& w) {
  std::vector<std::unique_ptr<Observer<D>>> out;
#ifdef CHUTE_HAS_PROFILES
  if (s.observe.profiles) out.push_back(std::make_unique<Profiles<D>>(*s.observe.profiles, w));
#endif
#ifdef CHUTE_HAS_WIDTH
  if (s.observe.width) out.push_back(std::make_unique<WidthProfiles<D>>(*s.observe.width, w));
#endif
#ifdef CHUTE_HAS_COLLISION_TIMES
  if (s.observe.collision_times)
    out.push_back(std::make_unique<CollisionTimes<D>>(*s.observe.collision_times, w));
#endif
#ifdef CHUTE_HAS_SNAPSHOTS
  if (s.observe.snapshots) out.push_back(std::make_unique<Snapshots<D>>(*s.observe.snapshots, w));
#endif
  return out;
}

template std::vector<std::unique_ptr<Observer<2>>> make_observers<2>(const Scene&, const Window<2>&);
template std::vector<std::unique_ptr<Observer<3>>> make_observers<3>(const Scene&, const Window<3>&);

}  // namespace chute
