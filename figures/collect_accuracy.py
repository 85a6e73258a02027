"""Collects the accuracy study (rules/accuracy.py) into one JSON file, the study's committed record:

    /usr/bin/python3 -m figures.collect_accuracy --runs results/accuracy/reduced \\
        --out paper/data/accuracy.json

For every grid run: its point, seed, grains, simulated and wall-clock time, events, collisions and
headline values, measured exactly as figures/measure.py measures the long runs:
  alpha   KS-chosen power law of N(tau) in the collision-time region nearest the glass middle
  phi     mean packing fraction over the glass
  wall    share of the weight carried by the side walls
  slope   d ln(delta v) / d ln v_y over the sweep's three p (one value per length and seed)
The references (paper/data/) are measured the same way, and each grid run over the reference's
glass (found in the reference's profile, scaled to the run's height), so that every run measures
the same quantity: a short run's own profile is too noisy to find the glass in. Also kept: the
glass-region N(tau) of the exact and TC runs (summed over seeds) for the TC distortion panel,
and the collision rate per grain in each collision-time region (the cost model's events per
grain per time unit by region), and the events per grain per time unit of every committed long
run (paper/data/).
"""
import argparse
import glob
import json
import math
import os
import tempfile

import numpy as np

from rules import accuracy as design
from figures import checks_collisions as cc
from figures import checks_profiles as cp
from figures import runs
from figures.measure import clean

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


DISKS = "disks_poly15"


def linked(scratch, files, names):
    """A new directory under `scratch` holding `files` under `names` (symlinks), for the loaders
    of runs.py."""
    d = tempfile.mkdtemp(dir=scratch)
    for f, n in zip(files, names):
        os.symlink(os.path.abspath(f), os.path.join(d, n))
    return d


def headline(d, run=DISKS, glass=None):
    """{alpha, alpha_err, phi, wall, region, glass_y} of the disks run(s) `run` in directory d.
    `glass` = (y0, y1) fixes the glass (the reference's, scaled to the run's height) so that every
    run measures the same quantity; None finds it in the run's own profile."""
    prof = cp.profile(d, run)
    y = cp.glass_y(prof) if glass is None else list(glass)
    ys, phi = prof["y"][0], prof["phi"][0]
    inside = (ys >= y[0]) & (ys <= y[1])
    out = dict(
        alpha=math.nan,
        alpha_err=math.nan,
        phi=float(np.mean(phi[inside])),
        wall=cp.wall_weight(d, run).value,
        region=None,
        glass_y=y,
    )
    region = cc.middle_region(d, run, y)  # the glass rule (cc.glass_region) on a given glass
    fit = cc.tau_power_law(d, run, region)
    out.update(region=region)
    if fit:
        out.update(alpha=fit["alpha"], alpha_err=fit["alpha_err"])
    return out


def slope(d, glass=None):
    """Slope of log delta v against log v_y over the sweep runs in d; `glass` = {p: (y0, y1)}
    fixes each run's glass (the reference's)."""
    pts = [cp.glass_velocities(d, run, glass[p] if glass else None) for p, run in runs.sweep(d)]
    pts = [q for q in pts if q is not None]
    return cp.log_slope([q[0] for q in pts], [q[1] for q in pts])[0] if len(pts) >= 3 else math.nan


def sweep_glass(d):
    """{p: glass (y0, y1)} of the sweep runs in d."""
    return {p: cp.glass_y(cp.profile(d, run)) for p, run in runs.sweep(d)}


def attrs(path):
    a = runs.attributes(path)
    return dict(
        wall_seconds=float(a["wall_seconds"]),
        events=int(a["events"]),
        collisions=int(a["collisions"]),
        sim_time=float(a["sim_time"]),
        duration=float(a["duration"]),
        grains=grains_of(path),
    )


def grains_of(path):
    """Grain count of a run: its scene's [grains] count (or [[grain]] tables), or its state
    file's."""
    sc = runs.scene(path)
    if sc.grains:
        return sc.grains
    return int(runs.dataset(sc.table["state"]["file"], "state/radius")[0].shape[0])


def region_rates(path):
    """{region: [y centre, collisions per grain per time unit, phi]}: the region's counted
    intervals over the grains it holds (phi times its area over the mean grain area) and the
    measured time."""
    ra, D = runs.attributes(path), runs.scene(path).D
    T = float(ra["duration"])
    prof = runs.datasets(path, "observers/profiles", ("y", "phi"))
    y_slab, phi = prof["y"], prof["phi"]
    r2_mean = float(ra["radius_mean"]) ** 2 * (1.0 + float(ra["radius_std_over_mean"]) ** 2)
    out = {}
    for name, g in runs.subgroups(path, runs.CT).items():
        x, y = g["x"], g["y"]
        area = (x[1] - x[0]) * (y[1] - y[0])
        phi_here = float(np.interp(np.mean(y), y_slab, phi))
        grains = phi_here * area / (math.pi * r2_mean) if D == 2 else math.nan
        c = runs.datasets(path, f"{runs.CT}/{name}", ("tau_log_counts", "tau_log_overflow"))
        n = float(c["tau_log_counts"].sum() + c["tau_log_overflow"].sum())
        out[name] = [float(np.mean(y)), n / (grains * T) if grains > 0 else math.nan, phi_here]
    return out


def tau_glass(d, run, region):
    e = runs.edges(d, run, "tau_log_edges")
    c = runs.counts(d, run, region, "tau_log_counts")
    return e, c


def collect(runs_dir, scratch):
    """The study's record from the reduced grid runs in runs_dir; links go under `scratch`."""
    names = [f"{DISKS}_s{k + 1}.h5" for k in range(len(design.REFERENCES["disks"]))]
    ref_d = linked(scratch, design.REFERENCES["disks"], names)
    ref = headline(ref_d)
    ref_sweep_d = linked(
        scratch, design.REFERENCES["sweep"], [f"sweep8_p{p:g}_s1.h5" for p in design.SWEEP_P]
    )
    glass = sweep_glass(ref_sweep_d)
    ref_sweep = slope(ref_sweep_d, glass)
    reference = dict(
        files=design.REFERENCES,
        alpha=ref["alpha"],
        alpha_err=ref["alpha_err"],
        phi=ref["phi"],
        wall=ref["wall"],
        slope=ref_sweep,
        region=ref["region"],
        glass_y=ref["glass_y"],
        duration=[attrs(f)["duration"] for f in design.REFERENCES["disks"]],
    )

    records = []
    for name, pt in design.POINTS.items():
        for s in design.seeds_of(pt["warm"]):
            path = os.path.join(runs_dir, f"{name}_s{s}.h5")
            rec = dict(
                name=name,
                seed=s,
                warm=pt["warm"],
                T=pt["T"],
                shortcut=pt["shortcut"],
                warmup=pt["warmup"],
                width=design.WARM[pt["warm"]]["width"],
                height=design.WARM[pt["warm"]]["height"],
                **attrs(path),
            )
            if name.startswith("disks"):
                d = linked(scratch, [path], [f"{DISKS}_s1.h5"])
                f = rec["height"] / 400.0
                rec.update(headline(d, glass=(ref["glass_y"][0] * f, ref["glass_y"][1] * f)))
                rec["region_rates"] = region_rates(path)
            records.append(rec)

    sweeps = []
    for T in design.LENGTHS_SWEEP:
        for s in design.SEEDS:
            files = [
                os.path.join(runs_dir, f"sweep8_p{p:g}_T{T:g}_s{s}.h5") for p in design.SWEEP_P
            ]
            d = linked(scratch, files, [f"sweep8_p{p:g}_s1.h5" for p in design.SWEEP_P])
            sweeps.append(
                dict(
                    T=T,
                    seed=s,
                    slope=slope(d, glass),
                    wall_seconds=sum(attrs(f)["wall_seconds"] for f in files),
                )
            )

    # N(tau) in the reference's glass region: the exact T = 50 runs and each TC run, all seeds.
    exact = f"disks32x400_T{design.SHORTCUT_T:g}"
    tau = {}
    for label, point in [("exact", exact)] + [
        (c, f"{exact}_{c}") for c in design.SHORTCUTS if c.startswith("tc")
    ]:
        files = [os.path.join(runs_dir, f"{point}_s{s}.h5") for s in design.SEEDS]
        d = linked(scratch, files, [f"{DISKS}_s{s}.h5" for s in design.SEEDS])
        e, c = tau_glass(d, DISKS, ref["region"])
        tau[label] = c.tolist()
        tau["edges"] = e.tolist()

    # events per grain per time unit of every committed long run: counts, not clock times, so
    # they hold although those runs shared the cores
    long_nu = []
    for path in sorted(glob.glob(os.path.join(ROOT, "paper", "data", "*_s*.h5"))):
        sc, ra = runs.scene(path), runs.attributes(path)
        long_nu.append(
            dict(
                name=os.path.basename(path)[:-3],
                D=sc.D,
                box=list(sc.box),
                p=sc.p if sc.sieve else 0.0,
                grains=sc.grains,
                polydispersity=sc.polydispersity,
                nu=float(ra["measured_events"]) / (sc.grains * float(ra["duration"])),
            )
        )
    warm = [
        dict(name=w, seed=s, **attrs(design.warm_file(w, s)))
        for w in design.WARM
        for s in design.seeds_of(w)
    ]
    out = dict(
        reference=reference,
        runs=records,
        sweep=sweeps,
        tau_glass=tau,
        warm=warm,
        long_nu=long_nu,
        design=dict(
            seeds=design.SEEDS,
            lengths_disks=design.LENGTHS_DISKS,
            lengths_sweep=design.LENGTHS_SWEEP,
            shortcut_T=design.SHORTCUT_T,
            shortcut_warmup=design.SHORTCUT_WARMUP,
            sweep_p=design.SWEEP_P,
            shortcuts={k: dict(restitution=v[0], every=v[1]) for k, v in design.SHORTCUTS.items()},
            sampling=design.SAMPLING,
            sweep_sampling=design.SWEEP_SAMPLING,
        ),
    )
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    with tempfile.TemporaryDirectory(prefix="chute_acc_") as scratch:
        out = collect(a.runs, scratch)
    tmp = a.out + ".tmp"
    with open(tmp, "w") as f:
        json.dump(clean(out), f, indent=1, sort_keys=True)
    os.replace(tmp, a.out)


if __name__ == "__main__":
    main()
