"""The accuracy study's models (fitted on paper/data/accuracy.json, figures/collect_accuracy.py):

Cost.   wall = t0 + events w(N),  w(N) = w0 + w1 ln N  (seconds per event, one pair per dimension)
        events = t_sim N nu,  nu = nu_32 (width/32)^a (height/400)^b  events per grain per time
        unit of the 2D disks chute; the 3D sweep chutes have one nu per p (one size measured).
Error.  rms(T)^2 = A / T + B^2 for each headline result at the study's size: A the variance of
        a run of unit length, B the floor (bias against the reference, the reference's own error
        included); at other 2D sizes A scales as (N / N_32)^-gamma, gamma fitted at T = 50.
Every fit takes the runs it is given, so held-out runs can be left out (HELD_OUT).
"""
import math
from collections import defaultdict

import numpy as np

RESULTS = ("alpha", "phi", "wall", "slope")
LABEL = {"alpha": r"$\alpha$ in the glass", "phi": r"$\phi$ in the glass",
         "wall": "weight share of the walls", "slope": r"slope $\delta v$ vs $v_y$"}
MAIN = "disks32x400"
# Held out of every fit, to check the predictions: a size outside the fitted ones and the longest
# run length.
HELD_OUT = ("disks64x400_T50", "disks32x400_T150")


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
            if r["warm"] == MAIN and r["shortcut"] is None:
                rows[r["T"]].append(r)
    out = {}
    for T, rs in sorted(rows.items()):
        x = np.array([r[key] for r in rs], dtype=float)
        x = x[np.isfinite(x)]
        if len(x) < 2:
            continue
        out[T] = (float(np.sqrt(np.mean((x - ref) ** 2))), float(np.std(x, ddof=1)),
                  float(np.mean([r["wall_seconds"] for r in rs])), len(x))
    return out


def fit_error(errs, ref_err=0.0):
    """(A, B) of rms^2 = A/T + B^2 by least squares on rms^2 weighted by 1/rms^4 (relative
    errors), B^2 at least ref_err^2 (the reference's own error)."""
    T = np.array(sorted(errs))
    y = np.array([errs[t][0] ** 2 for t in T])
    w = 1.0 / y
    X = np.vstack([1.0 / T, np.ones_like(T)]).T
    (A, B2), *_ = np.linalg.lstsq(X * w[:, None], y * w, rcond=None)
    if B2 < ref_err ** 2:  # refit A with the floor fixed
        B2 = ref_err ** 2
        A = float(np.sum(w * w * (y - B2) / T) / np.sum(w * w / T ** 2))
    return max(float(A), 0.0), math.sqrt(max(B2, 0.0))


def size_exponent(study, key, records, T):
    """gamma of var(x) = A (N/N_main)^-gamma from the seed variances of the exact 2D runs at T."""
    pts = []
    for name, rs in by_point(records).items():
        if rs[0]["shortcut"] is None and rs[0]["T"] == T and name.startswith("disks"):
            x = np.array([r[key] for r in rs], dtype=float)
            if np.isfinite(x).sum() >= 2:
                pts.append((rs[0]["grains"], float(np.var(x[np.isfinite(x)], ddof=1))))
    if len(pts) < 2:
        return math.nan
    n, v = np.log([p[0] for p in pts]), np.log([p[1] for p in pts])
    return float(-np.polyfit(n, v, 1)[0])


class CostModel:
    """Wall-clock seconds of a run from its grains, dimension and simulated time (see top)."""

    def __init__(self, study, records):
        self.per_event = {}
        for D in (2, 3):
            rs = [r for r in records if (r["name"].startswith("sweep")) == (D == 3)
                  and r["shortcut"] is None]
            N = np.array([r["grains"] for r in rs], dtype=float)
            ev = np.array([r["events"] for r in rs], dtype=float)
            wall = np.array([r["wall_seconds"] for r in rs])
            cols = [np.ones_like(N), ev, ev * np.log(N)] if len(set(N)) > 1 else [np.ones_like(N), ev]
            coef, *_ = np.linalg.lstsq(np.vstack(cols).T / wall[:, None], np.ones_like(wall),
                                       rcond=None)  # relative least squares
            t0, w0, w1 = (*coef, 0.0) if len(coef) == 2 else coef
            pred = t0 + ev * (w0 + w1 * np.log(N))
            self.per_event[D] = dict(t0=float(t0), w0=float(w0), w1=float(w1),
                                     n_range=[float(N.min()), float(N.max())],
                                     max_ratio=float(np.max(np.maximum(pred / wall, wall / pred))),
                                     runs=len(rs))
        # nu of the 2D chutes: log nu = log nu_32 + a log(w/32) + b log(h/400), exact runs
        rs = [r for r in records if r["name"].startswith("disks") and r["shortcut"] is None]
        X = np.array([[1.0, math.log(r["width"] / 32), math.log(r["height"] / 400)] for r in rs])
        y = np.log([r["events"] / (r["grains"] * r["sim_time"]) for r in rs])
        (c, a, b), *_ = np.linalg.lstsq(X, y, rcond=None)
        self.nu2 = dict(nu_32=float(math.exp(c)), a=float(a), b=float(b),
                        widths=sorted({r["width"] for r in rs}),
                        heights=sorted({r["height"] for r in rs}))
        self.nu3 = {}
        for r in records:
            if r["name"].startswith("sweep"):
                p = float(r["name"].split("_p")[1].split("_")[0])
                self.nu3.setdefault(p, []).append(r["events"] / (r["grains"] * r["sim_time"]))
        self.nu3 = {p: float(np.mean(v)) for p, v in sorted(self.nu3.items())}
        self.grains3 = {float(r["name"].split("_p")[1].split("_")[0]): r["grains"]
                        for r in records if r["name"].startswith("sweep")}

    def nu(self, D, width, height, p):
        if D == 2:
            m = self.nu2
            return m["nu_32"] * (width / 32) ** m["a"] * (height / 400) ** m["b"]
        near = min(self.nu3, key=lambda q: abs(q - p))
        return self.nu3[near]

    def wall(self, D, grains, sim_time, width, height, p=0.1):
        e = self.per_event[D]
        events = sim_time * grains * self.nu(D, width, height, p)
        return e["t0"] + events * (e["w0"] + e["w1"] * math.log(grains))


class ErrorModel:
    """rms error of each headline result against the run length T and the grains N (see top)."""

    def __init__(self, study, records):
        self.fits = {}
        main_n = next(r["grains"] for r in records if r["warm"] == MAIN)
        T_size = study["design"]["shortcut_T"]
        for key in RESULTS:
            errs = errors(study, key, records)
            ref_err = study["reference"].get(f"{key}_err") or 0.0
            A, B = fit_error(errs, ref_err)
            gamma = size_exponent(study, key, records, T_size) if key != "slope" else math.nan
            self.fits[key] = dict(A=A, B=B, gamma=gamma, N_main=main_n,
                                  T=sorted(errs), rms=[errs[t][0] for t in sorted(errs)])

    def rms(self, key, T, grains=None):
        f = self.fits[key]
        A = f["A"]
        if grains is not None and math.isfinite(f["gamma"]):
            A *= (grains / f["N_main"]) ** -f["gamma"]
        return math.sqrt(A / T + f["B"] ** 2)

    def length_for(self, key, target, grains=None):
        """Run length for an rms error `target`; inf when the floor B is not below it."""
        f = self.fits[key]
        A = f["A"]
        if grains is not None and math.isfinite(f["gamma"]):
            A *= (grains / f["N_main"]) ** -f["gamma"]
        return A / (target ** 2 - f["B"] ** 2) if target > f["B"] else math.inf


def shortcuts(study, records):
    """{shortcut: {speedup, key: (bias, bias_err, exact seed std)}} against the exact run of the
    same seed and length (speed-up: exact wall seconds per simulated time over the shortcut's)."""
    pts = by_point(records)
    T = study["design"]["shortcut_T"]
    exact = {r["seed"]: r for r in pts[f"{MAIN}_T{T:g}"]}
    out = {}
    for c in study["design"]["shortcuts"]:
        rs = pts.get(f"{MAIN}_T{T:g}_{c}")
        if not rs:
            continue
        speed = [(exact[r["seed"]]["wall_seconds"] / exact[r["seed"]]["sim_time"]) /
                 (r["wall_seconds"] / r["sim_time"]) for r in rs]
        entry = dict(speedup=float(np.mean(speed)))
        for key in ("alpha", "phi", "wall"):
            d = np.array([r[key] - exact[r["seed"]][key] for r in rs], dtype=float)
            sd = float(np.std([exact[s][key] for s in exact], ddof=1))
            entry[key] = (float(np.mean(d)), float(np.std(d, ddof=1) / math.sqrt(len(d))), sd)
        out[c] = entry
    return out


def safe(entry, key, target):
    """A shortcut is safe for a result at an error target when its bias, measured against the exact
    runs, spends at most half the target even at two standard errors: |bias| + 2 err <= target/2."""
    bias, err, _ = entry[key]
    return abs(bias) + 2.0 * err <= 0.5 * target
