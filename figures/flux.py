"""The headline readings of every run of a directory against its plug speed and flux: each run
(one file, one seed) read alone, with the rules of measure.py and the published checks.

    /usr/bin/python3 -m figures.flux --runs paper/data paper/data/flux2d/* \
        --out results/committed/numbers/flux.json

Per run: geometry, sieve p, the sieve's outcome (figures/rules_summary.py: reflected fraction,
flux, plug v_y over h = 50-200), the flux per unit cross-section (grains per time unit per a^(D-1)),
and alpha over published.TAU_WINDOW in the glass region, phi of the glass, free fall, both wall
shares, the fluid layer and dv in the glass (Fig. 3's dv of all components), NaN where the run has
no glass or too few counts. figures/figS4_flux.py draws them.
"""
import argparse
import math
import os
import re
import tempfile

from figures import checks_collisions as cc
from figures import checks_profiles as cp
from figures import measure
from figures import rules_summary
from figures import runs
from figures.published import TAU_WINDOW


NAME = re.compile(r"^(?P<run>.+)_s(?P<seed>\d+)\.h5$")
READ = ("disks_poly15", "spheres2d_poly15", "spheres3d_poly15", "sweep16_p")


def geometry(size):
    """disks, spheres2d (a gap below 2.5a) or spheres3d, from the box size."""
    if len(size) == 2:
        return "disks"
    return "spheres2d" if size[2] < 2.5 else "spheres3d"


def one(path):
    """The readings of one run file (module doc)."""
    run = NAME.match(os.path.basename(path)).group("run")
    scene, has_ct = runs.scene(path), runs.has(path, cc.CT)
    size = scene.box
    out = dict(
        file=os.path.basename(path),
        run=run,
        p=scene.p,
        reentry=scene.reentry,
        geometry=geometry(size),
        width=size[0],
        **rules_summary.one(path)
    )
    out["flux_density"] = out["flux"] / (size[0] * (size[2] if len(size) == 3 else 1.0))
    with tempfile.TemporaryDirectory() as d:
        os.symlink(os.path.abspath(path), os.path.join(d, os.path.basename(path)))
        prof = cp.profile(d, run)
        y = cp.glass_y(prof)
        glass = math.isfinite(y[0])
        region = cc.glass_region(d, run, prof)[1] if has_ct else None
        gv = cp.glass_velocities(d, run) if glass else None
        out.update(
            glass_y=y,
            phi_glass=cp.phi_glass(prof)[0] if glass else math.nan,
            freefall=cp.free_fall(prof)[0],
            fluid_layer=cp.fluid_layer(prof)[0] if glass else math.nan,
            dv=gv[1] if gv else math.nan,
            region=region,
        )
        if out["geometry"] == "spheres3d":
            out["wall_weight"] = cp.wall_weight(d, run).value
            out["wall_weight_local"] = cp.wall_weight_local(d, run)[0]
        w = cc.tau_window(d, run, region, TAU_WINDOW) if region else None
        out["alpha_window"] = w["alpha"] if w else math.nan
        out["alpha_window_err"] = w["alpha_err"] if w else math.nan
    return out


def runs_of(folder):
    """The run files of a folder that the figure reads, sorted."""
    return sorted(
        os.path.join(folder, f) for f in os.listdir(folder) if NAME.match(f) and f.startswith(READ)
    )


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument(
        "--runs", required=True, nargs="+", help="directories of reduced <run>_s<seed>.h5 files"
    )
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    out = dict(
        runs_dir=a.runs, window=list(TAU_WINDOW), runs=[one(p) for d in a.runs for p in runs_of(d)]
    )
    measure.write_json(a.out, out)


if __name__ == "__main__":
    main()


def inside(rows, key, lo, hi):
    """The plug speeds |v_y| over which a reading lies in [lo, hi] along one series of runs
    (sorted by |v_y|; linear in log |v_y| between neighbours): [(v_from, v_to)], an end None
    where the series ends inside."""
    pts = sorted(
        (math.log(abs(r["plug_vy"])), r[key])
        for r in rows
        if isinstance(r.get(key), (int, float)) and math.isfinite(r[key])
    )
    if len(pts) == 1:
        return [(None, None)] if lo <= pts[0][1] <= hi else []
    pieces = []  # the part of each segment inside the band, in log |v_y|
    for (u0, x0), (u1, x1) in zip(pts, pts[1:]):
        if x1 == x0:
            if lo <= x0 <= hi:
                pieces.append((u0, u1))
            continue
        s0, s1 = sorted(((lo - x0) / (x1 - x0), (hi - x0) / (x1 - x0)))
        s0, s1 = max(s0, 0.0), min(s1, 1.0)
        if s0 <= s1:
            pieces.append((u0 + s0 * (u1 - u0), u0 + s1 * (u1 - u0)))
    spans = []
    for a, b in pieces:
        if spans and abs(a - spans[-1][1]) < 1e-12:
            spans[-1] = (spans[-1][0], b)
        else:
            spans.append((a, b))
    first, last = pts[0][0], pts[-1][0]
    return [
        (
            None if abs(a - first) < 1e-12 else math.exp(a),
            None if abs(b - last) < 1e-12 else math.exp(b),
        )
        for a, b in spans
    ]
