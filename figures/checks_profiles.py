"""Measurements from the slab and width profiles (Figs. 1-3): the glass, the fluid layer, free
fall, the weight on the walls, the plug and the parabola, and the fluctuation scaling.

Each function takes a reduced-run directory and a run name and returns plain floats (NaN where
the data do not allow the measurement); errors are seed-to-seed standard errors (NaN with one
seed). The regions are chosen from the data by the rules in each docstring.
"""
import numpy as np

from figures import runs
from figures.analysis import balance
from figures.analysis.errors import Measured

GLASS_DROP = 0.015  # glass: slabs within this of the plateau packing fraction
TRIM = 0.1  # fraction of the glass left out at each end for its averages
PHI_C = 0.64  # jamming packing fraction of Eq. (pressure): random close packing


def profile(d, run):
    """Seed-averaged profiles {name: (mean, err)} plus dy, g, D and the box; None if absent."""
    info = runs.info(d, run)
    prof = runs.observer(d, run, "profiles") if info else None
    if prof is None:
        return None
    prof["g"] = info["scene"].g
    prof["D"] = info["D"]
    prof["box"] = info["box"]
    prof["dy"] = float(np.diff(prof["y"][0][:2])[0]) if len(prof["y"][0]) > 1 else np.nan
    prof["info"] = info
    return prof


def glass_range(prof):
    """(i0, i1) slab indices, inclusive, of the glass: the longest run of slabs with phi within
    GLASS_DROP of the plateau (the 95th percentile of phi), trimmed by TRIM at each end."""
    phi = prof["phi"][0]
    ok = np.isfinite(phi) & (phi >= np.nanpercentile(phi, 95) - GLASS_DROP)
    best, start = (0, -1), None
    for i, v in enumerate(np.append(ok, False)):
        if v and start is None:
            start = i
        if not v and start is not None:
            if i - start > best[1] - best[0] + 1:
                best = (start, i - 1)
            start = None
    i0, i1 = best
    cut = int(TRIM * (i1 - i0 + 1))
    return i0 + cut, i1 - cut


def glass_y(prof):
    i0, i1 = glass_range(prof)
    y = prof["y"][0]
    return [float(y[i0]), float(y[i1])] if i1 >= i0 else [np.nan, np.nan]


def phi_glass(prof):
    """Mean phi over the glass, its seed error, and the slope dphi/dy there (per a)."""
    i0, i1 = glass_range(prof)
    if i1 - i0 < 2:
        return np.nan, np.nan, np.nan
    y, phi, err = (
        prof["y"][0][i0 : i1 + 1],
        prof["phi"][0][i0 : i1 + 1],
        prof["phi"][1][i0 : i1 + 1],
    )
    slope = np.polyfit(y, phi, 1)[0]
    seed_err = np.sqrt(np.sum(err**2)) / len(err)  # NaN with one seed
    return float(phi.mean()), float(seed_err), float(slope)


def phi_bulk_min(prof):
    """Smallest slab phi over the (trimmed) glass: 'above 0.64 over the bulk'."""
    i0, i1 = glass_range(prof)
    return float(np.min(prof["phi"][0][i0 : i1 + 1])) if i1 >= i0 else np.nan


def falling_slabs(prof):
    """Slabs of the falling grains: above the glass, 4a above the fastest descent, 5a below the
    sieve's re-entry layers (lid minus four largest diameters), and phi < 0.25."""
    y, phi, vy = prof["y"][0], prof["phi"][0], prof["velocity"][0][:, 1]
    Ly = prof["box"][1]
    r_max = prof["info"]["scene"].r_max
    i0, i1 = glass_range(prof)
    top = y[i1] if i1 >= i0 else 0.0
    y_fast = y[np.nanargmin(vy)] if np.any(np.isfinite(vy)) else np.nan
    return (y > top) & (y >= y_fast + 4.0) & (y <= Ly - 7 * r_max - 5.0) & (phi < 0.25)


def free_fall(prof):
    """Mean material acceleration a_y / g over the falling slabs, its seed error, slab count."""
    sel = falling_slabs(prof)
    if sel.sum() < 3:
        return np.nan, np.nan, int(sel.sum())
    a, e = prof["acceleration_y"]
    return (
        float(np.mean(a[sel]) / prof["g"]),
        float(np.sqrt(np.sum(e[sel] ** 2)) / sel.sum() / prof["g"]),
        int(sel.sum()),
    )


def fluid_layer(prof):
    """Thickness (a) of the fluid layer: the 10%-90% width of the drop of phi from the glass
    value to the falling stream's median value, counted in slabs above the glass."""
    i0, i1 = glass_range(prof)
    sel = falling_slabs(prof)
    if i1 < i0 or sel.sum() < 3:
        return np.nan, [np.nan, np.nan]
    y, phi = prof["y"][0], prof["phi"][0]
    phig, phif = np.mean(phi[i0 : i1 + 1]), np.median(phi[sel])
    hi_level, lo_level = phif + 0.9 * (phig - phif), phif + 0.1 * (phig - phif)
    above = np.arange(len(y)) > i1
    band = above & (phi <= hi_level) & (phi >= lo_level)
    first = np.argmax(above & (phi <= hi_level))
    last = first
    while last + 1 < len(y) and band[last + 1]:
        last += 1
    if not band[first]:
        return np.nan, [np.nan, np.nan]
    return float((last - first + 1) * prof["dy"]), [float(y[first]), float(y[last])]


def top_load(prof):
    """The stream's load on the column: the mean-flow momentum flux rho v_y^2 (rho = phi / V_1,
    V_1 the volume of a grain of radius a, masses (r/a)^D) at its largest over the falling
    slabs and its mean over the glass, their difference (what the column top takes from the
    stream), and P_yy at its peak (with the height) and in the lowest slab."""
    sel = falling_slabs(prof)
    i0, i1 = glass_range(prof)
    if sel.sum() < 1 or i1 < i0:
        return {}
    v1 = 4.0 / 3.0 * np.pi if prof["D"] == 3 else np.pi
    y, phi, vy = prof["y"][0], prof["phi"][0], prof["velocity"][0][:, 1]
    pyy = prof["pressure"][0][:, 1, 1]
    flux2 = phi / v1 * vy**2
    k = int(np.nanargmax(pyy))
    stream, glass = float(np.nanmax(flux2[sel])), float(np.nanmean(flux2[i0 : i1 + 1]))
    return dict(
        ram_stream=stream,
        ram_glass=glass,
        ram_jump=stream - glass,
        pyy_peak=float(pyy[k]),
        pyy_peak_y=float(y[k]),
        pyy_floor=float(pyy[0]),
    )


def wall_weight(d, run):
    """Share of the weight carried by the side walls (all seeds) and its seed error."""
    per_seed = [runs.weight_on_walls(d, run, seed=k) for k in range(runs.info(d, run)["seeds"])]
    return Measured(
        float(runs.weight_on_walls(d, run)), float(runs.mean_err(np.array(per_seed))[1])
    )


WALL_HEIGHTS = (50.0, 100.0, 150.0, 200.0)  # the paper's glass heights of Fig. 2


def seed_balance(path, D, heights, glass):
    """Per paper height h (scaled to Ly) with |y - h| <= 10a inside the glass: the local balance
    (analysis.balance.local_balance) of one seed's file; rho g = phi g / V_1, V_1 the volume of a
    grain of radius a (masses (r/a)^D)."""
    sc = runs.scene(path)
    lx, ly = sc.box[:2]
    g = sc.g
    v1 = 4.0 / 3.0 * np.pi if len(sc.box) == 3 else np.pi
    w = runs.datasets(path, "observers/width", ("x", "heights", "pxy"))
    p = runs.datasets(path, "observers/profiles", ("y", "pressure", "phi"))
    x, hs, pxy = w["x"], w["heights"], w["pxy"]
    y, pyy, phi = p["y"], p["pressure"][:, 1, 1], p["phi"]
    out = {}
    for h in heights:
        hh = h * ly / 400.0
        k = int(np.argmin(np.abs(hs - hh)))
        if not (glass[0] <= hs[k] - 10.0 and hs[k] + 10.0 <= glass[1]):
            continue
        rho_g = np.mean(phi[np.abs(y - hs[k]) <= 10.0]) * g / v1
        out[h] = balance.local_balance(x, pxy[k], lx, y, pyy, rho_g, hs[k])
    return out


def wall_weight_local(d, run, heights=WALL_HEIGHTS):
    """The paper's reading of the walls' share: f_wall = d_x P_xy / (d_x P_xy + d_y P_yy) at each
    glass height, averaged over the heights in each seed; mean over seeds and its standard error
    (NaN with one seed; two seeds = one degree of freedom). The reduced profiles have no time
    blocks: the fits' residual error (err_fit) stands in for the noise within a run.
    Returns (value, err, detail) with the per-height means and the closure of the balance."""
    prof = profile(d, run)
    if prof is None or runs.observer(d, run, "width") is None:
        return np.nan, np.nan, {}
    y = glass_y(prof)
    per = [seed_balance(p, prof["D"], heights, y) for p in runs.seed_files(d, run)]
    used = [h for h in heights if all(h in s for s in per)]
    if not used:
        return np.nan, np.nan, {}
    f = np.array([[s[h]["f_wall"] for h in used] for s in per])
    fe = np.array([[s[h]["f_wall_err"] for h in used] for s in per])
    cl = np.array([[s[h]["closure"] for h in used] for s in per])
    mean, err = runs.mean_err(f.mean(axis=1))
    detail = dict(
        heights=used,
        seeds=len(per),
        f_wall_h=f.mean(axis=0).tolist(),
        closure_h=cl.mean(axis=0).tolist(),
        closure=float(cl.mean()),
        err_fit=float(np.sqrt(np.sum(fe**2)) / fe.size),
        dpyy_dy_h=np.mean([[s[h]["dpyy_dy"] for h in used] for s in per], 0).tolist(),
        dpxy_dx_h=np.mean([[s[h]["dpxy_dx"] for h in used] for s in per], 0).tolist(),
    )
    return float(mean), float(err), detail


def width_profile(d, run, h):
    """(x, v_y(x), err) of the width window nearest height h (paper heights scaled to Ly)."""
    w = runs.observer(d, run, "width")
    if w is None:
        return None
    info = runs.info(d, run)
    h_scaled = h * info["box"][1] / 400.0
    k = int(np.argmin(np.abs(w["heights"][0] - h_scaled)))
    return w["x"][0], w["vy"][0][k], w["vy"][1][k]


def fluid_window(d, run, span):
    """The stored width window (its height, a) nearest the centre of the fluid layer `span`
    (y_first, y_last of fluid_layer); None without width profiles or a layer."""
    w = runs.observer(d, run, "width")
    if w is None or not np.all(np.isfinite(span)):
        return None
    hs = w["heights"][0]
    return float(hs[int(np.argmin(np.abs(hs - 0.5 * (span[0] + span[1]))))])


def parabola(d, run, h):
    """Least-squares parabola c0 + c1 x + c2 x^2 of v_y(x) in the width window at height h (a,
    unscaled: the window nearest h): coefficients, R^2 and the window's height."""
    w = runs.observer(d, run, "width")
    if w is None or h is None or not np.isfinite(h):
        return None, np.nan, None
    k = int(np.argmin(np.abs(w["heights"][0] - h)))
    x, v = w["x"][0], w["vy"][0][k]
    ok = np.isfinite(v) & (w["samples"][0][k] > 0)
    if ok.sum() < 4:
        return None, np.nan, float(w["heights"][0][k])
    c = np.polyfit(x[ok], v[ok], 2)
    r2 = 1 - np.sum((v[ok] - np.polyval(c, x[ok])) ** 2) / np.sum((v[ok] - v[ok].mean()) ** 2)
    return [float(c[2]), float(c[1]), float(c[0])], float(r2), float(w["heights"][0][k])


def plug_chi2(d, run, heights=(50.0, 100.0, 150.0, 200.0), normalised=True):
    """chi^2 per degree of freedom of the profiles v_y(x) at `heights` about their mean; the error
    of bin x is the seed error pooled over the heights, sqrt(mean_h e_h(x)^2) (NaN with one
    seed). `normalised`: each profile and its errors divided by its mean over x first, so that
    the shapes are compared and not the levels (phi v_y is constant along the glass: a denser
    slab falls slower by flux conservation alone)."""
    ps = [width_profile(d, run, h) for h in heights]
    if any(p is None for p in ps):
        return np.nan
    v, e = np.array([p[1] for p in ps]), np.array([p[2] for p in ps])
    if normalised:
        level = np.nanmean(v, axis=1, keepdims=True)
        v, e = v / level, e / np.abs(level)
    e = np.broadcast_to(np.sqrt(np.mean(e**2, axis=0)), v.shape)
    mean = v.mean(axis=0)
    ok = np.all(np.isfinite(v) & np.isfinite(e) & (e > 0), axis=0)
    if ok.sum() == 0:
        return np.nan
    chi2 = np.sum(((v - mean)[:, ok] / e[:, ok]) ** 2)
    return float(chi2 / (ok.sum() * (len(heights) - 1)))


def reduced_pressure(prof):
    """(phi, Z) per slab: Z = P / (D n kT), P = tr(P)/D, kT = m <|c|^2>/D, n = phi / <V>,
    <V> of the uniform radius distribution (<r^3> = 1 + delta^2, disks <r^2> = 1 + delta^2/3)."""
    D = prof["D"]
    delta = prof["info"]["scene"].polydispersity
    v_grain = 4.0 / 3.0 * np.pi * (1 + delta**2) if D == 3 else np.pi * (1 + delta**2 / 3)
    phi = prof["phi"][0]
    P = np.trace(prof["pressure"][0], axis1=1, axis2=2) / D
    kT = np.mean(prof["fluctuation"][0], axis=1)
    with np.errstate(invalid="ignore", divide="ignore"):
        return phi, P / (D * phi / v_grain * kT)


def pressure_jamming(prof, phi_c=PHI_C):
    """Fluid side of the glass: R = Z (1 - phi/phi_c), the measured pressure over Eq. (Donev et
    al.) P = D n kT / (1 - phi/phi_c); its mean over the slabs above the glass with
    0.5 < phi < phi_glass - GLASS_DROP (the approach to jamming), and R per slab."""
    i0, i1 = glass_range(prof)
    if i1 < i0:
        return np.nan, None
    phi, Z = reduced_pressure(prof)
    R = Z * (1 - phi / phi_c)
    phig = np.mean(phi[i0 : i1 + 1])
    sel = (np.arange(len(phi)) > i1) & (phi > 0.5) & (phi < phig - GLASS_DROP) & np.isfinite(R)
    if sel.sum() < 1:
        return np.nan, None
    # the phi_c at which Eq. (Donev) would hold exactly in each slab: phi / (1 - 1/Z)
    phi_c_slab = phi[sel] / (1 - 1 / Z[sel])
    return float(np.mean(R[sel])), dict(
        phi=phi[sel].tolist(), ratio=R[sel].tolist(), phi_c_effective=float(np.mean(phi_c_slab))
    )


def glass_velocities(d, run, glass=None):
    """(|v_y|, dv_full, dv_y) averaged over the glass of a run (Fig. 3); `glass` = (y0, y1) gives
    the glass instead of finding it in the run's profile."""
    prof = profile(d, run)
    if prof is None:
        return None
    if glass is None:
        i0, i1 = glass_range(prof)
    else:
        inside = np.flatnonzero((prof["y"][0] >= glass[0]) & (prof["y"][0] <= glass[1]))
        i0, i1 = (inside[0], inside[-1]) if len(inside) else (0, -1)
    if i1 < i0:
        return None
    s = slice(i0, i1 + 1)
    var = prof["fluctuation"][0][s]
    return (
        float(np.mean(np.abs(prof["velocity"][0][s, 1]))),
        float(np.mean(np.sqrt(var.sum(axis=1)))),
        float(np.mean(np.sqrt(var[:, 1]))),
    )


def log_slope(x, y):
    """Least-squares slope and intercept of log10 y against log10 x, slope's standard error."""
    x, y = np.log10(np.asarray(x)), np.log10(np.asarray(y))
    ok = np.isfinite(x) & np.isfinite(y)
    if ok.sum() < 3:
        return np.nan, np.nan, np.nan
    (s, c), cov = np.polyfit(x[ok], y[ok], 1, cov=True)
    return float(s), float(c), float(np.sqrt(cov[0, 0]))


def glass_velocity_errors(d, run, glass):
    """Errors of (|v_y|, dv_full, dv_y) of glass_velocities over the slabs of `glass`: from time
    blocks when the files keep profiles per block (velocity of shape (B, slabs, 3)), else from
    seeds (std / sqrt(seeds)) with two or more seeds. Returns (errors or None, how)."""
    files = runs.seed_files(d, run)
    per, blocked = [], False
    for p in files:
        g = runs.datasets(p, "observers/profiles", ("y", "velocity", "fluctuation"))
        y, v, var = g["y"], g["velocity"], g["fluctuation"]
        sel = (y >= glass[0]) & (y <= glass[1])
        if v.ndim == 3:  # (B, slabs, 3): one point per time block
            blocked = True
            for b in range(v.shape[0]):
                per.append(
                    (
                        np.mean(np.abs(v[b][sel, 1])),
                        np.mean(np.sqrt(var[b][sel].sum(axis=1))),
                        np.mean(np.sqrt(var[b][sel, 1])),
                    )
                )
        else:
            per.append(
                (
                    np.mean(np.abs(v[sel, 1])),
                    np.mean(np.sqrt(var[sel].sum(axis=1))),
                    np.mean(np.sqrt(var[sel, 1])),
                )
            )
    if len(per) < 2:
        return None, "none: one seed and the profiles keep no time blocks"
    err = np.std(np.array(per), axis=0, ddof=1) / np.sqrt(len(per))
    return [float(e) for e in err], ("time blocks" if blocked else "seeds")


def sweep_slopes(vy, dv, dv_err=None):
    """The scaling dv ∝ |v_y|^s of the sweep: the range of |v_y| spanned (and its decades), the
    least-squares slope of log10 dv against log10 |v_y| over all points with its standard error
    (weighted by the points' errors when every point has one, else from the scatter), and the
    slope between each pair of neighbouring points (sorted by |v_y|) with its error when the
    points have errors."""
    vy, dv = np.asarray(vy, float), np.asarray(dv, float)
    ok = np.isfinite(vy) & np.isfinite(dv) & (vy > 0) & (dv > 0)
    order = np.argsort(vy[ok])
    x, y = np.log10(vy[ok][order]), np.log10(dv[ok][order])
    sy = None
    if dv_err is not None:
        e = np.asarray(dv_err, float)[ok][order]
        if np.all(np.isfinite(e) & (e > 0)):
            sy = e / (dv[ok][order] * np.log(10))
    out = dict(
        points=int(ok.sum()),
        vy_min=float(10 ** x[0]) if x.size else np.nan,
        vy_max=float(10 ** x[-1]) if x.size else np.nan,
        decades=float(x[-1] - x[0]) if x.size else np.nan,
        weighted=sy is not None,
    )
    if x.size >= 3:
        if sy is not None:
            (s, c), cov = np.polyfit(x, y, 1, w=1 / sy, cov="unscaled")
        else:
            (s, c), cov = np.polyfit(x, y, 1, cov=True)
        out.update(slope=float(s), slope_err=float(np.sqrt(cov[0, 0])), intercept=float(c))
    else:
        out.update(slope=np.nan, slope_err=np.nan, intercept=np.nan)
    dx = np.diff(x)
    nb = np.where(dx > 0, np.diff(y) / np.where(dx > 0, dx, 1), np.nan)
    nb_err = (
        np.sqrt(sy[1:] ** 2 + sy[:-1] ** 2) / np.where(dx > 0, dx, np.nan)
        if sy is not None
        else np.full(nb.shape, np.nan)
    )
    out.update(
        neighbour_vy=[[float(10**a), float(10**b)] for a, b in zip(x[:-1], x[1:])],
        neighbour_slopes=nb.tolist(),
        neighbour_slope_errs=nb_err.tolist(),
    )
    return out
