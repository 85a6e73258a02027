"""The claims of figures/claims.py that the committed long runs (paper/data/) answer: one function
per claim, (data, nums) -> result, with nums the published checks of measure.py on those runs.
"""
import math

import numpy as np

from figures import runs
from figures.claims_rules import (  # noqa
    CONTRADICTED,
    CRYSTAL_PHI_3D,
    CUTOFF_WALL,
    GEOMETRIES,
    ISOTROPIC,
    MIN_TAIL,
    NOT_RUN,
    RELATIVE,
    SIGMAS,
    SUPPORTED,
    TAU_WINDOW,
    UNRESOLVED,
    cc,
    check,
    combine,
    cp,
    equal,
    narrow_3d,
    pm,
    result,
    seeds_to_decide,
    tail_verdict,
    threshold,
    window,
)
from figures.analysis import running
from figures.checks_collisions import glass_region


def geometries(data, nums):
    """Claim 'geometries': the three window exponents, every pair equal."""
    a = {g: check(nums, f"alpha_window_{g}") for g in GEOMETRIES}
    ks = {g: check(nums, f"alpha_glass_{g}") for g in GEOMETRIES}
    if not all(m.measured for m in a.values()):
        return result(NOT_RUN, "not measured")
    pairs = [(g, h) for i, g in enumerate(GEOMETRIES) for h in GEOMETRIES[i + 1 :]]
    ok = all(equal(*a[g], *a[h]) for g, h in pairs)
    spread = max(m.value for m in a.values()) - min(m.value for m in a.values())
    text = "; ".join(
        f"{g} {pm(*a[g])}" for g in GEOMETRIES
    ) + f" (spread {spread:.2f}); " "KS tails " + ", ".join(pm(*ks[g]) for g in GEOMETRIES)
    return result(
        SUPPORTED if ok else CONTRADICTED, text, alpha={g: a[g] for g in GEOMETRIES}, spread=spread
    )


def polydispersity(data, nums):
    """Claim 'polydispersity', part (b): 1% against monodisperse in 3D; (a) is not yet run."""
    p01, r01 = glass_region(data, "spheres3d_poly01")
    pm0, rm0 = glass_region(data, "spheres3d_mono")
    if r01 is None or rm0 is None:
        return result(NOT_RUN, "not measured")
    a, b = window(data, "spheres3d_poly01", r01), window(data, "spheres3d_mono", rm0)
    phi_mono = cp.phi_bulk_min(pm0)
    if not equal(*a, *b):
        v = SUPPORTED
    else:
        v = UNRESOLVED if phi_mono <= CRYSTAL_PHI_3D else CONTRADICTED
    text = (
        f"(b) alpha 1% {pm(*a)}, mono {pm(*b)} (|diff| {abs(a.value - b.value):.2f}, "
        f"bound {threshold(a.err, b.err):.2f}); mono smallest bulk phi {phi_mono:.3f}; "
        "(a) not yet run"
    )
    return result(combine([v, NOT_RUN]), text, alpha_poly01=a, alpha_mono=b, phi_mono=phi_mono)


def region_bands(d, run):
    """{region: (y0, y1)} of a run's collision-time regions."""
    return {
        k: tuple(map(float, a["y"]))
        for k, a in runs.subgroups(runs.seed_files(d, run)[0], runs.CT).items()
    }


def location_one(d, run):
    """Window alphas of every region inside the glass of one run: ({region: (a, err)}, ok)."""
    prof = cp.profile(d, run)
    if prof is None:
        return {}, None
    y0, y1 = cp.glass_y(prof)
    bands = region_bands(d, run)
    inside = sorted(
        (r for r, (a, b) in bands.items() if y0 <= a and b <= y1), key=lambda r: bands[r][0]
    )
    al = {r: window(d, run, r) for r in inside}
    al = {r: v for r, v in al.items() if v.measured}
    if len(al) < 2:
        return al, None
    ok = all(equal(*al[r], *al[s]) for r in al for s in al if r < s)
    return al, ok


def location(data, nums):
    """Claim 'location': every pair of glass regions equal, in every geometry."""
    parts, texts, detail = [], [], {}
    for g in GEOMETRIES:
        al, ok = location_one(data, f"{g}_poly15")
        detail[g] = al
        if ok is None:
            parts.append(NOT_RUN)
            continue
        parts.append(SUPPORTED if ok else CONTRADICTED)
        lo, hi = min(al, key=lambda r: al[r].value), max(al, key=lambda r: al[r].value)
        texts.append(
            f"{g}: {len(al)} regions, alpha {pm(*al[lo])} ({lo}) to {pm(*al[hi])} " f"({hi})"
        )
    return result(combine(parts), "; ".join(texts), alphas=detail)


def relative_alpha(edges, blocks):
    """(alpha, err) over [3, 30] times the histogram's own mean (running.window_alpha)."""
    m = cc.mean_tau(edges, blocks)
    w = running.window_alpha(edges, blocks, RELATIVE[0] * m, RELATIVE[1] * m)
    return (w.alpha, w.err), m


def distance_one(d, run):
    """(tau, distance) exponents of one run's glass region, relative windows and KS tails."""
    _, region = glass_region(d, run)
    if region is None:
        return None
    out = {}
    for kind, edges_name, counts_name in (
        ("tau", "tau_log_edges", "tau_log_counts"),
        ("distance", "distance_edges", "distance_counts"),
    ):
        e = runs.edges(d, run, edges_name)
        b = cc.block_stack(d, run, region, counts_name)
        if e is None or b is None:
            return None
        (a, err), mean = relative_alpha(e, b)
        ks = cc.power_law(e, b)
        out[kind] = dict(
            alpha=a,
            err=err,
            mean=mean,
            ks=(ks["alpha"], ks["alpha_err"]) if ks else (math.nan, math.nan),
        )
    out["equal"] = equal(
        out["tau"]["alpha"], out["tau"]["err"], out["distance"]["alpha"], out["distance"]["err"]
    )
    out["region"] = region
    return out


def distance(data, nums):
    """Claim 'distance': the tau and distance exponents equal in every geometry."""
    parts, texts, detail = [], [], {}
    for g in GEOMETRIES:
        r = distance_one(data, f"{g}_poly15")
        detail[g] = r
        if r is None:
            parts.append(NOT_RUN)
            continue
        parts.append(SUPPORTED if r["equal"] else CONTRADICTED)
        t, x = r["tau"], r["distance"]
        texts.append(
            f"{g}: tau {pm(t['alpha'], t['err'])}, distance {pm(x['alpha'], x['err'])}"
            f" (KS tails {pm(*t['ks'])}, {pm(*x['ks'])})"
        )
    return result(combine(parts), "; ".join(texts), detail=detail)


def run_minutes(d, run):
    """Mean wall-clock minutes of one seed of a run (its files' /run attributes)."""
    m = []
    for p in runs.seed_files(d, run):
        m.append(float(runs.attributes(p)["wall_seconds"]) / 60)
    return float(np.mean(m)) if m else math.nan


def crystal(data, nums):
    """Claim 'crystal', read on the tail only: the KS-chosen tail against the crystal tolerance
    (tail_verdict); 3D only if the column crystallized in a chute wide enough that the order is
    not its walls'; monodisperse spheres in 2D not yet run."""
    parts, texts = [NOT_RUN], []
    for g in ("disks", "spheres3d"):
        run = f"{g}_mono"
        k, w = check(nums, f"alpha_crystal_{g}"), check(nums, f"alpha_window_crystal_{g}")
        xmin = (nums["checks"].get(f"alpha_crystal_{g}") or {}).get("xmin") or math.nan
        if not k.measured:
            continue
        v, why = tail_verdict(*k), ""
        if g == "spheres3d":
            prof, info = cp.profile(data, run), runs.info(data, run)
            phi = cp.phi_bulk_min(prof) if prof is not None else math.nan
            why = f", smallest bulk phi {phi:.3f}, {info['box'][0]:g}a wide"
            if not phi > CRYSTAL_PHI_3D or narrow_3d(run, info):
                v, why = UNRESOLVED, why + " (no crystal; order the walls')"
        elif v == UNRESOLVED:
            n, t = seeds_to_decide(*k), runs.info(data, run)["scene"].duration
            why = (
                f" (within {SIGMAS:g} errors of the tolerance; would resolve: {run}, about {n}"
                f" seeds of {t:.0f} time units, {n} x {run_minutes(data, run):.0f} min by "
                "the committed timing)"
            )
        parts.append(v)
        texts.append(
            f"{g}: KS tail {pm(*k)} from tau = {xmin:.2g}{why}; window {pm(*w)} "
            "(beside; it lies mostly below the tail)"
        )
    texts.append("spheres in 2D not yet run")
    return result(combine(parts), "; ".join(texts))


def impulses(data, nums):
    """Claim 'impulses': (a) the published shape check, (b) exponential tail in the fluid."""
    shape = nums["checks"].get("impulse_shape_spheres2d") or {}
    beta = check(nums, "impulse_shape_spheres2d")
    up = nums["fits"].get("impulse_upturn_spheres2d") or {}
    part_a = (
        NOT_RUN if not shape.get("measured") else SUPPORTED if shape.get("pass") else CONTRADICTED
    )
    texts = [
        f"(a) beta {pm(beta.value, up.get('beta_err', math.nan))} below a tenth of the "
        f"mode ({'upturn' if beta.value > 0 else 'no upturn'})"
    ]
    parts_b = []
    for run in ("spheres3d_poly15", "spheres2d_poly15"):
        _, region = cc.fluid_region(data, run)
        t = cc.impulse_tail(data, run, region) if region else None
        if t is None:
            parts_b.append(NOT_RUN)
            continue
        ok = t["rule"] == "ks_test" and t["preferred"] == "exponential"
        parts_b.append(SUPPORTED if ok else CONTRADICTED)
        texts.append(
            f"(b) {run} fluid ({region}): tail from |J| = {t['jc']:.2g} by "
            f"{t['rule']}, scale {pm(t['scale'], t['scale_err'], 3)}, preferred "
            f"{t['preferred']} (p = {t['p']:.2g})"
        )
    return result(combine([part_a] + parts_b), "; ".join(texts), part_a=part_a, parts_b=parts_b)


def seed_profiles(d, run):
    """[(fluctuation n_s x D, kurtosis_vy n_s)] per seed file."""
    out = []
    for p in runs.seed_files(d, run):
        g = runs.datasets(p, "observers/profiles", ("fluctuation", "kurtosis_vy"))
        out.append((g["fluctuation"], g["kurtosis_vy"]))
    return out


def zones(prof):
    """Slab masks of the glass, the fluid layer and the falling slabs (checks_profiles rules)."""
    y = prof["y"][0]
    i0, i1 = cp.glass_range(prof)
    glass = (np.arange(len(y)) >= i0) & (np.arange(len(y)) <= i1)
    _, span = cp.fluid_layer(prof)
    fluid = (y >= span[0]) & (y <= span[1]) if math.isfinite(span[0]) else np.zeros_like(glass)
    return dict(glass=glass, fluid=fluid, free_fall=cp.falling_slabs(prof))


def anisotropy_ratio(fluct, sel):
    """A = <dv_y^2> / <mean of the other components' dv^2> over the slabs `sel`."""
    f = fluct[sel]
    other = np.delete(f, 1, axis=1).mean(axis=1)
    return float(np.nanmean(f[:, 1]) / np.nanmean(other))


def zone_means(d, run, fn):
    """{zone: (mean over seeds, seed error)} of fn(seed profiles, slab mask)."""
    prof = cp.profile(d, run)
    if prof is None:
        return None
    per = seed_profiles(d, run)
    return {
        z: tuple(float(x) for x in runs.mean_err(np.array([fn(s, m) for s in per])))
        for z, m in zones(prof).items()
        if m.sum() > 0
    }


def outside_band(v, e, band):
    margin = SIGMAS * e if math.isfinite(e) else 0.0
    return v + margin < band[0] or v - margin > band[1]


def anisotropy(data, nums):
    """Claim 'anisotropy': fluid inside ISOTROPIC; glass and free fall outside it."""
    m = zone_means(data, "spheres3d_poly15", lambda s, sel: anisotropy_ratio(s[0], sel))
    if m is None or len(m) < 3:
        return result(NOT_RUN, "not measured")
    ok = (
        ISOTROPIC[0] <= m["fluid"][0] <= ISOTROPIC[1]
        and outside_band(*m["glass"], ISOTROPIC)
        and outside_band(*m["free_fall"], ISOTROPIC)
    )
    text = "A = " + ", ".join(
        f"{z.replace('_', ' ')} {pm(*m[z])}" for z in ("glass", "fluid", "free_fall")
    )
    return result(SUPPORTED if ok else CONTRADICTED, text, ratios=m)


def profile_share(d, run, zone):
    """Share of the v_y variance of the slabs in `zone` (y-range) that the x-profile of the
    mean v_y carries (observers/width: mean and variance per x-bin), mean over seeds."""
    out = []
    for p in runs.seed_files(d, run):
        g = runs.datasets(p, "observers/width", ("heights", "vy", "fluctuation_vy", "samples"))
        h, vy, var, n = (g[k] for k in ("heights", "vy", "fluctuation_vy", "samples"))
        for i in np.nonzero((h >= zone[0]) & (h <= zone[1]))[0]:
            ok = np.isfinite(vy[i]) & np.isfinite(var[i]) & (n[i] > 0)
            w = n[i][ok] / n[i][ok].sum()
            m = np.sum(w * vy[i][ok])
            between = np.sum(w * (vy[i][ok] - m) ** 2)
            out.append(between / (between + np.sum(w * var[i][ok])))
    return float(np.mean(out)) if out else math.nan


def kurtosis(data, nums):
    """Claim 'kurtosis': not resolved while the files hold K only about the slab mean (the
    plug's profile across x and z adds to it); K and the x-profile's share recorded beside."""
    run = "spheres3d_poly15"
    m = zone_means(data, run, lambda s, sel: float(np.nanmean(s[1][sel])))
    if m is None or "glass" not in m:
        return result(NOT_RUN, "not measured")
    k, e = m["glass"]
    share = profile_share(data, run, cp.glass_y(cp.profile(data, run)))
    text = (
        f"K about the slab mean: glass {pm(k, e)}"
        + (f", fluid {pm(*m['fluid'])}" if "fluid" in m else "")
        + f"; the x-profile of the mean v_y carries {100 * share:.0f}% of the glass's v_y "
        "variance; no fourth moment about a local mean is written"
    )
    return result(UNRESOLVED, text, kurtosis=m, profile_share=share)


def pressure(data, nums):
    """Claim 'pressure': the published pressure_jamming check."""
    c = nums["checks"].get("pressure_jamming") or {}
    if not c.get("measured"):
        return result(NOT_RUN, "not measured")
    return result(
        SUPPORTED if c.get("pass") else CONTRADICTED,
        f"P / Donev {c['value']:.2f} (no error bar: one profile of both seeds; "
        f"phi_c that fits exactly {c.get('phi_c_effective') or math.nan:.3f})",
        ratio=c["value"],
    )


def wall_cutoff_stack(d, run, region, c):
    """wall_cutoff_tau_counts[c] of every seed, stacked: (seeds * B, n_t)."""
    out = []
    for p in runs.seed_files(d, run):
        found = runs.dataset(p, f"{runs.CT}/{region}/wall_cutoff_tau_counts")
        if found is not None:
            out.append(np.atleast_2d(found[0][c].astype(float)))
    return np.concatenate(out) if out else None


def side_wall_free(d, run, region):
    """True when no grain centred in the region can touch a side wall (x faces)."""
    info = runs.info(d, run)
    r_max = info["scene"].r_max
    x0, x1 = map(float, runs.subgroups(info["files"][0], runs.CT)[region]["x"])
    return x0 > r_max and x1 < info["box"][0] - r_max


def wall_hits(data, nums):
    """Claim 'wall_hits', read where the intervals' tail lies: the cut-off front/back-wall
    intervals of spheres in 2D over [3, 30] times their own mean (RELATIVE)."""
    run = "spheres2d_poly15"
    _, region = glass_region(data, run)
    if region is None or not side_wall_free(data, run, region):
        return result(NOT_RUN, "no glass region clear of the side walls")
    e = runs.edges(data, run, "tau_log_edges")
    je = runs.edges(data, run, "impulse_edges")
    tail, _, how = cc.tail_start(je, runs.counts(data, run, region, "wall_impulse_counts"))
    stored = cc.stored_cutoff(data, run, float(je[tail[0]])) if tail else None
    if stored is None:
        return result(NOT_RUN, "no wall-hit impulse tail or stored cut-off")
    cb = wall_cutoff_stack(data, run, region, stored[0])
    ub = cc.block_stack(data, run, region, "wall_tau_counts")
    mean = cc.mean_tau(e, cb)
    lo, hi = RELATIVE[0] * mean, RELATIVE[1] * mean
    sel = (e[:-1] >= lo * (1 - 1e-9)) & (e[1:] <= hi * (1 + 1e-9))
    n_in = int(cb.sum(axis=0)[sel].sum())
    win = cc.window_or_fit(e, cb, TAU_WINDOW)
    text = (
        f"{region}: J_c = {stored[1]:.2g} ({how}); mean interval {mean:.2g} (uncut "
        f"{cc.mean_tau(e, ub):.2g}) against the window's top {TAU_WINDOW[1]:g}; over "
        f"[{lo:.2g}, {hi:.2g}]: {n_in} intervals"
    )
    if n_in < MIN_TAIL:
        info = runs.info(data, run)
        t = info["scene"]
        length = t.duration * MIN_TAIL / max(n_in, 1)
        mins = run_minutes(data, run) * (t.warmup + length) / (t.warmup + t.duration)
        return result(
            UNRESOLVED,
            text + f" (fewer than {MIN_TAIL}); would resolve: {run}, "
            f"{info['seeds']} seeds of about {length:.0f} "
            f"time units, about {mins:.0f} min each by the committed timing; the "
            f"window gives {pm(win['alpha'], win['alpha_err'])} (beside)",
            n_tail=n_in,
            mean_tau=mean,
        )
    (a, err), _ = relative_alpha(e, cb)
    v = tail_verdict(a, err, CUTOFF_WALL)
    return result(
        v,
        text + f", alpha {pm(a, err)}; the window gives "
        f"{pm(win['alpha'], win['alpha_err'])} (beside)",
        alpha=(a, err),
        n_tail=n_in,
        mean_tau=mean,
    )


COMMITTED = dict(
    geometries=geometries,
    polydispersity=polydispersity,
    location=location,
    distance=distance,
    crystal=crystal,
    impulses=impulses,
    anisotropy=anisotropy,
    kurtosis=kurtosis,
    pressure=pressure,
    wall_hits=wall_hits,
)
