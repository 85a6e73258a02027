#!/usr/bin/env bash
# The hard cases of README.md ("Hard cases"), each with its wall-clock cost on this machine:
#   bash sim/bench/hard_cases.sh [BINARY]       (default build/bin/chute; from the repository root)
# Prints one line per case: exit status, wall seconds, simulated time reached, events, sleeps.
# The long-scale p = 0.995 sweep chute needs its scene from the workflow
# (/usr/bin/snakemake --cores 1 results/long/scenes/sweep16_p0.995_s1.toml); it is skipped without.
set -uo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
BIN=${1:-build/bin/chute}
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT

# case NAME SCENE [--set ...]: run it, then read the output's /run attributes.
case_() {
  local name=$1 scene=$2
  shift 2
  local t0 t1 rc=0
  t0=$(date +%s.%N)
  "$BIN" run "$scene" -o "$OUT/$name.h5" --quiet "$@" >"$OUT/$name.log" 2>&1 || rc=$?
  t1=$(date +%s.%N)
  /usr/bin/python3 - "$name" "$rc" "$t0" "$t1" "$OUT/$name.h5" "$OUT/$name.log" <<'PY'
import os, sys
import h5py
name, rc, t0, t1, path, log = sys.argv[1:]
wall = float(t1) - float(t0)
if os.path.exists(path):
    a = h5py.File(path, "r")["/run"].attrs
    print(f"{name:28s} exit {rc}  {wall:7.1f} s  t = {a['warmup'] + a['duration']:g}  "
          f"{a['events']:.3g} events  {a['sleeps']} sleeps  {a['wakes']} wakes")
else:
    last = open(log).read().strip().splitlines()[-1][:110]
    print(f"{name:28s} exit {rc}  {wall:7.1f} s  {last}")
PY
}

closed="--set walls.bottom.p=1.0 --set run.warmup=0"
case_ closed_disks_300 sim/scenes/paper/disks_poly15.toml $closed --set run.duration=300
case_ closed_spheres16_100 sim/scenes/paper/sweep16.toml $closed --set run.duration=100
case_ closed_disks_rule_off sim/scenes/paper/disks_poly15.toml $closed --set run.duration=300 \
  --set gravity.sleep_speed=0
case_ collapse_2d sim/scenes/tests/collapse_2d.toml
case_ collapse_3d sim/scenes/tests/collapse_3d.toml
long=results/long/scenes/sweep16_p0.995_s1.toml
if [[ -f $long ]]; then case_ sweep16_p0.995_long "$long"; fi
