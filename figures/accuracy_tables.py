"""The accuracy study's numbers for the paper: macros \\acc{...} (accuracy.tex) and the shortcut
table (accuracy_table.tex), from the committed record:

    /usr/bin/python3 -m figures.accuracy_tables --study paper/data/accuracy.json \\
        --out paper/generated
"""
import argparse
import json
import math
import os

import numpy as np

from figures import plan as planner
from figures.analysis import cost
from figures.tables import define, tex_escape

HERE = os.path.dirname(os.path.abspath(__file__))


FMT = {"alpha": ".3f", "phi": ".5f", "wall": ".4f", "slope": ".3f"}
# The planner's worked example: the paper's 2D disks scene and these targets.
EXAMPLE_SCENE = os.path.join(HERE, "..", "sim", "scenes", "paper", "disks_poly15.toml")
EXAMPLE_TARGETS = {"alpha": 0.05, "phi": 1e-3}


def sci(x, digits=2):
    """x as TeX: 3.1 x 10^{-4} style below 1e-2, plain above."""
    if not math.isfinite(x):
        return r"\infty" if x > 0 else "--"
    x = float(f"{x:.{digits - 1}e}")  # rounded first, so 9.7e-5 to one digit is 1 x 10^-4
    if x != 0 and (abs(x) < 1e-2 or abs(x) >= 1e4):
        e = int(math.floor(math.log10(abs(x))))
        return f"{x / 10 ** e:.{digits - 1}f}\\times 10^{{{e}}}"
    return f"{x:.0f}" if abs(x) >= 10**digits else f"{x:.{digits}g}"


def macros(study):
    records = cost.fitted_runs(study)
    cm, em = cost.CostModel(study, records), cost.ErrorModel(study, records)
    em_all = cost.ErrorModel(study, study["runs"])
    ref = study["reference"]
    m = {}
    for key in cost.RESULTS:
        m[f"ref@{key}"] = f"{ref[key]:{FMT[key]}}"
        f = em.fits[key]
        m[f"A@{key}"] = f"${sci(f['A'])}$"
        m[f"B@{key}"] = f"${sci(f['B'])}$"
        m[f"worst@{key}"] = f"{f['worst']:.1f}"
        m[f"worstall@{key}"] = f"{em_all.fits[key]['worst']:.1f}"  # the planner's fit
    m["ref@alpha_err"] = f"{ref['alpha_err']:.3f}"
    # rms error, mean and seed spread of every result at every run length (all runs)
    for key in cost.RESULTS:
        for T, (rms, sd, _, _) in cost.errors(study, key, study["runs"]).items():
            rows = (
                [r[key] for r in study["sweep"] if r["T"] == T]
                if key == "slope"
                else [r[key] for r in study["runs"] if r["name"] == f"{cost.MAIN}_T{T:g}"]
            )
            m[f"rms@{key}@{T:g}"] = f"${sci(rms)}$"
            m[f"sd@{key}@{T:g}"] = f"${sci(sd)}$"
            rows = [x for x in rows if x is not None]  # a run too short to fit has no value
            m[f"mean@{key}@{T:g}"] = f"{np.mean(rows):{FMT[key]}}"
    for c, e in cost.shortcuts(study, records).items():
        m[f"sh@{c}@speedup"] = f"{e['speedup']:.2f}"
        for key in ("alpha", "phi", "wall"):
            m[f"sh@{c}@{key}"] = f"${sci(e[key][0])} \\pm {sci(e[key][1], 1)}$"
    m["ref@duration"] = f"{min(ref['duration']):g}"
    for D in (2, 3):
        e = cm.per_event[D]
        m[f"t0@{D}"] = f"{e['t0']:.2f}"
        m[f"w0@{D}"] = f"{e['w0'] * 1e6:.3f}"
        m[f"w1@{D}"] = f"{e['w1'] * 1e6:.3f}"
        m[f"maxratio@{D}"] = f"{e['max_ratio']:.2f}"
        m[f"fitruns@{D}"] = str(e["runs"])
    w = cm.per_event[2]
    m["perevent@2400"] = f"{(w['w0'] + w['w1'] * math.log(2400)) * 1e6:.2f}"
    nu = cm.nu2
    for w, v in zip(nu["widths"], nu["nu"]):
        m[f"nu@{w:g}"] = f"{v:.0f}"
    m["nu@b"] = f"{nu['b']:.2f}"
    regions, ratio = planner.region_costs(study)
    for k, v in regions.items():
        m[f"region@{k.replace(' ', '')}"] = f"{v['collisions']:.3g}"
    m["events_per_collision"] = f"{ratio:.2f}"
    # held-out checks
    for point in cost.HELD_OUT:
        rs = [r for r in study["runs"] if r["name"] == point]
        r = rs[0]
        pred = cm.wall(r["grains"], r["sim_time"], r["width"], r["height"])
        meas = float(np.mean([x["wall_seconds"] for x in rs]))
        m[f"held@{point}@wall"] = f"{pred:.1f}~s against {meas:.1f}~s"
        m[f"held@{point}@ratio"] = f"{pred / meas:.2f}"
    T = max(study["design"]["lengths_disks"])
    for key in ("alpha", "phi", "wall"):
        meas = cost.errors(study, key, study["runs"])[T][0]
        m[f"held@T@{key}"] = f"${sci(em.rms(key, T))}$ against ${sci(meas)}$"
        m[f"held@T@{key}@ratio"] = f"{em.rms(key, T) / meas:.2f}"
    # cost of the study
    grid = sum(r["wall_seconds"] for r in study["runs"])
    warm = sum(w["wall_seconds"] for w in study["warm"])
    m["grid_minutes"] = f"{grid / 60:.0f}"
    m["warm_minutes"] = f"{warm / 60:.0f}"
    m["grid_runs"] = str(len(study["runs"]))
    m["seeds"] = str(len(study["design"]["seeds"]))
    # the worked example
    scene = planner.scene_summary(EXAMPLE_SCENE)
    p = planner.plan(study, scene, EXAMPLE_TARGETS)
    for key, t in p["targets"].items():
        m[f"ex@{key}@target"] = f"${sci(t['target'])}$"
        m[f"ex@{key}@length"] = f"${sci(t['length'])}$"
        m[f"ex@{key}@hours"] = f"{t['wall_seconds'] / 3600:.2g}"
        own = t["error_at_own_duration"]  # None where the error model does not hold
        m[f"ex@{key}@own"] = "none (not modelled)" if own is None else f"${sci(own)}$"
    m["ex@own_hours"] = f"{p['wall_seconds_own'] / 3600:.1f}"
    return m


def shortcut_table(study):
    sh = cost.shortcuts(study, cost.fitted_runs(study))
    lines = [
        r"\begin{tabular}{lcccc}",
        r"shortcut & speed-up & $\Delta\alpha$ & $\Delta\phi$ & $\Delta$(wall share) \\",
        r"\hline",
    ]
    for c, e in sh.items():
        cells = [f"{e['speedup']:.2f}"]
        for key in ("alpha", "phi", "wall"):
            b, err, _ = e[key]
            cells.append(f"${sci(b)} \\pm {sci(err, 1)}$")
        lines.append(f"\\code{{{tex_escape(c)}}} & " + " & ".join(cells) + r" \\")
    lines.append(r"\end{tabular}")
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--study", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    with open(a.study) as f:
        study = json.load(f)
    os.makedirs(a.out, exist_ok=True)
    body = "% generated by figures/accuracy_tables.py: do not edit\n" + "".join(
        define(f"acc@{k}", v) for k, v in sorted(macros(study).items())
    )
    for name, text in (("accuracy.tex", body), ("accuracy_table.tex", shortcut_table(study))):
        tmp = os.path.join(a.out, name + ".tmp")
        with open(tmp, "w") as f:
            f.write(text)
        os.replace(tmp, os.path.join(a.out, name))


if __name__ == "__main__":
    main()
