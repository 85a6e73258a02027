"""The accuracy study's models (fitted on paper/data/accuracy.json, figures/collect_accuracy.py):

Cost.   wall = t0 + events w(N),  w(N) = w0 + w1 ln N  (seconds per event, one pair per dimension)
        events = t_sim N nu(width, height): events per grain per time unit of the 2D disks chute,
        interpolated in log-log between the measured widths at height 400a, times
        (height/400)^b; other chutes take nu from the committed long runs (nu_scene). A first form,
        nu = nu_32 (width/32)^a fitted on 16a and 32a, under-predicted the 64a chute by a factor
        0.74 (nu grows faster with width: the walls carry less of the weight, the glass is under
        more pressure); that size is now fitted, and the model is checked on sizes run after it
        was fixed (HELD_OUT).
Error.  rms(T)^2 = A / T + B^2 for each headline result at the study's size (32a x 400a): A the
        variance of a run of unit length, B the floor (bias against the reference, the
        reference's own error included). Other sizes are not modelled: the results themselves
        change with the size (size_offsets gives the measured offsets and spreads at T = 50).
Every fit takes the runs it is given, so held-out runs can be left out (HELD_OUT).
"""
import math
from collections import defaultdict

import numpy as np
from scipy import optimize

RESULTS = ("alpha", "phi", "wall", "slope")
LABEL = {
    "alpha": r"$\alpha$ in the glass",
    "phi": r"$\phi$ in the glass",
    "wall": "wall share of the weight",
    "slope": r"slope $\delta v$ vs $v_y$",
}
MAIN = "disks32x400"
# Held out of every fit, to check the predictions: two sizes run after the cost model was fixed,
# inside the measured widths and heights, and the longest run length.
HELD_OUT = ("disks48x400_T50", "disks24x300_T50", "disks32x400_T150")


def fitted_runs(study, held_out=HELD_OUT):
    return [r for r in study["runs"] if r["name"] not in held_out]


def by_point(records):
    out = defaultdict(list)
    for r in records:
        out[r["name"]].append(r)
    return dict(out)


def errors(study, key, records):
    """{T: (rms error against the reference, seed std, mean wall seconds, n)} of the exact runs of
    the main size (the sweep's rows for key 'slope')."""
    ref = study["reference"][key]
    if key == "slope":
        rows = defaultdict(list)
        for s in study["sweep"]:
            rows[s["T"]].append(s)
    else:
        rows = defaultdict(list)
        for r in records:
            if r["warm"] == MAIN and r["shortcut"] is None and not r.get("warmup"):
                rows[r["T"]].append(r)
    out = {}
    for T, rs in sorted(rows.items()):
        x = np.array([r[key] for r in rs], dtype=float)
        x = x[np.isfinite(x)]
        if len(x) < 2:
            continue
        out[T] = (
            float(np.sqrt(np.mean((x - ref) ** 2))),
            float(np.std(x, ddof=1)),
            float(np.mean([r["wall_seconds"] for r in rs])),
            len(x),
        )
    return out


def fit_error(errs, ref_err=0.0):
    """(A, B) of rms^2 = A/T + B^2 by least squares on rms^2 weighted by 1/rms^4 (relative
    errors), with A >= 0 and B >= ref_err (the reference's own error): non-negative least squares
    in A and B^2 - ref_err^2."""
    T = np.array(sorted(errs))
    y = np.array([errs[t][0] ** 2 for t in T])
    w = 1.0 / y
    X = np.vstack([1.0 / T, np.ones_like(T)]).T
    (A, B2), _ = optimize.nnls(X * w[:, None], (y - ref_err**2) * w)
    return float(A), math.sqrt(B2 + ref_err**2)


def size_offsets(study, records):
    """{point: {key: (mean - reference, seed std, grains)}} of the exact 2D runs at the shortcut
    length, for every size measured."""
    ref, T = study["reference"], study["design"]["shortcut_T"]
    out = {}
    for name, rs in by_point(records).items():
        if (
            rs[0]["shortcut"] is None
            and not rs[0].get("warmup")
            and rs[0]["T"] == T
            and name.startswith("disks")
        ):
            out[name] = {
                k: (
                    float(np.mean([r[k] for r in rs]) - ref[k]),
                    float(np.std([r[k] for r in rs], ddof=1)),
                    rs[0]["grains"],
                )
                for k in ("alpha", "phi", "wall")
            }
    return out


def log_interp(xs, ys, x):
    """y(x) linear in log-log between the points (xs sorted), the end segments extended."""
    lx, ly = np.log(xs), np.log(ys)
    k = int(np.clip(np.searchsorted(lx, math.log(x)) - 1, 0, len(lx) - 2))
    return math.exp(ly[k] + (ly[k + 1] - ly[k]) / (lx[k + 1] - lx[k]) * (math.log(x) - lx[k]))


class CostModel:
    """Wall-clock seconds of a run from its grains, dimension and simulated time (see top)."""

    def __init__(self, study, records):
        self.per_event = {}
        for D in (2, 3):
            rs = [
                r
                for r in records
                if (r["name"].startswith("sweep")) == (D == 3) and r["shortcut"] is None
            ]
            N = np.array([r["grains"] for r in rs], dtype=float)
            ev = np.array([r["events"] for r in rs], dtype=float)
            wall = np.array([r["wall_seconds"] for r in rs])
            cols = (
                [np.ones_like(N), ev, ev * np.log(N)] if len(set(N)) > 1 else [np.ones_like(N), ev]
            )
            coef, *_ = np.linalg.lstsq(
                np.vstack(cols).T / wall[:, None], np.ones_like(wall), rcond=None
            )  # relative least squares
            t0, w0, w1 = (*coef, 0.0) if len(coef) == 2 else coef
            pred = t0 + ev * (w0 + w1 * np.log(N))
            self.per_event[D] = dict(
                t0=float(t0),
                w0=float(w0),
                w1=float(w1),
                n_range=[float(N.min()), float(N.max())],
                max_ratio=float(np.max(np.maximum(pred / wall, wall / pred))),
                runs=len(rs),
            )
        # nu of the 2D chutes: measured nu(width) at height 400 (mean over seeds), interpolated
        # linearly in log-log; the height enters as (height/400)^b, b from the pair of widths
        # measured at both heights.
        nu = defaultdict(list)
        for r in records:
            if r["name"].startswith("disks") and r["shortcut"] is None:
                nu[(r["width"], r["height"])].append(r["events"] / (r["grains"] * r["sim_time"]))
        nu = {k: float(np.mean(v)) for k, v in nu.items()}
        widths = sorted(w for w, h in nu if h == 400.0)
        pairs = [w for w in widths if any(h != 400.0 and ww == w for ww, h in nu)]
        b = np.mean(
            [
                math.log(nu[(w, h)] / nu[(w, 400.0)]) / math.log(h / 400.0)
                for w in pairs
                for ww, h in nu
                if ww == w and h != 400.0
            ]
        )
        self.nu2 = dict(
            widths=widths,
            nu=[nu[(w, 400.0)] for w in widths],
            b=float(b),
            heights=sorted({h for _, h in nu}),
        )

    def nu(self, width, height):
        """Events per grain per time unit of the 2D disks chute: measured widths interpolated in
        log-log (the end segments extended outside them), times (height/400)^b."""
        m = self.nu2
        return log_interp(m["widths"], m["nu"], width) * (height / 400.0) ** m["b"]

    def extrapolated(self, width, height):
        """Whether a 2D chute lies outside the measured widths and heights."""
        m = self.nu2
        return not (
            m["widths"][0] <= width <= m["widths"][-1]
            and m["heights"][0] <= height <= m["heights"][-1]
        )

    def wall(self, grains, sim_time, width, height):
        """Wall-clock seconds of a 2D disks chute."""
        return self.wall_nu(2, grains, sim_time, self.nu(width, height))

    def wall_nu(self, D, grains, sim_time, nu):
        e = self.per_event[D]
        return e["t0"] + sim_time * grains * nu * (e["w0"] + e["w1"] * math.log(grains))

    def nu_scene(self, study, sc):
        """(events per grain per time unit, notes) of any chute scene `sc` (plan.scene_summary):
        the 2D disks model for 15% disks at p = 0.1; otherwise the committed long runs of the same
        geometry, polydispersity and p (counts, valid though those runs shared the cores),
        interpolated in log width between their widths, the nearest polydispersity and the
        nearest p when none matches (with a note)."""
        if sc["D"] == 2 and sc["polydispersity"] == 0.15 and sc["p"] == 0.1:
            notes = []
            if self.extrapolated(sc["width"], sc["height"]):
                notes.append(
                    "the chute lies outside the measured widths and heights: events per "
                    "grain are extrapolated (a power law in width fitted on 16a and 32a "
                    "was off by a factor 0.74 at 64a)"
                )
            return self.nu(sc["width"], sc["height"]), notes
        thin = sc["D"] == 3 and sc["depth"] < 4.0  # spheres between close walls
        geometry = [
            r
            for r in study["long_nu"]
            if r["D"] == sc["D"] and (r["D"] == 3 and r["box"][2] < 4.0) == thin
        ]
        if not geometry:
            raise ValueError(
                "no committed run of this geometry to take the events per grain " "from"
            )
        delta = min(
            {r["polydispersity"] for r in geometry}, key=lambda d: abs(d - sc["polydispersity"])
        )
        same = [r for r in geometry if abs(r["polydispersity"] - delta) < 1e-9]
        notes = []
        if abs(delta - sc["polydispersity"]) > 1e-9:
            notes.append(
                f"polydispersity {sc['polydispersity']:g} not measured for this "
                f"geometry: events per grain from the nearest, {delta:g}"
            )
        p = min({r["p"] for r in same}, key=lambda q: abs(q - sc["p"]))
        if abs(p - sc["p"]) > 1e-9:
            notes.append(
                f"sieve p = {sc['p']:g} not measured for this geometry: events per grain "
                f"from p = {p:g}"
            )
        by_width = defaultdict(list)
        for r in same:
            if r["p"] == p:
                by_width[r["box"][0]].append(r["nu"])
        widths = sorted(by_width)
        nus = [float(np.mean(by_width[w])) for w in widths]
        if len(widths) == 1:
            if abs(widths[0] - sc["width"]) > 1e-9:
                grow = ", ".join(
                    f"{v:.0f} at {w:g}a" for w, v in zip(self.nu2["widths"], self.nu2["nu"])
                )
                notes.append(
                    f"events per grain measured at width {widths[0]:g}a only; they grow "
                    f"with the width (2D disks: {grow})"
                )
            nu = nus[0]
        else:
            nu = log_interp(widths, nus, sc["width"])
            if not widths[0] <= sc["width"] <= widths[-1]:
                notes.append(
                    f"width {sc['width']:g}a outside the measured {widths[0]:g}a-"
                    f"{widths[-1]:g}a: events per grain extrapolated in log width"
                )
        if sc["height"] != 400.0:
            nu *= (sc["height"] / 400.0) ** self.nu2["b"]
            notes.append("the height enters as in the 2D disks chute, (height/400a)^b")
        return nu, notes


class ErrorModel:
    """rms error of each headline result against the run length T at the study's size (see top)."""

    def __init__(self, study, records):
        self.fits = {}
        for key in RESULTS:
            errs = errors(study, key, records)
            ref_err = study["reference"].get(f"{key}_err") or 0.0
            A, B = fit_error(errs, ref_err)
            ratio = [math.sqrt(A / t + B**2) / errs[t][0] for t in sorted(errs)]
            self.fits[key] = dict(
                A=A,
                B=B,
                T=sorted(errs),
                rms=[errs[t][0] for t in sorted(errs)],
                worst=float(max(max(ratio), 1.0 / min(ratio))),
            )

    def rms(self, key, T):
        f = self.fits[key]
        return math.sqrt(f["A"] / T + f["B"] ** 2)

    def length_for(self, key, target):
        """Run length for an rms error `target`; inf when the floor B is not below it."""
        f = self.fits[key]
        return f["A"] / (target**2 - f["B"] ** 2) if target > f["B"] else math.inf


def shortcuts(study, records):
    """{shortcut: {speedup, key: (bias, bias_err, exact seed std)}} against the exact run of the
    same seed, warm-up and length (speed-up: exact wall seconds per simulated time over the
    shortcut's)."""
    pts = by_point(records)
    T = study["design"]["shortcut_T"]
    exact = {r["seed"]: r for r in pts[f"{MAIN}_T{T:g}_paired"]}
    out = {}
    for c in study["design"]["shortcuts"]:
        rs = pts.get(f"{MAIN}_T{T:g}_{c}")
        if not rs:
            continue
        speed = [
            (exact[r["seed"]]["wall_seconds"] / exact[r["seed"]]["sim_time"])
            / (r["wall_seconds"] / r["sim_time"])
            for r in rs
        ]
        entry = dict(speedup=float(np.mean(speed)))
        for key in ("alpha", "phi", "wall"):
            d = np.array([r[key] - exact[r["seed"]][key] for r in rs], dtype=float)
            sd = float(np.std([exact[s][key] for s in exact], ddof=1))
            entry[key] = (float(np.mean(d)), float(np.std(d, ddof=1) / math.sqrt(len(d))), sd)
        out[c] = entry
    return out


def verdict(entry, key, target):
    """ "safe" when the bias spends at most half the target even at two standard errors
    (|bias| + 2 err <= target/2), "biased" when it spends more even at two standard errors
    (|bias| - 2 err > target/2), "not resolved" otherwise."""
    bias, err, _ = entry[key]
    if abs(bias) + 2.0 * err <= 0.5 * target:
        return "safe"
    return "biased" if abs(bias) - 2.0 * err > 0.5 * target else "not resolved"
