// The engine's counters and their one registry: each counter's name (the attribute of the run
// file's /run group, docs/output.md; checkpoints use the same names), what /run writes of it and
// its meaning. app/run.cpp writes /run from kCounters, io/checkpoint.cpp writes and reads
// checkpoints from it: a counter added here is in both, a counter missing here is in neither.
#pragma once
#include <string_view>

namespace chute {

struct Counters {
  long long events = 0, collisions = 0, face_hits = 0, cube_exits = 0, stale = 0;
  long long tc_elastic = 0, rests = 0, apexes = 0, grazing = 0, reentries = 0, rebases = 0;
  // Pair collisions at which the centres, advanced to the predicted time, are closer than contact:
  // round-off in the predicted time, by any amount up to overlap_tolerance (about half of the
  // collisions of a dense chute).
  long long overlapping = 0;
  // Pair collisions made at once because their prediction found the pair overlapping by round-off
  // and approaching: the collide-now rule of core/roots.hpp acting (not counted when stale).
  long long collide_now = 0;
  long long entry_retries = 0;      // failed entry attempts from the sieve's waiting line
  long long entry_blocked = 0;      // capped re-entry: transmissions reflected, no spot free
  long long waiting_max = 0;        // most grains ever waiting at once
  long long sleeps = 0, wakes = 0;  // rest rule: grains put to sleep, sleepers woken
  long long sleeper_hits = 0;       // collisions with a sleeping grain that did not wake it
  long long landings = 0;           // sleeps of grains that met a sleeper at v_n <= sleep_speed
  double waiting_time = 0.0;        // sum of the waits of grains that have entered (grain x time)
  double waiting_mass_time = 0.0;   // the same weighted by mass (M x time): gravity's deficit / g
  double feed_momentum = 0.0;  // y-momentum the sieve's drop gave re-entering grains (M sqrt(g a))
  double max_overlap = 0.0;
};

// What /run writes of a counter; a checkpoint stores every counter as it stands.
enum class CounterKind {
  total,     // its value since the start of the run (warm-up included)
  both,      // the total, and its value over the measured time as measured_<name>
  measured,  // its value over the measured time only (less its value at the end of the warm-up)
  internal,  // nothing: /run has what is derived from it (checkpoints only)
};

struct CounterEntry {
  std::string_view name;       // /run attribute and checkpoint attribute
  long long Counters::*count;  // an int64 counter, or
  double Counters::*value;     // a float one (the other is null)
  CounterKind kind;
  std::string_view meaning;  // a short form of docs/output.md's
};

constexpr CounterEntry count_entry(std::string_view name, long long Counters::*c, CounterKind k,
                                   std::string_view meaning) {
  return {name, c, nullptr, k, meaning};
}
constexpr CounterEntry value_entry(std::string_view name, double Counters::*v, CounterKind k,
                                   std::string_view meaning) {
  return {name, nullptr, v, k, meaning};
}

// In the order /run has always written them.
inline constexpr CounterEntry kCounters[] = {
    count_entry("events", &Counters::events, CounterKind::both, "grain events processed"),
    count_entry("collisions", &Counters::collisions, CounterKind::both, "pair collisions"),
    count_entry("face_hits", &Counters::face_hits, CounterKind::total, "reflections at faces"),
    count_entry("cube_exits", &Counters::cube_exits, CounterKind::total, "neighbour-cube exits"),
    count_entry("stale_events", &Counters::stale, CounterKind::total,
                "pair events dropped: the partner had moved on"),
    count_entry("tc_elastic", &Counters::tc_elastic, CounterKind::total,
                "collisions made elastic by the TC model"),
    count_entry("floor_rests", &Counters::rests, CounterKind::total,
                "grains come to rest on the bottom face"),
    count_entry("apex_events", &Counters::apexes, CounterKind::total,
                "face events at the apex of a grain inside the face by round-off"),
    count_entry("grazing", &Counters::grazing, CounterKind::total,
                "pair events at contact without approach"),
    count_entry("overlapping_collisions", &Counters::overlapping, CounterKind::total,
                "pair collisions closer than contact by round-off"),
    count_entry("collide_now", &Counters::collide_now, CounterKind::total,
                "pair collisions made at once by the collide-now rule"),
    count_entry("sieve_reentries", &Counters::reentries, CounterKind::total,
                "grains that entered from the sieve's waiting line"),
    count_entry("rebases", &Counters::rebases, CounterKind::total, "clock rebases"),
    count_entry("sieve_entry_retries", &Counters::entry_retries, CounterKind::total,
                "entry attempts that found no free spot"),
    count_entry("sieve_blocked", &Counters::entry_blocked, CounterKind::total,
                "capped re-entry: transmissions reflected, no spot free"),
    count_entry("sieve_waiting_max", &Counters::waiting_max, CounterKind::total,
                "most grains in the waiting line at once"),
    count_entry("sleeps", &Counters::sleeps, CounterKind::total, "grains put to sleep"),
    count_entry("wakes", &Counters::wakes, CounterKind::total, "sleepers woken"),
    count_entry("sleeper_hits", &Counters::sleeper_hits, CounterKind::total,
                "collisions with a sleeper that did not wake it"),
    count_entry("sleep_landings", &Counters::landings, CounterKind::total,
                "sleeps of grains that met a sleeper at v_n <= sleep_speed"),
    value_entry("max_overlap", &Counters::max_overlap, CounterKind::total,
                "largest overlap seen at a collision"),
    value_entry("sieve_feed_momentum", &Counters::feed_momentum, CounterKind::measured,
                "y-momentum the sieve's drop gave re-entering grains"),
    value_entry("waiting_time", &Counters::waiting_time, CounterKind::internal,
                "waits of the grains that have entered (grain x time)"),
    value_entry("waiting_mass_time", &Counters::waiting_mass_time, CounterKind::internal,
                "the same weighted by mass (M x time)"),
};
// Every field of Counters is 8 bytes: a field without its entry above fails here.
static_assert(sizeof(Counters) == sizeof(kCounters) / sizeof(kCounters[0]) * 8,
              "each counter needs its entry in kCounters");

}  // namespace chute
