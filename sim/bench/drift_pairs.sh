#!/usr/bin/env bash
# Benchmark (j): cubes at rest against drifting cubes (run.drift) on the warm paper chute.
#   bash sim/bench/drift_pairs.sh [BUILD_DIR [PAIRS]]   (defaults: build, 3)
# Makes the warm state once (43,200 grains: sim/scenes/paper/spheres3d_poly15.toml after 30 time
# units, about 2 min), then runs one more time unit from it with run.drift = true and false,
# alternating, PAIRS times; prints wall seconds, collisions, cube exits and rates of each run.
set -euo pipefail
cd "$(dirname "$0")/../.."
bin=${1:-build}/bin
pairs=${2:-3}
py=/usr/bin/python3
work=$(mktemp -d /tmp/drift_pairs.XXXXXX)
trap 'rm -rf "$work"' EXIT
scene=sim/scenes/paper/spheres3d_poly15.toml
sed -e 's/^warmup = .*/warmup = 30.0/' -e 's/^duration = .*/duration = 0.5/' "$scene" \
  > "$work/warm.toml"
"$bin/chute" run "$work/warm.toml" -o "$work/warm.h5" --quiet
# The same scene from the warm state: [state] in place of [grains], one time unit, no warm-up.
$py - "$scene" "$work" <<'PY'
import re, sys
s = open(sys.argv[1]).read()
s = re.sub(r"\[grains\]\n(?:[^\[\n][^\n]*\n)*", f'[state]\nfile = "{sys.argv[2]}/warm.h5"\n\n', s)
s = re.sub(r"^warmup = .*$", "warmup = 0.0", s, flags=re.M)
s = re.sub(r"^duration = .*$", "duration = 1.0", s, flags=re.M)
open(f"{sys.argv[2]}/from_warm.toml", "w").write(s)
PY
echo "# warm paper chute, 1 time unit from the state after 30, commit $(git rev-parse --short=12 HEAD)"
for k in $(seq 1 "$pairs"); do
  for d in false true; do
    "$bin/chute" run "$work/from_warm.toml" --set run.drift=$d -o "$work/out.h5" --quiet
    $py -c "
import h5py
a = h5py.File('$work/out.h5')['run'].attrs
s = a['measured_seconds']
print('pair $k drift=$d: wall_s %.2f collisions %d cube_exits %d events %d coll/s %.3e events/s %.3e'
      % (s, a['collisions'], a['cube_exits'], a['events'], a['collisions'] / s, a['events'] / s))"
  done
done
