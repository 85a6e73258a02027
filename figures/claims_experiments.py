"""The claims of figures/claims.py that need runs of their own: the experiments of
`snakemake --cores 2 claims` (variants of config/config.yaml, reduced into
paper/data/claims/<variant>/), each compared with the committed run it differs from; and the bond
order of every run (figures/order.py). One function per claim, (data, nums) -> result.
"""
import math
import os

import numpy as np

import checks_profiles as cp
import order as bond_order
import runs
from claims_committed import polydispersity as poly_committed
from claims_committed import region_bands
from claims_rules import (ALPHA_CRYSTAL, CONTRADICTED, DISORDERED, NOT_RUN, ORDER, ORDER_HALF,
                          ORDERED, SUPPORTED, UNRESOLVED, combine, equal, glass_region,
                          in_crystal_tolerance, pm, result, threshold, window)
from published import ALPHA_GLASS

MU = {"claim_mu05": 0.5, "claim_mu07": 0.7, "claim_mu09": 0.9}


def variant_dir(data, variant):
    return os.path.join(data, "claims", variant)


def has(d, run):
    return bool(runs.seed_files(d, run)) if os.path.isdir(d) else False


def glass_alpha(d, run):
    """(alpha, err) over TAU_WINDOW in the region nearest the middle of the run's glass."""
    _, region = glass_region(d, run)
    return window(d, run, region) if region else (math.nan, math.nan)


def restitution(data, nums):
    """Claim 'restitution': constant mu = 0.5, 0.7, 0.9 against Eq. 2 (spheres in 2D)."""
    run = "spheres2d_poly15"
    base = glass_alpha(data, run)
    parts, texts, detail = [], [f"Eq. 2 {pm(*base)}"], {}
    for v, mu in MU.items():
        d = variant_dir(data, v)
        if not has(d, run):
            parts.append(NOT_RUN)
            texts.append(f"mu = {mu} not yet run")
            continue
        a = glass_alpha(d, run)
        detail[mu] = a
        parts.append(SUPPORTED if equal(*a, *base) else CONTRADICTED)
        texts.append(f"mu = {mu} {pm(*a)} (diff {a[0] - base[0]:+.2f}, bound "
                     f"{threshold(a[1], base[1]):.2f})")
    return result(combine(parts), "; ".join(texts), alpha_eq2=base, alpha_mu=detail)


def polydispersity(data, nums):
    """Claim 'polydispersity': (a) 7.5% against 15% in both 2D geometries; (b) as committed."""
    b = poly_committed(data, nums)
    parts, texts = [b["verdict"]], [b["result"].replace("; (a) not yet run", "")]
    for g in ("disks", "spheres2d"):
        run, d = f"{g}_poly15", variant_dir(data, "claim_poly075")
        if not has(d, run):
            parts.append(NOT_RUN)
            texts.append(f"(a) {g} not yet run")
            continue
        a, base = glass_alpha(d, run), glass_alpha(data, run)
        parts.append(SUPPORTED if equal(*a, *base) else CONTRADICTED)
        texts.append(f"(a) {g}: 7.5% {pm(*a)}, 15% {pm(*base)} (bound "
                     f"{threshold(a[1], base[1]):.2f})")
    return result(combine(parts), "; ".join(texts))


def reading(d, run):
    """Glass alpha, glass phi, column top (a) and ordered fraction of the glass of one run."""
    prof, _ = glass_region(d, run)
    top = column_top(prof) if prof is not None else math.nan
    glass = glass_order(d, run)
    return dict(alpha=glass_alpha(d, run), phi=cp.phi_glass(prof)[0] if prof is not None else
                math.nan, top=top, ordered=glass)


def column_top(prof):
    """Height (a) of the highest slab with phi above half the glass's: the top of the column."""
    phi = np.nanmean(np.atleast_2d(prof["phi"]), axis=0)
    y = prof["y"][0]
    g = cp.phi_glass(prof)[0]
    above = np.nonzero(phi > 0.5 * g)[0] if math.isfinite(g) else []
    return float(y[above[-1]]) if len(above) else math.nan


def poly_reading(data, nums):
    """Claim 'poly_reading': radii uniform in a(1 +- 0.15) against a std/mean of 15% (uniform in
    a(1 +- 0.26)), disks: whose glass alpha lies nearer the published 2.81 (in tolerances)."""
    run, d = "disks_poly15", variant_dir(data, "claim_poly26")
    if not has(d, run):
        return result(NOT_RUN, "")
    ours, other = reading(data, run), reading(d, run)
    centre = 0.5 * sum(ALPHA_GLASS["tolerance"])
    half = 0.5 * (ALPHA_GLASS["tolerance"][1] - ALPHA_GLASS["tolerance"][0])
    dist = {k: abs(r["alpha"][0] - centre) / half for k, r in (("ours", ours), ("std", other))}
    if equal(*ours["alpha"], *other["alpha"]):
        v = UNRESOLVED
    else:
        v = SUPPORTED if dist["ours"] < dist["std"] else CONTRADICTED
    text = "; ".join(
        f"{name}: alpha {pm(*r['alpha'])} ({dist[k]:.0f} tolerances from 2.81), phi "
        f"{r['phi']:.3f}, column top {r['top']:.0f}a, ordered {r['ordered'][0]:.2f}"
        for k, name, r in (("ours", "a(1 +- 0.15)", ours), ("std", "std 15%", other)))
    return result(v, text, ours=ours, std=other)


def region_order(d, run):
    """{region: (ordered fraction over seeds, grains counted)} for the regions inside the glass;
    None without a snapshot."""
    prof = cp.profile(d, run)
    if prof is None:
        return None
    y0, y1 = cp.glass_y(prof)
    bands = region_bands(d, run)
    inside = [r for r, (a, b) in bands.items() if y0 <= a and b <= y1]
    out = {r: [] for r in inside}
    for path in runs.seed_files(d, run):
        got = bond_order.ordered(path, ORDER)
        if got is None:
            return None
        r, mask = got
        centres = bond_order.region_centres(path)
        for k in inside:
            out[k].append(bond_order.fraction_near(r, mask, centres[k], ORDER_HALF))
    return {k: (float(np.nanmean([f for f, _ in v])), sum(n for _, n in v))
            for k, v in out.items()}


def glass_order(d, run):
    """(mean ordered fraction over the glass regions, number of regions)."""
    o = region_order(d, run)
    if not o:
        return math.nan, 0
    return float(np.mean([f for f, _ in o.values()])), len(o)


# (claim variant or None for the committed runs, run) of the claim 'order': every glass reported
ORDER_RUNS = [(None, r) for r in ("disks_mono", "disks_poly15", "spheres2d_poly15",
                                  "spheres3d_mono", "spheres3d_poly01", "spheres3d_poly15")] + [
    ("claim_poly075", "disks_poly15"), ("claim_poly075", "spheres2d_poly15"),
    ("claim_poly26", "disks_poly15"), ("claim_mu05", "spheres2d_poly15"),
    ("claim_mu07", "spheres2d_poly15"), ("claim_mu09", "spheres2d_poly15"),
    ("claim_width08", "spheres3d_poly15"), ("claim_width24", "spheres3d_poly15"),
    ("claim_width32", "spheres3d_poly15")]


def order_one(d, run):
    """(verdict, text, detail) of the claim 'order' in one run."""
    o = region_order(d, run)
    if o is None:
        return NOT_RUN, f"{run}: no snapshot", None
    al = {k: window(d, run, k) for k in o}
    ordered = [k for k in o if o[k][0] > ORDERED and math.isfinite(al[k][0])]
    disordered = [k for k in o if o[k][0] < DISORDERED and math.isfinite(al[k][0])]
    mean_of = lambda ks: (float(np.mean([al[k][0] for k in ks])),  # noqa: E731
                          float(np.sqrt(np.mean([al[k][1] ** 2 for k in ks]))))
    glass = float(np.mean([f for f, _ in o.values()])) if o else math.nan
    text = f"{run}: glass ordered {glass:.2f}"
    if not ordered:
        return UNRESOLVED, text + " (no ordered region)", o
    a = mean_of(ordered)
    text += f"; ordered regions ({', '.join(ordered)}) alpha {pm(*a)}"
    if not in_crystal_tolerance(a[0]):
        return CONTRADICTED, text, o
    if not disordered:
        return UNRESOLVED, text + " (no disordered region)", o
    b = mean_of(disordered)
    text += f", disordered ({', '.join(disordered)}) {pm(*b)}"
    return (CONTRADICTED if equal(*a, *b) else SUPPORTED), text, o


def order(data, nums):
    """Claim 'order': per run, alpha where the grains are ordered against where they are not."""
    parts, texts, detail = [], [], {}
    for variant, run in ORDER_RUNS:
        d = variant_dir(data, variant) if variant else data
        if variant and not has(d, run):
            continue
        v, text, o = order_one(d, run)
        parts.append(v)
        texts.append(f"{variant}: {text}" if variant else text)
        detail[f"{variant}/{run}" if variant else run] = o
    return result(combine(parts), "; ".join(texts), regions=detail,
                  tolerance=ALPHA_CRYSTAL["tolerance"])


EXPERIMENTS = dict(restitution=restitution, polydispersity=polydispersity,
                   poly_reading=poly_reading, order=order)
