#!/usr/bin/env bash
# The test command of README.md (`bash envs/test.sh`, from the repository root; CI: .ci/run).
# Stages: setup, configure, build, C++ tests, the fast C++ tests again under AddressSanitizer and
# UndefinedBehaviorSanitizer (build-asan/), the smoke workflow, Python tests; each timed.
# Stops at the first failing stage and exits with its status.
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")/.."

summary=()

now_ns() { date +%s%N; }

print_summary() {
  echo
  echo "== stage times"
  local line
  for line in "${summary[@]}"; do echo "  $line"; done
}

# stage NAME COMMAND...: runs the command, records its time and result.
stage() {
  local name=$1 t0 t1 ms rc=0
  shift
  echo
  echo "== $name: $*"
  t0=$(now_ns)
  "$@" || rc=$?
  t1=$(now_ns)
  ms=$(((t1 - t0) / 1000000))
  local took
  took=$(printf '%d.%d s' $((ms / 1000)) $((ms % 1000 / 100)))
  if ((rc == 0)); then
    summary+=("$(printf '%-10s %10s  ok' "$name" "$took")")
  else
    summary+=("$(printf '%-10s %10s  FAILED (exit status %d)' "$name" "$took" "$rc")")
    print_summary
    exit "$rc"
  fi
}

skip() {
  echo
  echo "== $1: skipped ($2)"
  summary+=("$(printf '%-10s %10s  skipped (%s)' "$1" "-" "$2")")
}

total0=$(now_ns)

stage setup bash envs/setup.sh
stage format bash -c 'clang-format --dry-run -Werror $(git ls-files "*.cpp" "*.hpp")'
stage black black --check --line-length 100 figures rules tests sim/bench envs/slurm-local
stage lint flake8 figures rules tests sim/bench envs/slurm-local
stage smk-lint /usr/bin/snakemake --lint --nolock
stage configure cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
stage build cmake --build build -j2
stage ctest ctest --test-dir build --output-on-failure -j2
stage asan-conf cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCHUTE_SANITIZE=ON
stage asan-build cmake --build build-asan -j2 --target chute chute_tests
# The long physics runs (gas statistics, long chutes, the dropped grain) and the wall-clock grace
# of a stop signal are left to the plain build.
stage asan-test env ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  build-asan/bin/chute_tests --gtest_brief=1 '--gtest_filter=-Gas*:ObserverGas*:Chute.Long*:Sieve.*PaperSize*:Rest.DroppedGrain*:*SignalWithNoRebaseInSight*'

# The smoke-scale workflow end to end (runs, figures, paper/main.pdf); then the DAG must be
# complete (a dry run finds nothing to do) and pytest checks its outputs with the rest.
stage workflow /usr/bin/snakemake --cores 2 paper --config scale=smoke
stage dag-done bash -c '/usr/bin/snakemake -n paper figures --config scale=smoke 2>&1 |
  tee /dev/stderr | grep -q "Nothing to be done"'
stage pytest /usr/bin/python3 -m pytest -q tests

total_ms=$((($(now_ns) - total0) / 1000000))
summary+=("$(printf '%-10s %10s' total "$(printf '%d.%d s' $((total_ms / 1000)) $((total_ms % 1000 / 100)))")")
print_summary
echo "envs/test.sh: all stages passed"
