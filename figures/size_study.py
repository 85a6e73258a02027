"""The size study: the published numbers of the 3D chute (spheres3d_poly15) against its width W,
from the committed 16a runs (paper/data/) and the claim variants claim_width08/24/32
(paper/data/claims/), each fitted as q(W) = q_inf + c / W; the rule is in claims_rules.py (SIZE_*).

    /usr/bin/python3 -m figures.size_study --data paper/data \\
        --out results/committed/numbers/size.json
"""
import argparse
import json
import math
import os

import numpy as np

from figures import measure
from figures import runs
from figures.claims_rules import COLUMN_PHI, SIZE_NUMBERS, SIZE_WIDTHS
from figures.published import CHECKS

HERE = os.path.dirname(os.path.abspath(__file__))


RUN = "spheres3d_poly15"


def folder(data, width):
    """The folder holding the runs of one width (16a: the committed runs)."""
    return data if width == 16.0 else os.path.join(data, "claims", f"claim_width{width:02.0f}")


def measure_width(d):
    """{number: (value, err)} of SIZE_NUMBERS on the 3D chute in folder d; {} without runs."""
    if not runs.seed_files(d, RUN):
        return {}
    n = measure.Numbers("long")
    measure.fig1(d, n)
    measure.fig2(d, n)
    measure.glass_fit(d, n, RUN, "alpha_glass_spheres3d")
    measure.window_fit(d, n, RUN, "alpha_window_spheres3d")
    out = {}
    for k in SIZE_NUMBERS:
        c = n.out["checks"].get(k) or {}
        v, e = c.get("value"), c.get("err")
        out[k] = (float(v) if v is not None else math.nan, float(e) if e is not None else math.nan)
    return out


def column_state(d):
    """(has a column, glass phi, mean grains in the sieve's waiting line / N) of the 3D chute in
    folder d: a width whose glass phi is below COLUMN_PHI has no column (claims_rules.py)."""
    from figures import checks_profiles as cp

    prof = cp.profile(d, RUN)
    phi = cp.phi_glass(prof)[0] if prof is not None else math.nan
    line = []
    for path in runs.seed_files(d, RUN):
        snap = runs.datasets(path, "snapshot", ("radius",))
        line.append(
            float(runs.attributes(path).get("sieve_waiting_mean", 0.0)) / len(snap["radius"])
            if snap is not None
            else math.nan
        )
    return bool(phi >= COLUMN_PHI), float(phi), float(np.mean(line))


def length_of(d):
    """(measured time per run, seeds) of the 3D chute in folder d."""
    info = runs.info(d, RUN)
    return info["scene"].duration, info["seeds"]


def fit(widths, values, errs):
    """q(W) = q_inf + c / W by weighted least squares: (q_inf, err, c, err, q(32), err)."""
    w, q, e = map(np.asarray, (widths, values, errs))
    A = np.stack([np.ones_like(w), 1.0 / w], axis=1) / e[:, None]
    cov = np.linalg.inv(A.T @ A)
    p = cov @ A.T @ (q / e)
    at = np.array([1.0, 1.0 / 32.0])
    return dict(
        q_inf=p[0],
        q_inf_err=math.sqrt(cov[0, 0]),
        c=p[1],
        c_err=math.sqrt(cov[1, 1]),
        at32=float(at @ p),
        at32_err=float(math.sqrt(at @ cov @ at)),
    )


def trend(key, q32, f, from_fit=False, values=()):
    """The rule's verdict on one number (claims_rules.py); from_fit: q32 is the fit's value at
    32a (no 32a run with a column); values: every measured value (used when there is no fit)."""
    tol = CHECKS[key]["tolerance"]
    if tol is None:
        return "no tolerance"
    if f is None and values and all(tol[0] <= v <= tol[1] for v in values):
        return "reproduced at every width"
    if not math.isfinite(q32):
        return "not measured"
    if tol[0] <= q32 <= tol[1]:
        return "fit inside at 32a" if from_fit else "reproduced at 32a"
    if f is None or not abs(f["c"]) > 2 * f["c_err"]:
        return "flat"
    # growing W lowers c / W: q moves by -c; toward the tolerance if that reduces the distance
    toward = (q32 < tol[0] and f["c"] < 0) or (q32 > tol[1] and f["c"] > 0)
    return "shrinks" if toward else "grows"


def study(data):
    per = {}
    for w in SIZE_WIDTHS:
        d = folder(data, w)  # the folder is named by the width; the width is the scene's
        m = measure_width(d)
        if m:
            per[runs.info(d, RUN)["box"][0]] = dict(
                numbers=m, length=length_of(d), column=column_state(d)
            )
    out = dict(
        widths={
            f"{w:g}": dict(
                numbers=v["numbers"],
                duration=v["length"][0],
                seeds=v["length"][1],
                column=v["column"][0],
                phi_glass=v["column"][1],
                waiting=v["column"][2],
            )
            for w, v in per.items()
        },
        numbers={},
    )
    fitted = [w for w in per if per[w]["column"][0]]  # widths without a column: not fitted
    for k in SIZE_NUMBERS:
        pts = [(w, *per[w]["numbers"][k]) for w in fitted if math.isfinite(per[w]["numbers"][k][0])]
        known = [e for _, _, e in pts if math.isfinite(e) and e > 0]
        fill = max(known) if known else math.nan  # one-seed widths take the largest seed error
        pts = [(w, v, e if math.isfinite(e) and e > 0 else fill) for w, v, e in pts]
        f = fit(*zip(*pts)) if len(pts) >= 3 and math.isfinite(fill) else None
        q32 = next((v for w, v, _ in pts if w == 32.0), math.nan)
        from_fit = not math.isfinite(q32) and f is not None  # 32a not run or without a column
        if from_fit:
            q32 = f["at32"]
        verdict = trend(k, q32, f, from_fit, [v for _, v, _ in pts])
        out["numbers"][k] = dict(
            points=pts,
            fit=f,
            value_32=q32,
            verdict=verdict,
            no_column=[(w, *per[w]["numbers"][k]) for w in per if w not in fitted],
            published=CHECKS[k]["published"],
            tolerance=CHECKS[k]["tolerance"],
        )
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", default=os.path.join(HERE, "..", "paper", "data"))
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    s = study(a.data)
    for k, v in s["numbers"].items():
        f = v["fit"]
        print(
            f"{k}: "
            + ", ".join(f"{w:g}a {q:.4g}+-{e:.2g}" for w, q, e in v["points"])
            + (
                f"; fit at 32a {f['at32']:.4g}+-{f['at32_err']:.2g}, c {f['c']:.3g}+-"
                f"{f['c_err']:.2g}"
                if f
                else ""
            )
            + f"; {v['verdict']}"
        )
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    tmp = a.out + ".tmp"
    with open(tmp, "w") as fh:
        json.dump(s, fh, indent=1, default=float)
    os.replace(tmp, a.out)


if __name__ == "__main__":
    main()
