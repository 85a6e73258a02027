#!/usr/bin/env bash
# Runs every benchmark of sim/bench/README.md in sequence and prints the figures; about 20 min on
# 2 cores (single-threaded: keep the machine otherwise idle). Usage: bash sim/bench/run.sh [build]
set -euo pipefail
cd "$(dirname "$0")/../.."
bin=${1:-build}/bin/chute_bench
echo "# machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), $(date -u +%F)"
echo "# commit: $(git rev-parse --short=12 HEAD 2>/dev/null || echo unknown)"
"$bin" cube 0.3,0.5,0.58 32000 10
"$bin" chute sim/scenes/paper/spheres3d_poly15.toml 30 30
"$bin" scaling 1000,10000,100000,1000000 5
"$bin" effects sim/scenes/bench 20 3 5
