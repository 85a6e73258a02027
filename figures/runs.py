"""Reads the run files (and reduced run files) of a directory: seeds summed or averaged, the
stored scene, numbers.json, arguments.

Files are DIR/<run>_s<seed>.h5 (figures/reduce.py). Histograms are summed over seeds and time
blocks; profiles are averaged over seeds, err = std / sqrt(n_seeds) (NaN with one seed). A run's
name only selects its files: its parameters come from the resolved scene each file stores
(scene(), figures/analysis/scene.py).
"""
import argparse
import glob
import json
import os
import re
import warnings

import h5py
import numpy as np

from figures.analysis.scene import Scene

CT = "observers/collision_times"


def arguments(description):
    """--runs DIR, --numbers FILE.json, --out PREFIX."""
    ap = argparse.ArgumentParser(description=description)
    ap.add_argument("--runs", required=True, help="directory of reduced <run>_s<seed>.h5 files")
    ap.add_argument("--numbers", required=True, help="numbers.json written by measure.py")
    ap.add_argument("--out", required=True, help="output prefix: writes PREFIX.pdf, PREFIX.png")
    return ap.parse_args()


def numbers(path):
    """numbers.json as a dict ({} for an empty file); missing keys mean "not measured"."""
    with open(path) as f:
        text = f.read().strip()
    return json.loads(text) if text else {}


def fit(nums, name, *keys):
    """fits[name] if it holds every one of `keys` as a finite number, else None (fits absent or
    not measured at small scales: measure.py writes null for a NaN)."""
    f = nums.get("fits", {}).get(name)
    return f if isinstance(f, dict) and all(finite(f.get(k)) for k in keys) else None


def finite(v):
    """v is a finite number, or a non-empty list of them."""
    if isinstance(v, list):
        return bool(v) and all(finite(x) for x in v)
    return isinstance(v, (int, float)) and bool(np.isfinite(v))


def seed_files(runs_dir, run):
    """The files of `run`, sorted by seed."""
    pat = re.compile(re.escape(run) + r"_s(\d+)\.h5$")
    found = [
        (int(m.group(1)), p)
        for p in glob.glob(os.path.join(runs_dir, f"{run}_s*.h5"))
        if (m := pat.search(os.path.basename(p)))
    ]
    return [p for _, p in sorted(found)]


def sweep(runs_dir):
    """[(p, run)] of the Fig. 3 sweep present in runs_dir (the runs named sweep<W>_p<p>), sorted
    by p, the sieve's p of each run's stored scene."""
    names = {
        m.group(1)
        for p in glob.glob(os.path.join(runs_dir, "sweep*_p*_s*.h5"))
        if (m := re.match(r"(sweep\d+_p[0-9.e-]+)_s\d+\.h5$", os.path.basename(p)))
    }
    return sorted((scene(seed_files(runs_dir, n)[0]).p, n) for n in names)


def layout_format(f):
    """The layout version of an open run or reduced file (docs/output.md, "Layout versions"): its
    root attribute `format`; files written before it existed tell theirs by what they hold: 3
    with the sieve's waiting line (/run sieve_waiting_max), 2 with /run
    overlapping_collisions, else 1."""
    if "format" in f.attrs:
        return int(f.attrs["format"])
    run = f["run"].attrs if "run" in f else {}
    return 3 if "sieve_waiting_max" in run else 2 if "overlapping_collisions" in run else 1


def scene_text(f):
    """The resolved scene (TOML) an open run, reduced or checkpoint file stores: the root
    attribute `scene` (layout 1: /run@scene)."""
    text = f.attrs.get("scene", f["run"].attrs.get("scene", "") if "run" in f else "")
    return text.decode() if isinstance(text, bytes) else text


def scene(path):
    """The stored scene of one file (figures/analysis/scene.py: D, box, grains, p, mu, ...)."""
    with h5py.File(path, "r") as f:
        return Scene.from_toml(scene_text(f))


def info(runs_dir, run):
    """Scene, dimension, box size, layout version and number of seeds of a run; None when it
    has no file."""
    files = seed_files(runs_dir, run)
    if not files:
        return None
    sc = scene(files[0])
    with h5py.File(files[0], "r") as f:
        fmt = layout_format(f)
    return dict(scene=sc, D=sc.D, box=list(sc.box), format=fmt, seeds=len(files), files=files)


def attributes(path, group="run"):
    """{name: value} of the attributes of one group of a file (/run: the run's counters and
    times, docs/output.md; faces/bottom: the sieve's tallies); {} when absent."""
    with h5py.File(path, "r") as f:
        return dict(f[group].attrs) if group in f else {}


def datasets(path, group, names=None):
    """{name: array} of the datasets of one group of a file (those in `names`, when given);
    None when the group is absent."""
    with h5py.File(path, "r") as f:
        g = f.get(group)
        if g is None:
            return None
        return {
            k: v[()]
            for k, v in g.items()
            if isinstance(v, h5py.Dataset) and (names is None or k in names)
        }


def has(path, name):
    """The file holds the group or dataset `name`."""
    with h5py.File(path, "r") as f:
        return name in f


def dataset(path, name):
    """(array, {attribute: value}) of one dataset of a file; None when absent."""
    with h5py.File(path, "r") as f:
        ds = f.get(name)
        return None if ds is None else (ds[()], dict(ds.attrs))


def subgroups(path, group):
    """{name: attributes} of the subgroups of one group (the collision-time regions and their
    x, y); {} when absent."""
    with h5py.File(path, "r") as f:
        g = f.get(group)
        return (
            {}
            if g is None
            else {k: dict(v.attrs) for k, v in g.items() if isinstance(v, h5py.Group)}
        )


def mean_err(stack):
    """Mean over axis 0 and its standard error std / sqrt(n) (NaN with fewer than two values)."""
    stack = np.asarray(stack, float)
    n = np.sum(np.isfinite(stack), axis=0)
    with warnings.catch_warnings(), np.errstate(invalid="ignore", divide="ignore"):
        warnings.simplefilter("ignore", RuntimeWarning)
        mean = np.nanmean(stack, axis=0)
        err = np.where(n >= 2, np.nanstd(stack, axis=0, ddof=1) / np.sqrt(n), np.nan)
    return mean, err


def observer(runs_dir, run, name):
    """{dataset: (mean over seeds, standard error)} of the datasets of /observers/<name> (not
    its subgroups, such as the profiles' blocks); None if absent."""
    per = []
    for p in seed_files(runs_dir, run):
        with h5py.File(p, "r") as f:
            if f"observers/{name}" in f:
                per.append(
                    {
                        k: v[()]
                        for k, v in f[f"observers/{name}"].items()
                        if isinstance(v, h5py.Dataset)
                    }
                )
    return {k: mean_err([d[k] for d in per]) for k in per[0]} if per else None


def profile_blocks(path):
    """The slab profiles of one run or reduced file in time blocks (docs/output.md,
    /observers/profiles/blocks): {t, phi, vy, mass, samples, n_samples} (rows the blocks, columns
    the slabs), y (slab centres), block, dy, t0, T; None when the run has no blocks."""
    with h5py.File(path, "r") as f:
        g = f.get("observers/profiles")
        if g is None or "blocks" not in g:
            return None
        out = {k: v[()] for k, v in g["blocks"].items()}
        out["y"] = g["y"][()]
        out.update({k: float(g.attrs[k]) for k in ("block", "dy", "t0", "T")})
    return out


def edges(runs_dir, run, name):
    """Shared bin edges /observers/collision_times/<name> (tau_log_edges, impulse_edges, ...)."""
    files = seed_files(runs_dir, run)
    if not files:
        return None
    with h5py.File(files[0], "r") as f:
        return f[f"{CT}/{name}"][()] if f"{CT}/{name}" in f else None


def counts(runs_dir, run, region, name):
    """A region's histogram summed over seeds and time blocks (None if no file holds it).

    Block axis: 0 of B x n tables, 1 of the cut-off tables C x B x n; tau_impulse_counts is
    already summed over blocks by reduce.py (attribute summed_over_blocks).
    """
    total = None
    for p in seed_files(runs_dir, run):
        found = dataset(p, f"{CT}/{region}/{name}")
        if found is None:
            continue
        a = found[0].astype(float)
        if not found[1].get("summed_over_blocks", 0):
            a = a.sum(axis=1 if name.startswith(("cutoff", "wall_cutoff")) else 0)
        total = a if total is None else total + a
    return total


def density(n, e):
    """Counts per unit bin width: N(x) = n / dx (NaN where the bin is empty, for log plots)."""
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(n > 0, n / np.diff(e), np.nan)


def power_law_amplitude(n, alpha, lo, hi):
    """A in N(x) = A x^-alpha with n counts on [lo, hi]: A = n (alpha-1) / (lo^(1-a) - hi^(1-a))."""
    if abs(alpha - 1) < 1e-12:
        return n / np.log(hi / lo)
    return n * (alpha - 1) / (lo ** (1 - alpha) - hi ** (1 - alpha))


def region(nums, kind, run, default):
    """numbers[kind][run] (kind = glass_region or fluid_region), else `default`."""
    return nums.get(kind, {}).get(run, default)


def weight_on_walls(runs_dir, run, seed=None):
    """Share of the weight carried by the side walls, side / (side + bottom) of the y momenta
    the faces took, summed over seeds (or of the seed-th file only); NaN when no face took any."""
    files = seed_files(runs_dir, run)
    side = bottom = 0.0
    for p in files if seed is None else files[seed : seed + 1]:
        with h5py.File(p, "r") as f:
            for k in f.get("faces", {}):
                fy = f[f"faces/{k}/momentum"][1]
                side += fy if k.startswith(("x_", "z_")) else 0.0
                bottom += fy if k == "bottom" else 0.0
    return side / (side + bottom) if side + bottom != 0 else np.nan


def snapshot(runs_dir, run):
    """/snapshot {position, velocity, radius} of the first seed; None if absent."""
    files = seed_files(runs_dir, run)
    if not files:
        return None
    with h5py.File(files[0], "r") as f:
        return {k: v[()] for k, v in f["snapshot"].items()} if "snapshot" in f else None
