"""The state of a chute run, by rules written before the state-map runs (docs/model.md, "States
of the chute"): column or stream, and the readings that place a run on the map.

    /usr/bin/python3 -m figures.states RUN.h5 [RUN.h5 ...] [--out states.json]
        [--tex states.tex --names NAME ...]

--tex writes \\info@state_<NAME>_<reading> for each run (NAME: letters only, one per run).

Rules, on the packing fraction phi(y) and the mean fall speed v_y(y) of the slab profiles, in a
chute of height H (lengths in a, scaled by H / 400 where marked):
  column      the slabs from FLOOR_SKIP up with phi >= PHI_COLUMN x phi_rcp, up to the first slab
              below it (phi_rcp: random close packing of the geometry, RCP); its top is the top of
              the last such slab; a column stands when its top reaches COLUMN_MIN (x H / 400);
              otherwise the run is a stream
  plug v_y    mean v_y over the middle of the column (PLUG_SPAN of its height); a stream: NaN
  stream      the slabs from the column top (the floor for a stream) + STREAM_GAP to
              H - LID_GAP: its mean phi and v_y
  entry band  the slabs of the sieve's entry band (the scene's entry_depth below the lid): the
              highest phi it reaches and its mean
  sieve       effective reflected fraction hits / (hits + transmitted) and blocked fraction
              blocked / (hits + transmitted) over the measured time; the waiting line's mean
              and largest length
  steady      the profiles' time blocks split into halves: the state is steady when both halves
              give the same state, column tops within STEADY_TOP, and plug speeds within
              STEADY_VY (relative); None when the run keeps no time blocks
"""
import argparse
import json
import math
import sys

import numpy as np

from figures import runs

# Random close packing of each geometry: disks; spheres in 3D; spheres in a plane between walls
# 2a apart (the disks' value times the 2/3 a sphere fills of its slab).
RCP = {"disks": 0.84, "spheres3d": 0.64, "spheres2d": 0.84 * 2.0 / 3.0}
PHI_COLUMN = 0.7  # x RCP: above every stream seen, below every glass
FLOOR_SKIP = 4.0  # a: the two layers the floor orders (a centre sits at least r above it)
COLUMN_MIN = 50.0  # a, x H / 400: two fluid layers of the letter (25a) above the floor
PLUG_SPAN = (0.2, 0.8)  # of the column's height
STREAM_GAP, LID_GAP = 25.0, 10.0  # a
STEADY_TOP = 20.0  # a
STEADY_VY = 0.1  # relative


def geometry(sc):
    """disks, spheres2d (spheres between walls at most 2.5a apart) or spheres3d, of a Scene."""
    if sc.D == 2:
        return "disks"
    return "spheres2d" if sc.box[2] <= 2.5 else "spheres3d"


def profile_state(y, phi, vy, height, dy, rcp):
    """The state and the profile readings of the module doc from slab arrays (centres y)."""
    y, phi, vy = (np.asarray(a, float) for a in (y, phi, vy))
    above = np.flatnonzero(y >= FLOOR_SKIP)
    k0 = int(above[0]) if above.size else y.size
    dense = np.flatnonzero(~(phi[k0:] >= PHI_COLUMN * rcp))  # an empty slab (NaN) ends it too
    k = k0 + (int(dense[0]) if dense.size else y.size - k0)  # slabs k0..k-1: the column
    top = float(y[k - 1] + dy / 2) if k > k0 else 0.0
    column = top >= COLUMN_MIN * height / 400.0
    out = dict(state="column" if column else "stream", column_top=top if column else 0.0)
    if column:
        lo, hi = (f * top for f in PLUG_SPAN)
        mid = (y >= lo) & (y <= hi)
        out["plug_vy"] = float(np.nanmean(vy[mid])) if mid.any() else math.nan
    else:
        out["plug_vy"] = math.nan
    s = (y >= out["column_top"] + STREAM_GAP) & (y <= height - LID_GAP)
    out["stream_phi"] = float(np.nanmean(phi[s])) if s.any() else math.nan
    out["stream_vy"] = float(np.nanmean(vy[s])) if s.any() else math.nan
    return out


def halves(blocks):
    """(phi, v_y) of the first and the second half of a run's time blocks: phi weighted by the
    blocks' samples, v_y by the slabs' mass."""
    nb = blocks["phi"].shape[0]
    out = []
    for sel in (slice(0, nb // 2), slice(nb // 2, nb)):
        w = blocks["n_samples"][sel].astype(float)[:, None] * np.ones_like(blocks["phi"][sel])
        m = blocks["mass"][sel]
        with np.errstate(invalid="ignore", divide="ignore"):
            phi = np.nansum(blocks["phi"][sel] * w, axis=0) / np.sum(w, axis=0)
            vy = np.nansum(np.nan_to_num(blocks["vy"][sel]) * m, axis=0) / np.sum(m, axis=0)
        out.append((phi, vy))
    return out


def steady(first, second):
    """The steadiness rule of the module doc on the readings of two halves."""
    if first["state"] != second["state"]:
        return False
    if abs(first["column_top"] - second["column_top"]) > STEADY_TOP:
        return False
    a, b = first["plug_vy"], second["plug_vy"]
    if math.isfinite(a) and math.isfinite(b):
        return bool(abs(a - b) <= STEADY_VY * max(abs(a), abs(b)))
    return True


def read(path):
    """Every reading of the module doc for one run or reduced file."""
    sc = runs.scene(path)
    pr = runs.datasets(path, "observers/profiles", ("y", "phi", "velocity"))
    y, phi, vy = pr["y"], pr["phi"], pr["velocity"][:, 1]
    dy = float(y[1] - y[0])
    height, rcp = sc.box[1], RCP[geometry(sc)]
    out = dict(
        path=path,
        geometry=geometry(sc),
        width=sc.box[0],
        height=height,
        **profile_state(y, phi, vy, height, dy, rcp),
    )
    if sc.sieve:
        depth = float(sc.table["walls"]["bottom"].get("entry_depth", 0.0))
        band = y >= height - depth
        out.update(
            p=sc.p,
            reentry=sc.reentry,
            entry_phi_max=float(np.nanmax(phi[band])) if band.any() else math.nan,
            entry_phi_mean=float(np.nanmean(phi[band])) if band.any() else math.nan,
        )
        bottom, run = runs.attributes(path, "faces/bottom"), runs.attributes(path)
        hits, n = int(bottom["hits"]), int(bottom["hits"]) + int(bottom["sieve_transmitted"])
        out["reflected"] = hits / n if n else math.nan
        out["blocked"] = int(bottom.get("sieve_blocked", 0)) / n if n else math.nan
        out["line_mean"] = float(run.get("sieve_waiting_mean", 0.0))
        out["line_max"] = int(run.get("sieve_waiting_max", 0))
    blocks = runs.profile_blocks(path)
    if blocks is None or blocks["phi"].shape[0] < 2:
        out["steady"] = None
    else:
        (p1, v1), (p2, v2) = halves(blocks)
        first = profile_state(blocks["y"], p1, v1, height, blocks["dy"], rcp)
        second = profile_state(blocks["y"], p2, v2, height, blocks["dy"], rcp)
        out.update(steady=steady(first, second), halves=[first, second])
    return out


# The readings --tex writes, each with its format.
TEX = {
    "state": "{}",
    "column_top": "{:.0f}",
    "plug_vy": "{:.2f}",
    "stream_phi": "{:.2f}",
    "stream_vy": "{:.1f}",
    "entry_phi_max": "{:.2f}",
    "entry_phi_mean": "{:.2f}",
    "reflected": "{:.2f}",
    "blocked": "{:.2f}",
    "line_mean": "{:,.0f}",
    "line_max": "{:,d}",
}


def tex(rows, names):
    """The article's macros of module doc."""
    out = ["% generated by figures/states.py: do not edit\n"]
    for name, r in zip(names, rows):
        for key, fmt in TEX.items():
            v = r.get(key)
            text = (
                "--"
                if v is None or (isinstance(v, float) and not math.isfinite(v))
                else fmt.format(v).replace(",", "{,}")
            )
            out.append(f"\\expandafter\\def\\csname info@state_{name}_{key}\\endcsname{{{text}}}\n")
    return "".join(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="+", help="run or reduced files")
    ap.add_argument("--out", help="write the readings here (JSON)")
    ap.add_argument("--tex", help="write the article's macros here")
    ap.add_argument("--names", nargs="+", help="the runs' names in the macros (with --tex)")
    a = ap.parse_args()
    if a.tex and (
        not a.names or len(a.names) != len(a.runs) or not all(n.isalpha() for n in a.names)
    ):
        ap.error("--tex needs --names: one name of letters only per run")
    rows = [read(p) for p in a.runs]
    keys = (
        "state",
        "column_top",
        "plug_vy",
        "stream_phi",
        "reflected",
        "blocked",
        "line_mean",
        "line_max",
        "steady",
    )
    for r in rows:
        print(
            r["path"],
            " ".join(
                f"{k}={r.get(k)}" if not isinstance(r.get(k), float) else f"{k}={r[k]:.3g}"
                for k in keys
            ),
        )
    if a.out:
        with open(a.out, "w") as f:
            json.dump(rows, f, indent=1)
    if a.tex:
        with open(a.tex, "w") as f:
            f.write(tex(rows, a.names))


if __name__ == "__main__":
    sys.exit(main())
