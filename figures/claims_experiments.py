"""The claims of figures/claims.py that need runs of their own: the experiments of
`snakemake --cores 2 claims` (variants of config/config.yaml, reduced into
paper/data/claims/<variant>/), each compared with the committed run it differs from; and the bond
order of every run (figures/order.py). One function per claim, (data, nums) -> result.
"""
import math
import os

import numpy as np

from figures import checks_profiles as cp
from figures import order as bond_order
from figures import runs
from figures.claims_committed import polydispersity as poly_committed
from figures.claims_committed import region_bands
from figures.claims_rules import (
    ALPHA_CRYSTAL,
    CONTRADICTED,
    CRYSTAL_PHI_3D,
    DISORDERED,
    NOT_RUN,
    ORDER,
    ORDER_HALF,
    ORDERED,
    SUPPORTED,
    UNRESOLVED,
    cc,
    combine,
    equal,
    narrow_3d,
    one_seed,
    pm,
    result,
    tail_verdict,
    threshold,
    window,
)
from figures.analysis.errors import Measured
from figures.checks_collisions import glass_region
from figures.published import ALPHA_GLASS

MU = ("claim_mu05", "claim_mu07", "claim_mu09")  # constant mu: read from each run's scene


def variant_dir(data, variant):
    return os.path.join(data, "claims", variant)


def has(d, run):
    return bool(runs.seed_files(d, run)) if os.path.isdir(d) else False


def glass_alpha(d, run):
    """(alpha, err) over TAU_WINDOW in the region nearest the middle of the run's glass."""
    _, region = glass_region(d, run)
    return window(d, run, region) if region else Measured()


def variant_mu(data, variant, run="spheres2d_poly15"):
    """The constant mu of a variant's run, from its stored scene (nan when not yet run)."""
    info = runs.info(variant_dir(data, variant), run)
    return info["scene"].mu if info else math.nan


BASELINE = "claim_eq2tc"  # Eq. 2 with the TC model at the mu variants' tc and length


def restitution(data, nums):
    """Claim 'restitution': constant mu = 0.5, 0.7, 0.9 against Eq. 2 run like them (TC model,
    750 time units), seed 1 of each; the committed Eq. 2 runs (no TC, 1500) beside."""
    run = "spheres2d_poly15"
    committed = glass_alpha(data, run)
    bd = variant_dir(data, BASELINE)
    if not has(bd, run):
        return result(NOT_RUN, f"{BASELINE} not yet run; committed Eq. 2 {pm(*committed)}")
    with one_seed(bd, run) as b:
        base = glass_alpha(b, run)
    parts, texts, detail = [], [f"seed 1: Eq. 2 with TC {pm(*base)}"], {}
    for v in MU:
        d = variant_dir(data, v)
        with one_seed(d, run) as s1:
            if not has(s1, run):
                parts.append(NOT_RUN)
                texts.append(f"{v} not yet run")
                continue
            a = glass_alpha(s1, run)
        mu = variant_mu(data, v, run)
        detail[mu] = a
        parts.append(SUPPORTED if equal(*a, *base) else CONTRADICTED)
        texts.append(
            f"mu = {mu} {pm(*a)} (diff {a.value - base.value:+.2f}, bound "
            f"{threshold(a.err, base.err):.2f})"
        )
    texts.append(f"beside: committed Eq. 2 (no TC, 1500 time units, 2 seeds) {pm(*committed)}")
    return result(
        combine(parts), "; ".join(texts), alpha_eq2=base, alpha_mu=detail, alpha_committed=committed
    )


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
        texts.append(
            f"(a) {g}: 7.5% {pm(*a)}, 15% {pm(*base)} (bound " f"{threshold(a.err, base.err):.2f})"
        )
    return result(combine(parts), "; ".join(texts))


def reading(d, run):
    """Glass alpha, glass phi, column top (a) and ordered fraction of the glass of one run."""
    prof, _ = glass_region(d, run)
    top = column_top(prof) if prof is not None else math.nan
    glass = glass_order(d, run)
    return dict(
        alpha=glass_alpha(d, run),
        phi=cp.phi_glass(prof)[0] if prof is not None else math.nan,
        top=top,
        ordered=glass,
    )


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
    dist = {k: abs(r["alpha"].value - centre) / half for k, r in (("ours", ours), ("std", other))}
    if equal(*ours["alpha"], *other["alpha"]):
        v = UNRESOLVED
    else:
        v = SUPPORTED if dist["ours"] < dist["std"] else CONTRADICTED
    text = "; ".join(
        f"{name}: alpha {pm(*r['alpha'])} ({dist[k]:.0f} tolerances from 2.81), phi "
        f"{r['phi']:.3f}, column top {r['top']:.0f}a, ordered {r['ordered'][0]:.2f}"
        for k, name, r in (("ours", "a(1 +- 0.15)", ours), ("std", "std 15%", other))
    )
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
    return {k: (float(np.nanmean([f for f, _ in v])), sum(n for _, n in v)) for k, v in out.items()}


def glass_order(d, run):
    """(mean ordered fraction over the glass regions, number of regions)."""
    o = region_order(d, run)
    if not o:
        return math.nan, 0
    return float(np.mean([f for f, _ in o.values()])), len(o)


# (claim variant or None for the committed runs, run) of the claims 'order' and 'states'
ORDER_RUNS = [
    (None, r)
    for r in (
        "disks_mono",
        "disks_poly15",
        "spheres2d_poly15",
        "spheres3d_mono",
        "spheres3d_poly01",
        "spheres3d_poly15",
    )
] + [
    ("claim_poly075", "disks_poly15"),
    ("claim_poly075", "spheres2d_poly15"),
    ("claim_poly26", "disks_poly15"),
    ("claim_eq2tc", "spheres2d_poly15"),
    ("claim_mu05", "spheres2d_poly15"),
    ("claim_mu07", "spheres2d_poly15"),
    ("claim_mu09", "spheres2d_poly15"),
    ("claim_width08", "spheres3d_poly15"),
    ("claim_width24", "spheres3d_poly15"),
    ("claim_width32", "spheres3d_poly15"),
]


def tail_alpha(d, run, regions):
    """(mean, rms error) of the KS-chosen tail exponents of `regions` (NaN where unfitted)."""
    fits = [cc.tau_power_law(d, run, k) for k in regions]
    fits = [f for f in fits if f]
    if not fits:
        return math.nan, math.nan
    return (
        float(np.mean([f["alpha"] for f in fits])),
        float(np.sqrt(np.mean([f["alpha_err"] ** 2 for f in fits]))),
    )


def order_one(d, run):
    """(verdict, text, detail) of the claim 'order' in one run, read on the tails."""
    o = region_order(d, run)
    if o is None:
        return NOT_RUN, f"{run}: no snapshot", None
    glass = float(np.mean([f for f, _ in o.values()])) if o else math.nan
    text = f"{run}: glass ordered {glass:.2f}"
    info = runs.info(d, run)
    if narrow_3d(run, info):
        return UNRESOLVED, text + f" ({info['box'][0]:g}a wide: order the walls')", o
    ordered = [k for k in o if o[k][0] > ORDERED]
    disordered = [k for k in o if o[k][0] < DISORDERED]
    if not ordered:
        return UNRESOLVED, text + " (no ordered region)", o
    a = tail_alpha(d, run, ordered)
    v = tail_verdict(*a)
    text += f"; ordered regions ({', '.join(ordered)}) KS tail {pm(*a)}"
    if v != SUPPORTED:
        return v, text, o
    if not disordered:
        return UNRESOLVED, text + " (no disordered region)", o
    b = tail_alpha(d, run, disordered)
    text += f", disordered ({', '.join(disordered)}) {pm(*b)}"
    return (CONTRADICTED if equal(*a, *b) else SUPPORTED), text, o


def order(data, nums):
    """Claim 'order': per run, the tail exponent where the grains are ordered against the crystal
    tolerance and against where they are not."""
    parts, texts, detail = [], [], {}
    for variant, run in ORDER_RUNS:
        d = variant_dir(data, variant) if variant else data
        if variant and not has(d, run):
            continue
        v, text, o = order_one(d, run)
        parts.append(v)
        texts.append(f"{variant}: {text}" if variant else text)
        detail[f"{variant}/{run}" if variant else run] = o
    return result(
        combine(parts), "; ".join(texts), regions=detail, tolerance=ALPHA_CRYSTAL["tolerance"]
    )


def is_crystal(d, run, frac):
    """Ordered glass; in 3D also above CRYSTAL_PHI_3D in a chute not narrow (narrow_3d)."""
    if not frac > ORDERED:
        return False
    if not run.startswith("spheres3d"):
        return True
    prof = cp.profile(d, run)
    return cp.phi_bulk_min(prof) > CRYSTAL_PHI_3D and not narrow_3d(run, runs.info(d, run))


def states(data, nums):
    """Claim 'states': the fluid exponential, and in one geometry a disordered glass and a
    crystal (bond order) whose KS tails differ; not resolved where no geometry has both."""
    fluid = nums["checks"].get("fluid_exponential") or {}
    if not fluid.get("measured"):
        return result(NOT_RUN, "not measured")
    found = {}
    for variant, run in ORDER_RUNS:
        d = variant_dir(data, variant) if variant else data
        if variant and not has(d, run):
            continue
        frac, _ = glass_order(d, run)
        g = run.split("_")[0]
        kind = (
            "glass"
            if frac < DISORDERED and "mono" not in run
            else "crystal"
            if is_crystal(d, run, frac)
            else None
        )
        low = found.setdefault(g, {}).get("least")
        if low is None or frac < low[1]:
            found[g]["least"] = (f"{variant + '/' if variant else ''}{run}", frac)
        if kind:
            found[g].setdefault(kind, (d, run))
    text = [f"fluid: exponential preferred = {bool(fluid.get('pass'))}"]
    parts = [] if fluid.get("pass") else [CONTRADICTED]
    for g, f in found.items():
        text.append(
            f"{g}: least ordered glass {f['least'][0]} ({f['least'][1]:.2f})"
            + ("" if "crystal" in f else ", no crystal")
        )
        if "glass" in f and "crystal" in f:
            a, b = (
                tail_alpha(dd, r, [glass_region(dd, r)[1]]) for dd, r in (f["glass"], f["crystal"])
            )
            parts.append(CONTRADICTED if equal(*a, *b) else SUPPORTED)
            text[-1] += f"; KS tails glass {pm(*a)}, crystal {pm(*b)}"
    return result(combine(parts or [UNRESOLVED]), "; ".join(text), geometries=found)


EXPERIMENTS = dict(
    restitution=restitution,
    polydispersity=polydispersity,
    poly_reading=poly_reading,
    order=order,
    states=states,
)
