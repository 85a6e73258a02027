#!/usr/bin/env bash
# The SLURM profile run for real, on the one-node cluster of envs/slurm-local/start.sh (which
# must be running; .ci/run's stage slurm-local starts and stops it around this script):
#   1. the smoke workflow through the scheduler, /usr/bin/snakemake --profile
#      envs/slurm-local/profile figures --config scale=smoke: its simulation runs are sbatch jobs
#      with the cost-model time limits, everything else runs locally, and the run files equal
#      those of a local run of the same scale (--cores 2, the same configuration and binary) bit
#      for bit but the wall-clock attributes;
#   2. one run given a time limit shorter than it needs (envs/slurm-local/timelimit.yaml: 1 minute
#      per attempt): SLURM signals it 10-40 s before the limit (the profile's --signal=TERM@10),
#      chute writes a checkpoint at its next clock rebase and exits with status 4, the retry
#      (2 minutes) resumes it (--resume);
#   3. the same run without the profile's --signal (--set-resources run:slurm_extra=...): SLURM
#      cancels it at the limit itself (SIGTERM, SIGKILL KillWait = 30 s later), chute checkpoints
#      within that and exits 4, the retry resumes it;
#   and both finished runs equal the uninterrupted run of the same scene bit for bit.
# Prints the job history (jobcomp file, slurmctld.log, the SLURM and chute logs of each attempt)
# and every comparison; exits 1 on any mismatch. Replaces results/smoke/; its own files go to
# results/slurm-local/. Took 5.5 minutes on two cores shared with other simulations, 10 when it
# also builds the binary (-DCHUTE_NATIVE=OFF) and draws the committed figures (docs/workflow.md).
#
# The runs of 2 and 3 are made about CHUTE_SLURM_CHECK_SECONDS (default 90) of wall clock long
# from a short probe of the machine's speed: long enough that the first attempt cannot finish
# before its signal, short enough for the retries. A shared machine's speed changes within
# minutes, so the check allows 4 retries (the profile: 2).
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
cd "$repo"
# shellcheck source=envs/slurm-local/common.sh
source "$here/common.sh"
export SLURM_CONF=$SLURM_LOCAL_CONF
export USER=${USER:-$(id -un)}  # Snakemake's SLURM executor reads it

SMK=/usr/bin/snakemake
PY=/usr/bin/python3
work=results/slurm-local
TL=smoke/slurm_timelimit
NOWARN=smoke/slurm_timelimit_nowarn
RUN=disks_poly15_s1
target=${CHUTE_SLURM_CHECK_SECONDS:-90}
configs=(config/slurm.yaml envs/slurm-local/config.yaml envs/slurm-local/timelimit.yaml
  "$work/duration.yaml")

t_start=$(date +%s)
step() { echo; echo "-- [$(($(date +%s) - t_start)) s] $*"; }
fail() {
  echo "check.sh: $*" >&2
  exit 1
}

state=$(sinfo -h -N -n "$SLURM_LOCAL_HOST" -o %T 2>/dev/null | head -n1) || true
[[ $state == idle || $state == mixed ]] ||
  fail "the local cluster is not up (node '${state:-absent}'): bash envs/slurm-local/start.sh"
[[ -z $(squeue -h -o %i) ]] || fail "jobs already in the local cluster's queue: $(squeue)"

rm -rf "$work"
mkdir -p "$work/attempts"
echo "{}" >"$work/duration.yaml"

step "binary (rule binary, local, the profile's configuration: -DCHUTE_NATIVE=OFF)"
$SMK --cores 2 build/bin/chute --configfile "${configs[@]}" >"$work/binary.log" 2>&1 ||
  { tail -n 30 "$work/binary.log"; fail "the binary did not build"; }
build/bin/chute --version

step "the smoke workflow locally: $SMK --cores 2 figures --config scale=smoke --configfile ${configs[*]}"
rm -rf results/smoke
$SMK --cores 2 figures --config scale=smoke --configfile "${configs[@]}" >"$work/local.log" 2>&1 ||
  { tail -n 30 "$work/local.log"; fail "the local smoke workflow failed ($work/local.log)"; }
cp -a results/smoke/runs "$work/local-runs"
echo "$(ls "$work/local-runs"/*.h5 | wc -l) run files kept in $work/local-runs"
rm -rf results/smoke

step "the time-limit runs' length, from a probe of this machine's speed"
$SMK --cores 1 "results/$TL/scenes/$RUN.toml" --config scale=smoke --configfile "${configs[@]}" \
  >"$work/probe-scene.log" 2>&1 || { cat "$work/probe-scene.log"; fail "no scene for the probe"; }
p0=$(date +%s%N)
build/bin/chute run "results/$TL/scenes/$RUN.toml" --set run.duration=20 -o "$work/probe.h5" --quiet
probe_ms=$((($(date +%s%N) - p0) / 1000000))
# 24 time units (warm-up 4 + 20) took probe_ms: the measured duration that takes `target` s
duration=$(awk -v ms="$probe_ms" -v t="$target" \
  'BEGIN { d = int(t * 1000 * 24 / ms - 4); print (d < 50 ? 50 : (d > 5000 ? 5000 : d)) }')
echo "probe: 24 time units in $probe_ms ms; the runs: duration2d = $duration (about $target s here)"
cat >"$work/duration.yaml" <<EOF
# written by envs/slurm-local/check.sh from its probe: about $target s of wall clock here
variants:
  slurm_timelimit: {settings: {duration2d: $duration.0}}
  slurm_timelimit_nowarn: {settings: {duration2d: $duration.0}}
EOF
rm -rf results/smoke
$SMK --cores 1 "results/$TL/scenes/$RUN.toml" "results/$NOWARN/scenes/$RUN.toml" \
  --config scale=smoke --configfile "${configs[@]}" >"$work/scenes.log" 2>&1 ||
  { cat "$work/scenes.log"; fail "no scenes for the time-limit runs"; }
cmp "results/$TL/scenes/$RUN.toml" "results/$NOWARN/scenes/$RUN.toml" ||
  fail "the two time-limit runs have different scenes"

step "the uninterrupted run of that scene, locally (in the background; no --resume)"
ref_log=$work/reference.log
ref_t0=$(date +%s)
build/bin/chute run "results/$TL/scenes/$RUN.toml" -o "$work/reference.h5" \
  >"$ref_log" 2>&1 &
ref_pid=$!

# Each attempt overwrites the run's log: keep every version that says it was stopped.
watch_logs() {
  declare -A seen=()
  local f v h
  while true; do
    for v in slurm_timelimit slurm_timelimit_nowarn; do
      f=results/smoke/$v/logs/run_$RUN.log
      [[ -f $f ]] && grep -q 'stopped by a signal' "$f" 2>/dev/null || continue
      h=$(md5sum <"$f" | cut -c1-16)
      [[ -n ${seen[$h]:-} ]] && continue
      seen[$h]=1
      cp "$f" "$work/attempts/$v.$(date +%s%N).log"
    done
    sleep 0.5
  done
}
watch_logs &
watch_pid=$!
main_pid= nowarn_pid=
trap 'kill $watch_pid $ref_pid $main_pid $nowarn_pid 2>/dev/null || true' EXIT

step "through SLURM: $SMK --profile envs/slurm-local/profile --retries 4 figures results/$TL/runs/$RUN.h5 --config scale=smoke --configfile ${configs[*]}"
echo "   and at once, without the warning signal: $SMK results/$NOWARN/runs/$RUN.h5 --profile ... --nolock ... --set-resources run:slurm_extra=--comment=no-warning-signal"
s0=$(date +%s)
$SMK --profile envs/slurm-local/profile --retries 4 figures "results/$TL/runs/$RUN.h5" \
  --config scale=smoke --configfile "${configs[@]}" >"$work/slurm.log" 2>&1 &
main_pid=$!
sleep 2
$SMK "results/$NOWARN/runs/$RUN.h5" --profile envs/slurm-local/profile --retries 4 --nolock \
  --config scale=smoke --configfile "${configs[@]}" \
  --set-resources run:slurm_extra=--comment=no-warning-signal >"$work/slurm-nowarn.log" 2>&1 &
nowarn_pid=$!
rc_main=0 rc_nowarn=0
wait $main_pid || rc_main=$?
wait $nowarn_pid || rc_nowarn=$?
echo "snakemake: exit status $rc_main ($work/slurm.log), $rc_nowarn ($work/slurm-nowarn.log), $(($(date +%s) - s0)) s"
wait $ref_pid || fail "the uninterrupted run failed: $(tail -n 3 "$ref_log")"
echo "uninterrupted run: $(tail -n1 "$ref_log") (done by $(($(date +%s) - ref_t0)) s after its start)"
kill $watch_pid 2>/dev/null || true
trap - EXIT

problems=()
((rc_main == 0)) || problems+=("the SLURM smoke workflow failed (exit status $rc_main, $work/slurm.log)")
((rc_nowarn == 0)) || problems+=("the run without the warning failed (exit status $rc_nowarn)")

step "the job history (jobcomp file, slurmctld.log, the jobs' SLURM logs; no sacct without slurmdbd)"
PYTHONPATH="$repo" $PY envs/slurm-local/history.py --state "$SLURM_LOCAL_DIR" --configfile "${configs[@]}" \
  --log "$work/slurm.log" --log "$work/slurm-nowarn.log" --warned "$TL" --timed-out "$NOWARN" ||
  problems+=("the job history does not show what it should (above)")

step "chute's log of each attempt of the time-limit runs, and the last attempt's wall clock"
for v in slurm_timelimit slurm_timelimit_nowarn; do
  n=0 t_stop=
  for f in "$work/attempts/$v".*.log; do
    [[ -e $f ]] || continue
    n=$((n + 1))
    echo "$v, stopped attempt $n: $(grep 'stopped by a signal' "$f")"
    t_stop=$(sed -n 's/.*checkpoint at t = \([0-9.]*\).*/\1/p' "$f" | tail -n1)
  done
  ((n > 0)) || problems+=("$v: no attempt's log says it was stopped by a signal")
  f=results/smoke/$v/logs/run_$RUN.log
  first=$(grep -m1 '^t = ' "$f" 2>/dev/null || true)
  bench=$(awk 'NR == 2 { print $1 }' "results/smoke/$v/benchmarks/run_$RUN.tsv" 2>/dev/null || true)
  echo "$v, last attempt: ${bench:-?} s of wall clock (its benchmark file); first progress line" \
    "'${first:-none: it ran under 5 s}'; $(tail -n1 "$f")"
  t_first=$(sed -n 's/^t = \([0-9.]*\) .*/\1/p' <<<"$first")
  if [[ -n $first && -n $t_stop ]] &&
    awk -v a="$t_first" -v b="$t_stop" 'BEGIN { exit !(a < b) }'; then
    problems+=("$v: the last attempt's first progress line (t = $t_first) is before the checkpoint ($t_stop): not resumed?")
  fi
done
echo "(chute prints 'stopped by a signal: checkpoint at t = ...' only as it exits with status 4;"
echo " the last attempt resumed there, --resume: its progress starts beyond that t, and its 'done'"
echo " line counts the measured seconds of every attempt, more than its own wall clock)"

step "the run files: through SLURM against the local run (results/smoke/runs/ vs $work/local-runs/)"
$PY envs/slurm-local/compare.py results/smoke/runs "$work/local-runs" ||
  problems+=("the smoke runs through SLURM differ from the local ones")
n_local=$(ls "$work/local-runs"/*.h5 | wc -l)
n_slurm=$(ls results/smoke/runs/*.h5 2>/dev/null | wc -l)
((n_local == n_slurm && n_local > 0)) ||
  problems+=("$n_slurm run files through SLURM, $n_local locally")
for f in "$work/local-runs"/*.xmf; do  # the snapshots' XDMF sidecars
  [[ -e $f ]] || continue
  if cmp -s "$f" "results/smoke/runs/$(basename "$f")"; then
    echo "$(basename "$f"): equal"
  else
    problems+=("$(basename "$f") differs")
  fi
done

step "the time-limit runs against the uninterrupted run ($work/reference.h5)"
for t in "$TL" "$NOWARN"; do
  echo -n "$t: "
  $PY envs/slurm-local/compare.py "results/$t/runs/$RUN.h5" "$work/reference.h5" ||
    problems+=("$t: the resumed run differs from the uninterrupted one")
done

echo
for p in "${problems[@]}"; do echo "check.sh: $p" >&2; done
if ((${#problems[@]} > 0)); then
  echo "check.sh: FAILED after $(($(date +%s) - t_start)) s" >&2
  exit 1
fi
echo "check.sh: all checks passed in $(($(date +%s) - t_start)) s"
