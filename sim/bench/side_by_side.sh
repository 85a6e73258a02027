#!/usr/bin/env bash
# Side-by-side benchmark (a) against the peer code EDMD "Single" (F. Smallenburg, github.com/
# FSmallenburg/EDMD; neighbour lists, one event per particle, a binary tree plus linear lists as
# calendar): collisions per wall-second of both on the same elastic monodisperse periodic cube.
#
#   bash sim/bench/side_by_side.sh PEER_CHECKOUT [PHIS [N [REPEATS [SECONDS [ORDER]]]]]
#   defaults: PHIS = 0.3,0.5,0.58, N = 32000, REPEATS = 3, SECONDS = 10 (measured wall seconds),
#   ORDER = alternate
#
# PEER_CHECKOUT is a copy of the peer's repository (its Single/ folder is read, never written).
# Everything of the peer's is built and run in a scratch folder (mktemp, removed at exit); our
# chute_bench and chute are built in build-bench/. Per phi the runs alternate ours, peer, ours,
# peer, ... (REPEATS each, one thread each), so that a change of the machine's load hits both; the
# table gives median [min-max] of both rates and of the paired ratio ours_k / peer_k.
# ORDER = together runs each pair at once instead, one code on each of cores 0 and 1 (taskset;
# the cores swapped from repeat to repeat): the peer starts when chute_bench says on stderr that
# its state is prepared, so both equilibrate EQ seconds and measure SECONDS over the same wall
# time. Where the machine's speed changes within tens of seconds (a shared host), alternating
# runs see different machines; runs at once see the same one, at the price of sharing the
# last-level cache and the memory bus with each other.
#
# How the conditions are matched:
#   - Same grains: N monodisperse elastic spheres, periodic cube of edge L = cbrt(N (4/3) pi / phi)
#     radii (the peer's unit of length is the diameter: L / 2, radius 0.5, mass 1).
#   - Same start positions: `chute run` prepares the cube with the code, settings and seed with
#     which chute_bench cube prepares its own (random sequential addition at phi = 0.25,
#     Lubachevsky-Stillinger growth at rate 0.02, seed 1; scene from side_by_side.py scene, no
#     warm-up, no duration; the two states are not compared bit for bit), and its /state is given
#     to the peer as its init file (.sph). The peer draws its own velocities (Gaussian,
#     kT = m = 1, zero total momentum, its seed 1); ours are drawn from our seed. Rates per
#     wall-second do not depend on the temperature (a hard-sphere trajectory at another speed is
#     the same one, faster).
#   - Same measurement: each code runs EQ = 2 wall seconds after its start state is built (the
#     equilibration chute_bench cube does), then counts collisions for SECONDS wall seconds.
#     Counted are collisions only (ours: Counters::collisions; the peer: colcounter, which
#     skips its invalidated collision events), not neighbour-list updates or other events.
#   - Same compiler flags: gcc/g++ 12, -O3 -march=native -fno-math-errno (our CMakeLists.txt's
#     Release flags; the peer's own Makefile uses -Ofast -funroll-loops -march=native instead).
# What is the peer's own: its neighbour lists (centres within 1.5 diameters, rebuilt after a
# move of 0.25 diameter), its cell grid, its calendar's block length (1/N) and horizon (1 time
# unit), MAXNEIGH 24; ours: the neighbour cube of half-width run.shell = 0.4 a = 0.2 diameter.
#
# Changes to the peer's scratch copy (its source is otherwise compiled as published):
#   1. sed: `const int usethermostat = 1` -> 0. Its thermostat is on by default and redraws the
#      velocities of N/100 particles every 0.01 time units; the benchmark is microcanonical.
#   2. A driver (peer_driver.c, written below) includes mdSingle.c with its main() renamed
#      (#define main edmd_main), sets its globals (init file, writeinterval = 1e12: one screen
#      line at t = 0 and no other output, as chute_bench writes nothing while measuring), calls
#      its init() and step(), and times the wall clock around them (CLOCK_MONOTONIC, read every
#      4096 steps). It prints "peer: collisions C events E wall S simtime T".
set -euo pipefail
peer=$(cd "${1:?usage: side_by_side.sh PEER_CHECKOUT [PHIS [N [REPEATS [SECONDS]]]]}" && pwd)
cd "$(dirname "$0")/../.."
phis=${2:-0.3,0.5,0.58}
n=${3:-32000}
repeats=${4:-3}
seconds=${5:-10}
order=${6:-alternate}
case $order in alternate | together) ;; *) echo "side_by_side.sh: ORDER is alternate or together, not $order" >&2; exit 2 ;; esac
eq=2  # wall seconds of equilibration, as in chute_bench cube (measure(e, 2.0))
py=/usr/bin/python3
helper=sim/bench/side_by_side.py
scratch=$(mktemp -d /tmp/side_by_side.XXXXXX)
trap 'rm -rf "$scratch"' EXIT
mkdir "$scratch/peer" "$scratch/runs"

# 1. The peer: copy its Single/ sources, patch (change 1), write the driver (change 2), build.
cp "$peer"/Single/mdSingle.c "$peer"/Single/mdSingle.h "$peer"/Single/mt19937ar.c "$scratch/peer/"
sed -i 's/^const int usethermostat = 1;/const int usethermostat = 0;/' "$scratch/peer/mdSingle.c"
grep -q '^const int usethermostat = 0;' "$scratch/peer/mdSingle.c" ||
  { echo "side_by_side.sh: the peer's thermostat switch was not found" >&2; exit 1; }
cat > "$scratch/peer/peer_driver.c" <<'EOF'
/* Benchmark driver around the peer's mdSingle.c: peer_driver INIT.sph EQ_SECONDS SECONDS. */
#include <time.h>
#define main edmd_main
#include "mdSingle.c"
#undef main
static double wall(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}
/* Run whole blocks of 4096 events for `seconds` of wall time; returns the events done. */
static long long run_for(double seconds) {
  const double t0 = wall();
  long long events = 0;
  while (wall() - t0 < seconds) {
    for (int k = 0; k < 4096; k++) step();
    events += 4096;
  }
  return events;
}
int main(int argc, char** argv) {
  if (argc != 4) { fprintf(stderr, "usage: peer_driver INIT.sph EQ_SECONDS SECONDS\n"); return 2; }
  snprintf(inputfilename, sizeof inputfilename, "%s", argv[1]);
  initialconfig = 0;     /* read the init file */
  writeinterval = 1e12;  /* output once at t = 0, then never */
  init();
  run_for(atof(argv[2]));                        /* equilibration */
  const unsigned int c0 = colcounter;
  const double s0 = simtime, t0 = wall();
  const long long events = run_for(atof(argv[3]));  /* measurement */
  const double t1 = wall();
  printf("peer: collisions %u events %lld wall %.6f simtime %.6f\n", colcounter - c0, events,
         t1 - t0, simtime - s0);
  return 0;
}
EOF
gcc -O3 -march=native -fno-math-errno -o "$scratch/peer/peer_driver" \
  "$scratch/peer/peer_driver.c" -lm

# 2. Ours: chute_bench (the cube benchmark) and chute (the start states for the peer).
cmake -S . -B build-bench -DCMAKE_BUILD_TYPE=Release > "$scratch/cmake.log"
cmake --build build-bench --target chute_bench chute -j2 >> "$scratch/cmake.log"

echo "# side-by-side (a): N = $n, repeats $repeats, $eq s equilibration, $seconds s measured, $order"
peer_commit=$(git -C "$peer" rev-parse --short=12 HEAD 2>/dev/null || echo "not a git checkout")
echo "# commit: $(git rev-parse --short=12 HEAD), peer: $peer ($peer_commit)"
for phi in ${phis//,/ }; do
  # 3. The start state: prepared by chute, converted to the peer's .sph.
  $py $helper scene "$phi" "$n" > "$scratch/cube_$phi.toml"
  build-bench/bin/chute run "$scratch/cube_$phi.toml" -o "$scratch/cube_$phi.h5" --quiet
  $py $helper sph "$scratch/cube_$phi.h5" "$scratch/peer/init_$phi.sph"
  # 4. Alternate: ours, peer, ours, peer, ...; or each pair at once on the two cores.
  for k in $(seq 1 "$repeats"); do
    ours=$scratch/runs/ours_${phi}_$k.txt peer_out=$scratch/runs/peer_${phi}_$k.txt
    if [ "$order" = alternate ]; then
      build-bench/bin/chute_bench cube "$phi" "$n" "$seconds" > "$ours"
      (cd "$scratch/peer" && ./peer_driver "init_$phi.sph" "$eq" "$seconds") > "$peer_out"
    else
      c_ours=$((k % 2)) c_peer=$(((k + 1) % 2))
      taskset -c $c_ours build-bench/bin/chute_bench cube "$phi" "$n" "$seconds" > "$ours" \
        2> "$scratch/ours.err" &
      pid=$!
      until grep -q '^# prepared' "$scratch/ours.err"; do
        kill -0 $pid 2> /dev/null || { cat "$scratch/ours.err" >&2; exit 1; }
        sleep 0.05
      done
      (cd "$scratch/peer" && taskset -c $c_peer ./peer_driver "init_$phi.sph" "$eq" "$seconds") \
        > "$peer_out"
      wait $pid
    fi
    echo "phi $phi run $k: ours $(tail -1 "$scratch/runs/ours_${phi}_$k.txt" | xargs)"
    echo "phi $phi run $k: $(grep '^peer:' "$scratch/runs/peer_${phi}_$k.txt")"
  done
done
# 5. The table: median [min-max] over the repeats.
$py $helper table "$scratch/runs"
