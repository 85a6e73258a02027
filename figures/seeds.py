"""The headline readings seed by seed: each measured on one seed's files alone, then their mean,
a Student-t interval over the seeds and a verdict that says "not settled" when a bound of the
tolerance lies inside the interval (docs/model.md, "Error bars over seeds"):

    /usr/bin/python3 -m figures.seeds --runs paper/data --out results/committed/numbers/seeds.json

Interval: mean +- t(0.975, n - 1) se over the n seeds that measured the reading, with
se = max(sd / sqrt(n), sqrt(mean(err_i^2) / n)): the spread between seeds, or the within-run
errors err_i where those are larger. Seeds are independent realizations (own seed, own start).
"""
import argparse
import math
import os
import tempfile

import numpy as np
from scipy import stats

from figures import checks_profiles as cp
from figures import measure
from figures import runs
from figures.published import CHECKS


LEVEL = 0.95
SWEEP = "sweep16"  # the Fig. 3 sweep: its runs sweep16_p<p> of one seed read together
# The headline checks and the run each is read on.
HEADLINE = {
    "alpha_window_disks": "disks_poly15",
    "alpha_window_spheres2d": "spheres2d_poly15",
    "alpha_window_spheres3d": "spheres3d_poly15",
    "phi_glass_poly15": "spheres3d_poly15",
    "freefall_accel": "spheres3d_poly15",
    "wall_weight": "spheres3d_poly15",
    "wall_weight_local": "spheres3d_poly15",
    "pressure_jamming": "spheres3d_poly15",
    "fluid_layer": "spheres3d_poly15",
    "slope_dv_vy": SWEEP,
}
PHI_C_SHIFT = 0.005  # the pressure ratio is also read at phi_c -+ this


def run_names(runs_dir):
    """The headline runs and the sweep runs present in runs_dir."""
    return [r for r in set(HEADLINE.values()) if r != SWEEP] + [r for _, r in runs.sweep(runs_dir)]


def seed_files(runs_dir, seed):
    """{run: path} of one seed: the headline runs and the sweep runs present."""
    files = {r: os.path.join(runs_dir, f"{r}_s{seed}.h5") for r in run_names(runs_dir)}
    return {r: p for r, p in files.items() if os.path.exists(p)}


def seed_numbers(files):
    """measure.py's numbers of the headline checks on one seed's files ({run: path})."""
    with tempfile.TemporaryDirectory() as d:
        for run, path in files.items():
            os.symlink(os.path.abspath(path), os.path.join(d, os.path.basename(path)))
        n = measure.Numbers("seeds")
        if "spheres3d_poly15" in files:
            measure.fig1(d, n)
            measure.fig2(d, n)
            prof = cp.profile(d, "spheres3d_poly15")
            # the layer is counted in slabs: its resolution dy / sqrt(12) stands for its error
            fl = n.out["checks"].get("fluid_layer")
            if fl and fl["value"] is not None:
                fl["err"] = prof["dy"] / math.sqrt(12.0)
            n.out["pressure_shifted"] = [
                cp.pressure_jamming(prof, cp.PHI_C + s)[0] for s in (-PHI_C_SHIFT, PHI_C_SHIFT)
            ]
        if any(r.startswith(SWEEP + "_p") for r in files):
            measure.fig3(d, n)
        for g in measure.GEOMETRIES:
            if f"{g}_poly15" in files and measure.glass_region(d, n, f"{g}_poly15"):
                measure.window_fit(d, n, f"{g}_poly15", f"alpha_window_{g}")
        return n.out


def interval(values, errs):
    """The t-interval of module doc over finite values; errs may hold None or NaN."""
    v = np.array([x for x in values if x is not None and math.isfinite(x)])
    e = np.array(
        [x for x, y in zip(errs, values) if y is not None and math.isfinite(y)], dtype=float
    )
    n = v.size
    out = dict(n=int(n), values=v.tolist())
    if n < 2:
        return out
    se_seeds = float(np.std(v, ddof=1) / math.sqrt(n))
    e = e[np.isfinite(e)]
    se_within = float(math.sqrt(np.mean(e**2) / n)) if e.size == n else math.nan
    se = max(se_seeds, se_within) if math.isfinite(se_within) else se_seeds
    t = float(stats.t.ppf(0.5 + LEVEL / 2, n - 1))
    mean = float(v.mean())
    out.update(
        mean=mean,
        sd=float(np.std(v, ddof=1)),
        se_seeds=se_seeds,
        se_within=se_within,
        se=se,
        se_from="seeds" if se == se_seeds else "within",
        t=t,
        level=LEVEL,
        lo=mean - t * se,
        hi=mean + t * se,
    )
    return out


def verdict(key, iv):
    """reproduced (interval inside the tolerance), not reproduced (outside), not settled (a bound
    inside the interval), not measured (fewer than two seeds)."""
    if "lo" not in iv:
        return "not measured"
    lo, hi = CHECKS[key]["tolerance"]
    if lo <= iv["lo"] and iv["hi"] <= hi:
        return "reproduced"
    if iv["hi"] < lo or iv["lo"] > hi:
        return "not reproduced"
    return "not settled"


def measure_seeds(runs_dir):
    """{check: interval and verdict} over the seeds present for each headline run."""
    seeds = sorted(
        {
            int(p.rsplit("_s", 1)[1][:-3])
            for r in run_names(runs_dir)
            for p in runs.seed_files(runs_dir, r)
        }
    )
    per = {s: seed_numbers(seed_files(runs_dir, s)) for s in seeds}
    out = {}
    for key, run in HEADLINE.items():
        got = [(s, per[s]["checks"].get(key)) for s in seeds]
        got = [(s, c) for s, c in got if c is not None]
        iv = interval([c["value"] for _, c in got], [c["err"] for _, c in got])
        iv.update(seeds=[s for s, c in got if c["value"] is not None], run=run)
        iv["verdict"] = verdict(key, iv)
        out[key] = iv
    shifted = [per[s]["pressure_shifted"] for s in seeds if "pressure_shifted" in per[s]]
    if shifted:
        lo_c, hi_c = zip(*shifted)
        out["pressure_jamming"]["phi_c_shifted"] = [cp.PHI_C - PHI_C_SHIFT, cp.PHI_C + PHI_C_SHIFT]
        out["pressure_jamming"]["ratio_shifted"] = [
            float(np.nanmean(lo_c)),
            float(np.nanmean(hi_c)),
        ]
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", required=True, help="directory of reduced <run>_s<seed>.h5 files")
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    out = dict(runs_dir=a.runs, level=LEVEL, checks=measure_seeds(a.runs))
    measure.write_json(a.out, out)


if __name__ == "__main__":
    main()
