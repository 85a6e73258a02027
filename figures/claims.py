"""Every claim of the paper as a controlled experiment: the claim, the runs and measurement that
test it, a decision rule fixed before the value was computed, the measured result and a verdict.

    /usr/bin/python3 figures/claims.py --out paper/generated [--committed results/committed/numbers]

writes claims_table.tex. Claims the committed long runs (paper/data/) can answer are measured
there with the measurement functions of checks_collisions.py / checks_profiles.py (and the
published checks of measure.py, read from --committed or measured again); the others name the
runs that would test them, as `--set` overrides of a scene of sim/scenes/paper/ with seeds.

Verdicts: supported, contradicted, not resolved at this size (the committed runs cannot decide:
e.g. the column did not reach the state the claim is about), not yet run.
Shared rules:
  equal(a, b):  |a - b| <= max(SIGMAS * sqrt(err_a^2 + err_b^2), RESOLUTION)
  differ(a, b): |a - b| >  max(SIGMAS * sqrt(err_a^2 + err_b^2), RESOLUTION)
RESOLUTION = 0.12 is twice the paper's error bar on alpha (2.81 +- 0.06): two exponents the
paper could not tell apart count as equal even when our errors are smaller.
A claim of several parts: contradicted if a part is, else not resolved if a part is, else
supported if a part is (the parts not yet run named), else not yet run.
"""
import argparse
import math
import os
import sys

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import checks_collisions as cc  # noqa: E402
import checks_profiles as cp  # noqa: E402
import runs  # noqa: E402
from analysis import running  # noqa: E402
from published import ALPHA_CRYSTAL, TAU_WINDOW  # noqa: E402

SIGMAS = 3.0
RESOLUTION = 0.12
ISOTROPIC = (0.8, 1.25)   # A = dv_y^2 / mean(dv_x^2, dv_z^2) within 25% of 1: "nearly isotropic"
MAXWELL_KURTOSIS = 3.0    # <c^4>/<c^2>^2 of a Gaussian component
KURTOSIS_RESOLUTION = 0.3  # |K - 3| above a tenth of 3: "not Maxwellian"
CRYSTAL_PHI_3D = 0.64     # published phi_bulk_poly01: a 3D column above random close packing
CUTOFF_WALL = (1.4, 1.6)  # published alpha_cutoff tolerance on the experiment's 1.5
RELATIVE = (3.0, 30.0)    # window [3, 30] <x> of a histogram, in units of its own mean
GEOMETRIES = ("disks", "spheres2d", "spheres3d")
SUPPORTED, CONTRADICTED = "supported", "contradicted"
UNRESOLVED, NOT_RUN = "not resolved at this size", "not yet run"
SEEDS = "seeds 1, 2"
# Bond order from a run's final state. 2D (disks; spheres in 2D projected on x-y): psi_6 =
# |<exp(6 i theta_ij)>_j| over neighbours |r_ij| < NEIGHBOUR (R_i + R_j); ordered if psi_6 > 0.7.
# 3D: q_6m(i) over the same neighbours; a bond i-j is solid if the normalised q_6(i).q_6(j)* >
# 0.7; a grain is ordered with at least 8 solid bonds (ten Wolde, Ruiz-Montero and Frenkel).
ORDER = dict(neighbour=1.3, psi6=0.7, bond=0.7, solid_bonds=8)
ORDER_HALF = 5.0           # a: half-side of the square (cube) about a region's centre
ORDERED, DISORDERED = 0.5, 0.2  # ordered fraction of a region: ordered above, disordered below
# The size study (figures/size_study.py): the 3D chute of spheres3d_poly15 at widths 8a, 16a
# (committed), 24a and 32a. Each number q is fitted as q(W) = q_inf + c / W (weighted least
# squares; a width with one seed takes the largest seed error of that number at any width); the
# table gives q at each width, the fit at 32a with its error, and per deviation: "reproduced at
# 32a" if the 32a value lies in the published tolerance, else "shrinks" if c moves q toward the
# tolerance as W grows with |c| > 2 err_c, "grows" if away with |c| > 2 err_c, else "flat".
SIZE_NUMBERS = ("freefall_accel", "wall_weight", "wall_weight_local", "phi_glass_poly15",
                "alpha_window_spheres3d", "alpha_glass_spheres3d", "fluid_layer")
SIZE_WIDTHS = (8.0, 16.0, 24.0, 32.0)

CLAIMS = {
    "restitution": dict(
        claim="N(tau) in the glass has the same power law for any restitution below 1, constant "
              "or velocity-dependent (Eq. 2)",
        runs=[("spheres2d_poly15 --set restitution.law=constant --set restitution.mu=M for "
               f"M = 0.5, 0.7, 0.9, {SEEDS}", 6)],
        rule="alpha over TAU_WINDOW in the glass region equal (shared rule) to the committed "
             "Eq. 2 runs for every mu"),
    "geometries": dict(
        claim="the glass exponent is the same in the three geometries",
        experiment="disks_poly15, spheres2d_poly15, spheres3d_poly15 (2 seeds each): alpha over "
                   "TAU_WINDOW in the glass region (the published alpha_window checks)",
        rule="every pair of geometries equal (shared rule); KS-chosen tails recorded beside"),
    "polydispersity": dict(
        claim="7.5% polydispersity gives the power laws of 15%; 1% differs from monodisperse",
        experiment="(b) spheres3d_poly01 against spheres3d_mono (8a x 8a, 1 seed): alpha over "
                   "TAU_WINDOW in each glass region",
        runs=[(f"{g}_poly15 --set grains.polydispersity=0.075, {SEEDS}", 2)
              for g in ("disks", "spheres2d")],
        rule="(a) alpha equal (shared rule) to the 15% runs; (b) supported if the two differ; "
             "if they do not and the monodisperse column did not crystallize (smallest bulk "
             "phi <= CRYSTAL_PHI_3D), not resolved at this size; else contradicted"),
    "location": dict(
        claim="where in the glass the region lies does not change N(tau)",
        experiment="the 15% runs of the three geometries: alpha over TAU_WINDOW in every "
                   "collision-time region whose height band lies inside the detected glass",
        rule="in each geometry every pair of regions equal (shared rule; errors from time "
             "blocks); supported if all three geometries pass"),
    "distance": dict(
        claim="the distance between consecutive collisions has the power law of tau",
        experiment="the 15% runs, glass region: distance_counts (centre displacement between a "
                   "grain's consecutive collisions) against tau_log_counts, each fitted over "
                   "[3, 30] times its own mean (the fixed tau window has no distance analogue)",
        rule="in each geometry the two exponents equal (shared rule); supported if all three "
             "pass; KS-chosen tails recorded beside"),
    "order": dict(
        claim="where the grains crystallized N(tau) has alpha = 4; a glass is disordered",
        experiment="the final state of every run with collision-time regions: bond order per "
                   "grain (ORDER), the ordered fraction of the grains within ORDER_HALF of each "
                   "region's centre, and alpha over TAU_WINDOW in the ordered regions (ordered "
                   "fraction > 0.5) and in the disordered ones (< 0.2) of the same run",
        rule="per run: supported if its ordered regions' alpha lie in the published crystal "
             "tolerance and differ (shared rule) from its disordered regions', contradicted if "
             "they lie outside it, not resolved where a run has no ordered or no disordered "
             "region; the ordered fraction of the glass of each reported glass recorded beside"),
    "crystal": dict(
        claim="monodisperse grains crystallize and give alpha = 4",
        experiment="disks_mono, spheres3d_mono (1 seed): the published crystal checks (alpha "
                   "over TAU_WINDOW and the KS-chosen tail), smallest bulk phi in 3D",
        runs=[(f"spheres2d_mono, {SEEDS}", 2)],
        rule="per geometry: in 3D, not resolved at this size if the column did not crystallize "
             "(smallest bulk phi <= CRYSTAL_PHI_3D); supported if both readings lie in the "
             f"published crystal tolerance {ALPHA_CRYSTAL['tolerance']}, contradicted if both "
             "lie outside, not resolved if the readings disagree (a curved N(tau))"),
    "states": dict(
        claim="N(tau) tells a fluid (exponential), a crystal (alpha = 4) and a glass (2.8) apart",
        experiment="fluid region of spheres3d_poly15 (published fluid_exponential); glass "
                   "disks_poly15 against crystal disks_mono, alpha over TAU_WINDOW",
        rule="supported if the fluid check passes and glass and crystal alphas differ (shared "
             "rule); contradicted otherwise; KS-chosen tails recorded beside"),
    "impulses": dict(
        claim="P(|J|) turns up at low |J| in the jammed state; the fluid too has an exponential "
              "tail",
        experiment="(a) the published impulse_shape check (spheres2d_poly15, glass); (b) "
                   "impulse_tail in the fluid region of spheres3d_poly15 and spheres2d_poly15",
        rule="(a) the published rule (beta > 0 below a tenth of the mode, exponential tail "
             "preferred); (b) the tail start found by the KS test (not the KS minimum) and "
             "Vuong's test preferring the exponential, in both runs"),
    "anisotropy": dict(
        claim="velocity fluctuations are anisotropic in the glass and in free fall, nearly "
              "isotropic in the fluid",
        experiment="spheres3d_poly15 (2 seeds): A = dv_y^2 / mean(dv_x^2, dv_z^2) of the slab "
                   "profiles, averaged over the glass, the fluid layer and the falling slabs",
        rule=f"fluid: A inside {ISOTROPIC}; glass and free fall: A outside it by more than "
             "SIGMAS seed errors (by any amount when one seed gives no error); supported if "
             "all three hold"),
    "kurtosis": dict(
        claim="the velocity distribution is not Maxwellian (kurtosis)",
        experiment="spheres3d_poly15 (2 seeds): kurtosis_vy of the slab profiles (about the "
                   "slab's mean, so the x-profile of v_y adds to it), averaged over the glass",
        rule="supported if |K - 3| > max(SIGMAS seed errors, KURTOSIS_RESOLUTION) in the "
             "glass; the fluid recorded beside"),
    "pressure": dict(
        claim="the pressure approaches Donev's form D n kT / (1 - phi/phi_c) near jamming",
        experiment="spheres3d_poly15: the published pressure_jamming check",
        rule="the published tolerance (0.8, 1.2) on the ratio"),
    "poly_reading": dict(
        claim="'15% polydispersity' is the half-width of a uniform radius distribution (our "
              "reading; std/mean = 0.087)",
        runs=[(f"{g}_poly15 --set grains.polydispersity=0.26, {SEEDS} (std/mean = 0.15)", 2)
              for g in ("disks", "spheres2d")],
        rule="the reading whose glass alpha over TAU_WINDOW and glass phi lie nearer the "
             "published values (in units of their tolerances)"),
    "wall_hits": dict(
        claim="the wall-hit intervals, the analogue of the experiment's transducer, give "
              "alpha = 1.5 above an impulse cut-off",
        experiment="spheres2d_poly15 (2 seeds), glass region (mid-width: its grains reach no "
                   "side wall, so every wall hit is on the front/back walls): wall_tau_counts "
                   "and wall_cutoff_tau_counts at the stored cut-off nearest the start of the "
                   "exponential tail of the wall-hit P(|J|) (published IMPULSE_CUTOFF_RULE)",
        rule=f"supported if alpha of the cut-off wall intervals over TAU_WINDOW lies in "
             f"{CUTOFF_WALL} (the published 1.5 tolerance), else contradicted; the uncut "
             "intervals and the KS-chosen tails recorded beside"),
}


def threshold(ea, eb):
    """The shared rule's bound on |a - b|."""
    s = math.sqrt(ea ** 2 + eb ** 2) if all(map(math.isfinite, (ea, eb))) else 0.0
    return max(SIGMAS * s, RESOLUTION)


def equal(a, ea, b, eb):
    return abs(a - b) <= threshold(ea, eb)


def combine(parts):
    """The verdict of a claim of several parts (module docstring)."""
    for v in (CONTRADICTED, UNRESOLVED, SUPPORTED):
        if v in parts:
            return v
    return NOT_RUN


# --- the published checks on paper/data (measure.py), read from numbers.json or measured ---

def committed_numbers(data, numbers_dir=None, figs=("fig1", "fig4", "fig5")):
    """{checks, fits, glass_region, fluid_region} of measure.py's figures on `data`: from
    numbers_dir/<fig>.json when given, else measured again."""
    import json
    import measure
    out = dict(checks={}, fits={}, glass_region={}, fluid_region={})
    for fig in figs:
        if numbers_dir:
            nums = runs.numbers(os.path.join(numbers_dir, f"{fig}.json"))
        else:
            n = measure.Numbers("long")
            measure.FIGURES[fig](data, n)
            nums = json.loads(json.dumps(measure.clean(n.out)))
        for k in out:
            out[k].update(nums.get(k, {}))
    return out


def check(nums, key):
    """(value, err) of a published check, NaN where not measured."""
    c = nums["checks"].get(key) or {}
    v, e = c.get("value"), c.get("err")
    return (float(v) if v is not None else math.nan), (float(e) if e is not None else math.nan)


def pm(v, e, digits=2):
    """'v +- e' (e omitted when not finite)."""
    if not math.isfinite(v):
        return "not measured"
    return f"{v:.{digits}f} +- {e:.{digits}f}" if math.isfinite(e) else f"{v:.{digits}f}"


def result(verdict, text, **values):
    return dict(verdict=verdict, result=text, **values)


# --- claims answered from the committed runs ---

def geometries(data, nums):
    """Claim 'geometries': the three window exponents, every pair equal."""
    a = {g: check(nums, f"alpha_window_{g}") for g in GEOMETRIES}
    ks = {g: check(nums, f"alpha_glass_{g}") for g in GEOMETRIES}
    if not all(math.isfinite(v) for v, _ in a.values()):
        return result(NOT_RUN, "not measured")
    pairs = [(g, h) for i, g in enumerate(GEOMETRIES) for h in GEOMETRIES[i + 1:]]
    ok = all(equal(*a[g], *a[h]) for g, h in pairs)
    spread = max(v for v, _ in a.values()) - min(v for v, _ in a.values())
    text = ("; ".join(f"{g} {pm(*a[g])}" for g in GEOMETRIES) + f" (spread {spread:.2f}); "
            "KS tails " + ", ".join(pm(*ks[g]) for g in GEOMETRIES))
    return result(SUPPORTED if ok else CONTRADICTED, text, alpha={g: a[g] for g in GEOMETRIES},
                  spread=spread)


def window(d, run, region):
    """(alpha, err) over TAU_WINDOW in one region (cc.tau_window), NaN if it cannot be fitted."""
    w = cc.tau_window(d, run, region, TAU_WINDOW) if region else None
    return (w["alpha"], w["alpha_err"]) if w else (math.nan, math.nan)


def glass_region(d, run):
    """(profile, region nearest the middle of the glass) as measure.py chooses them."""
    prof = cp.profile(d, run)
    if prof is None:
        return None, None
    y = cp.glass_y(prof)
    return prof, (cc.region_near(d, run, 0.5 * (y[0] + y[1])) if math.isfinite(y[0]) else None)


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
    text = (f"(b) alpha 1% {pm(*a)}, mono {pm(*b)} (|diff| {abs(a[0] - b[0]):.2f}, bound "
            f"{threshold(a[1], b[1]):.2f}); mono smallest bulk phi {phi_mono:.3f}; (a) not yet run")
    return result(combine([v, NOT_RUN]), text, alpha_poly01=a, alpha_mono=b, phi_mono=phi_mono)


def region_bands(d, run):
    """{region: (y0, y1)} of a run's collision-time regions."""
    with h5py.File(runs.seed_files(d, run)[0], "r") as f:
        return {k: tuple(map(float, g.attrs["y"])) for k, g in f[runs.CT].items()
                if isinstance(g, h5py.Group)}


def location_one(d, run):
    """Window alphas of every region inside the glass of one run: ({region: (a, err)}, ok)."""
    prof = cp.profile(d, run)
    if prof is None:
        return {}, None
    y0, y1 = cp.glass_y(prof)
    bands = region_bands(d, run)
    inside = sorted((r for r, (a, b) in bands.items() if y0 <= a and b <= y1),
                    key=lambda r: bands[r][0])
    al = {r: window(d, run, r) for r in inside}
    al = {r: v for r, v in al.items() if math.isfinite(v[0])}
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
        lo, hi = min(al, key=lambda r: al[r][0]), max(al, key=lambda r: al[r][0])
        texts.append(f"{g}: {len(al)} regions, alpha {pm(*al[lo])} ({lo}) to {pm(*al[hi])} "
                     f"({hi})")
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
    for kind, edges_name, counts_name in (("tau", "tau_log_edges", "tau_log_counts"),
                                          ("distance", "distance_edges", "distance_counts")):
        e = runs.edges(d, run, edges_name)
        b = cc.block_stack(d, run, region, counts_name)
        if e is None or b is None:
            return None
        (a, err), mean = relative_alpha(e, b)
        ks = cc.power_law(e, b)
        out[kind] = dict(alpha=a, err=err, mean=mean,
                         ks=(ks["alpha"], ks["alpha_err"]) if ks else (math.nan, math.nan))
    out["equal"] = equal(out["tau"]["alpha"], out["tau"]["err"], out["distance"]["alpha"],
                         out["distance"]["err"])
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
        texts.append(f"{g}: tau {pm(t['alpha'], t['err'])}, distance {pm(x['alpha'], x['err'])}"
                     f" (KS tails {pm(*t['ks'])}, {pm(*x['ks'])})")
    return result(combine(parts), "; ".join(texts), detail=detail)


def in_crystal_tolerance(v):
    lo, hi = ALPHA_CRYSTAL["tolerance"]
    return lo <= v <= hi


def crystal(data, nums):
    """Claim 'crystal': both readings in the crystal tolerance, per geometry; 3D only if the
    column crystallized; monodisperse spheres in 2D not yet run."""
    parts, texts = [NOT_RUN], []
    for g in ("disks", "spheres3d"):
        w, k = check(nums, f"alpha_window_crystal_{g}"), check(nums, f"alpha_crystal_{g}")
        extra = ""
        if g == "spheres3d":
            prof = cp.profile(data, "spheres3d_mono")
            phi = cp.phi_bulk_min(prof) if prof is not None else math.nan
            extra = f", smallest bulk phi {phi:.3f}"
        if not (math.isfinite(w[0]) and math.isfinite(k[0])):
            continue
        inside = [in_crystal_tolerance(w[0]), in_crystal_tolerance(k[0])]
        if g == "spheres3d" and not phi > CRYSTAL_PHI_3D:
            v = UNRESOLVED
        else:
            v = SUPPORTED if all(inside) else CONTRADICTED if not any(inside) else UNRESOLVED
        why = ("no crystal" if g == "spheres3d" and v == UNRESOLVED else
               "readings disagree" if v == UNRESOLVED else v)
        parts.append(v)
        texts.append(f"{g}: window {pm(*w)}, KS tail {pm(*k)}{extra} ({why})")
    texts.append("spheres in 2D not yet run")
    return result(combine(parts), "; ".join(texts))


def states(data, nums):
    """Claim 'states': fluid exponential, and glass and crystal alphas of disks differ."""
    fluid = nums["checks"].get("fluid_exponential") or {}
    g, c = check(nums, "alpha_window_disks"), check(nums, "alpha_window_crystal_disks")
    gk, ck = check(nums, "alpha_glass_disks"), check(nums, "alpha_crystal_disks")
    if not (fluid.get("measured") and math.isfinite(g[0]) and math.isfinite(c[0])):
        return result(NOT_RUN, "not measured")
    ok = bool(fluid.get("pass")) and not equal(*g, *c)
    text = (f"fluid: exponential preferred = {bool(fluid.get('pass'))} (Vuong R "
            f"{fluid['value']:.3g}); disks glass {pm(*g)} vs crystal {pm(*c)} (|diff| "
            f"{abs(g[0] - c[0]):.2f}, bound {threshold(g[1], c[1]):.2f}); KS tails {pm(*gk)} vs "
            f"{pm(*ck)}")
    return result(SUPPORTED if ok else CONTRADICTED, text, glass=g, crystal=c)


def fluid_region(d, run):
    """Collision-time region nearest the centre of the fluid layer (measure.py's rule)."""
    prof = cp.profile(d, run)
    if prof is None:
        return None
    _, span = cp.fluid_layer(prof)
    return cc.region_near(d, run, 0.5 * (span[0] + span[1])) if math.isfinite(span[0]) else None


def impulses(data, nums):
    """Claim 'impulses': (a) the published shape check, (b) exponential tail in the fluid."""
    shape = nums["checks"].get("impulse_shape_spheres2d") or {}
    beta = check(nums, "impulse_shape_spheres2d")
    up = nums["fits"].get("impulse_upturn_spheres2d") or {}
    part_a = (NOT_RUN if not shape.get("measured") else
              SUPPORTED if shape.get("pass") else CONTRADICTED)
    texts = [f"(a) beta {pm(beta[0], up.get('beta_err', math.nan))} below a tenth of the mode "
             f"({'upturn' if beta[0] > 0 else 'no upturn'})"]
    parts_b = []
    for run in ("spheres3d_poly15", "spheres2d_poly15"):
        region = fluid_region(data, run)
        t = cc.impulse_tail(data, run, region) if region else None
        if t is None:
            parts_b.append(NOT_RUN)
            continue
        ok = t["rule"] == "ks_test" and t["preferred"] == "exponential"
        parts_b.append(SUPPORTED if ok else CONTRADICTED)
        texts.append(f"(b) {run} fluid ({region}): tail from |J| = {t['jc']:.2g} by "
                     f"{t['rule']}, scale {pm(t['scale'], t['scale_err'], 3)}, preferred "
                     f"{t['preferred']} (p = {t['p']:.2g})")
    return result(combine([part_a] + parts_b), "; ".join(texts), part_a=part_a, parts_b=parts_b)


def seed_profiles(d, run):
    """[(fluctuation n_s x D, kurtosis_vy n_s)] per seed file."""
    out = []
    for p in runs.seed_files(d, run):
        with h5py.File(p, "r") as f:
            g = f["observers/profiles"]
            out.append((g["fluctuation"][()], g["kurtosis_vy"][()]))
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
    return {z: tuple(float(x) for x in runs.mean_err(np.array([fn(s, m) for s in per])))
            for z, m in zones(prof).items() if m.sum() > 0}


def outside_band(v, e, band):
    margin = SIGMAS * e if math.isfinite(e) else 0.0
    return v + margin < band[0] or v - margin > band[1]


def anisotropy(data, nums):
    """Claim 'anisotropy': fluid inside ISOTROPIC; glass and free fall outside it."""
    m = zone_means(data, "spheres3d_poly15", lambda s, sel: anisotropy_ratio(s[0], sel))
    if m is None or len(m) < 3:
        return result(NOT_RUN, "not measured")
    ok = (ISOTROPIC[0] <= m["fluid"][0] <= ISOTROPIC[1] and outside_band(*m["glass"], ISOTROPIC)
          and outside_band(*m["free_fall"], ISOTROPIC))
    text = "A = " + ", ".join(f"{z.replace('_', ' ')} {pm(*m[z])}"
                              for z in ("glass", "fluid", "free_fall"))
    return result(SUPPORTED if ok else CONTRADICTED, text, ratios=m)


def kurtosis(data, nums):
    """Claim 'kurtosis': |K - 3| in the glass beyond max(SIGMAS err, KURTOSIS_RESOLUTION)."""
    m = zone_means(data, "spheres3d_poly15", lambda s, sel: float(np.nanmean(s[1][sel])))
    if m is None or "glass" not in m:
        return result(NOT_RUN, "not measured")
    k, e = m["glass"]
    bound = max(SIGMAS * e if math.isfinite(e) else 0.0, KURTOSIS_RESOLUTION)
    ok = abs(k - MAXWELL_KURTOSIS) > bound
    text = f"K glass {pm(k, e)}" + (f", fluid {pm(*m['fluid'])}" if "fluid" in m else "")
    return result(SUPPORTED if ok else CONTRADICTED, text, kurtosis=m)


def pressure(data, nums):
    """Claim 'pressure': the published pressure_jamming check."""
    c = nums["checks"].get("pressure_jamming") or {}
    if not c.get("measured"):
        return result(NOT_RUN, "not measured")
    return result(SUPPORTED if c.get("pass") else CONTRADICTED,
                  f"P / Donev {c['value']:.2f} (no error bar: one profile of both seeds; "
                  f"phi_c that fits exactly {c.get('phi_c_effective') or math.nan:.3f})",
                  ratio=c["value"])


def wall_cutoff_stack(d, run, region, c):
    """wall_cutoff_tau_counts[c] of every seed, stacked: (seeds * B, n_t)."""
    out = []
    for p in runs.seed_files(d, run):
        with h5py.File(p, "r") as f:
            ds = f.get(f"{runs.CT}/{region}/wall_cutoff_tau_counts")
            if ds is not None:
                out.append(np.atleast_2d(ds[c].astype(float)))
    return np.concatenate(out) if out else None


def side_wall_free(d, run, region):
    """True when no grain centred in the region can touch a side wall (x faces)."""
    info = runs.info(d, run)
    r_max = 1.0 + info["scene"]["grains"].get("polydispersity", 0.0)
    with h5py.File(info["files"][0], "r") as f:
        x0, x1 = map(float, f[f"{runs.CT}/{region}"].attrs["x"])
    return x0 > r_max and x1 < info["box"][0] - r_max


def wall_hits(data, nums):
    """Claim 'wall_hits': reading B on the front/back-wall hits of spheres in 2D."""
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
    cut = cc.window_or_fit(e, wall_cutoff_stack(data, run, region, stored[0]), TAU_WINDOW)
    uncut = cc.window_or_fit(e, cc.block_stack(data, run, region, "wall_tau_counts"), TAU_WINDOW)
    ks = cc.power_law(e, wall_cutoff_stack(data, run, region, stored[0]))
    lo, hi = CUTOFF_WALL
    ok = lo <= cut["alpha"] <= hi
    text = (f"{region}: J_c = {stored[1]:.2g} (tail start {je[tail[0]]:.2g}, {how}); alpha "
            f"cut {pm(cut['alpha'], cut['alpha_err'])}, uncut "
            f"{pm(uncut['alpha'], uncut['alpha_err'])}"
            + (f"; KS tail of the cut intervals {pm(ks['alpha'], ks['alpha_err'])} from tau = "
               f"{ks['xmin']:.2g}" if ks else ""))
    return result(SUPPORTED if ok else CONTRADICTED, text, alpha_cut=cut["alpha"],
                  alpha_cut_err=cut["alpha_err"], alpha_uncut=uncut["alpha"], jc=stored[1])


MEASURED = dict(geometries=geometries, polydispersity=polydispersity, location=location,
                distance=distance, crystal=crystal, states=states, impulses=impulses,
                anisotropy=anisotropy, kurtosis=kurtosis, pressure=pressure, wall_hits=wall_hits)


def evaluate(data, nums, keys=None):
    """{claim: result dict} for every claim (or `keys`): measured where the committed runs
    answer it, else NOT_RUN with the runs that would."""
    out = {}
    for key in keys or CLAIMS:
        fn = MEASURED.get(key)
        out[key] = fn(data, nums) if fn else result(NOT_RUN, "")
    return out


# Claims the committed runs do not support, with the values measured on paper/data/ (the
# table recomputes them; tests/test_claims.py keeps each a strict xfail with this reason).
NOT_SUPPORTED = {
    "geometries": "contradicted: alpha over tau in [0.01, 0.1] = 2.16 +- 0.01 (disks), 2.34 +- "
                  "0.01 (spheres in 2D), 2.01 +- 0.01 (spheres in 3D, 16a wide): spread 0.33, "
                  "bound 0.12; the KS tails 3.45, 3.66, 4.03 differ too",
    "polydispersity": "not resolved at this size: 1% 1.78 +- 0.03 against monodisperse 1.73 +- "
                      "0.02 (|diff| 0.05, bound 0.12), but the 8a x 8a monodisperse column did "
                      "not crystallize (smallest bulk phi 0.581); 7.5% not yet run",
    "location": "contradicted: across the glass regions alpha runs 2.16-2.28 (disks, 4 "
                "regions), 2.34-2.65 (spheres in 2D), 1.91-2.15 (spheres in 3D), errors "
                "0.01-0.03; the highest region (h200) is the steepest in 2D and 3D",
    "crystal": "not resolved: monodisperse disks give 2.12 +- 0.01 over tau in [0.01, 0.1] but "
               "3.92 +- 0.20 in the KS tail (the readings disagree); the 3D column did not "
               "crystallize (smallest bulk phi 0.581); spheres in 2D not yet run",
    "states": "contradicted: the fluid is exponential, but glass (2.16 +- 0.01) and crystal "
              "(2.12 +- 0.01) disks do not differ over tau in [0.01, 0.1] (bound 0.12); KS "
              "tails 3.45 +- 0.15 against 3.92 +- 0.20",
    "impulses": "contradicted in part (a): below a tenth of the mode P(|J|) falls as "
                "|J|^0.93 (beta = -0.93 +- 0.06, no upturn); (b) holds: the fluid's P(|J|) has "
                "an exponential tail (scale 1.87 and 1.86 from |J| = 8.9, 3D and 2D)",
    "anisotropy": "contradicted: A = dv_y^2 / mean(dv_x^2, dv_z^2) = 3.69 +- 0.17 in the glass, "
                  "1.82 +- 0.01 in free fall (anisotropic, as claimed), but 1.74 +- 0.12 in the "
                  "fluid layer, outside (0.8, 1.25)",
    "kurtosis": "contradicted: kurtosis of v_y in the glass 2.92 +- 0.03, within 0.3 of the "
                "Gaussian 3 (fluid 3.11 +- 0.02)",
    "wall_hits": "contradicted: front/back-wall intervals of spheres in 2D above J_c = 2 give "
                 "alpha = 0.38 +- 0.11 over tau in [0.01, 0.1] (uncut 0.71 +- 0.02), outside "
                 "(1.4, 1.6); the KS tail of the cut intervals gives 1.40 +- 0.02 from tau = "
                 "0.11",
}


# --- the table ---

def tex(s):
    """Plain text of this module as LaTeX text mode."""
    for a, b in (("\\", r"\textbackslash{}"), ("&", r"\&"), ("%", r"\%"), ("#", r"\#"),
                 ("_", r"\_"), ("--", "-{}-"), ("^", r"\^{}"), ("~", r"\~{}"), ("+-", r"$\pm$"),
                 ("<=", r"$\le$"), ("<", r"$<$"), (">", r"$>$"), ("|", r"$|$")):
        s = s.replace(a, b)
    return s


def run_minutes(data, run):
    """Mean wall-clock minutes of the committed seeds of a run (its cost at the long scale)."""
    secs = []
    for p in runs.seed_files(data, run):
        with h5py.File(p, "r") as f:
            secs.append(float(f["run"].attrs["wall_seconds"]))
    return sum(secs) / len(secs) / 60 if secs else math.nan


def runs_text(data, c):
    """The runs that would resolve a claim (text, number of runs), each with its cost: the
    number of runs x the wall-clock minutes of the committed run of its base scene."""
    out = []
    for r, n in c.get("runs", []):
        m = run_minutes(data, r.split()[0].rstrip(","))
        out.append(r + (f" ({n} x {m:.0f} min)" if math.isfinite(m) else
                        f" ({n} runs; no committed run of the scene to time)"))
    return "runs: " + "; ".join(out) if out else ""


def row(data, key, r):
    c = CLAIMS[key]
    exp = "; ".join(x for x in (c.get("experiment", ""), runs_text(data, c)) if x)
    return (f"{tex(c['claim'])} & {tex(exp)} & {tex(r['result']) or '---'} & "
            f"{tex(r['verdict'])} \\\\")


HEAD = r"""\begin{table*}
\caption{Every claim of the letter as an experiment. The decision rule of each, in
\texttt{figures/claims.py}, was committed before its value was computed; alpha over
TAU\_WINDOW is the binned maximum-likelihood exponent over $\tau \in [0.01, 0.1]\sqrt{a/g}$;
``equal'' means $|\Delta| \le \max(3\sigma_\Delta, 0.12)$, $0.12$ being twice the letter's
error on $\alpha$. Errors: one standard error from time blocks or seeds. Runs not yet made are
\texttt{--set} overrides of the scenes of \texttt{sim/scenes/paper/} at the size of the
committed runs; their cost: runs $\times$ the wall-clock minutes of the committed run of that
scene on this machine.}
\label{tab:claims}
\scriptsize
\setlength{\tabcolsep}{3pt}
\begin{tabular}{p{0.16\textwidth}p{0.37\textwidth}p{0.34\textwidth}p{0.09\textwidth}}
\toprule
claim & experiment & measured & verdict \\
\midrule
"""
TAIL = "\\bottomrule\n\\end{tabular}\n\\end{table*}\n"


def table(data, results):
    return HEAD + "\n".join(row(data, k, results[k]) for k in CLAIMS) + "\n" + TAIL


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", default=os.path.join(HERE, "..", "paper", "data"))
    ap.add_argument("--committed", help="measure.py's numbers of --data (else measured again)")
    ap.add_argument("--out", required=True, help="directory: writes claims_table.tex")
    a = ap.parse_args()
    nums = committed_numbers(a.data, a.committed)
    results = evaluate(a.data, nums)
    for k, r in results.items():
        print(f"{k}: {r['verdict']}: {r['result']}")
    os.makedirs(a.out, exist_ok=True)
    tmp = os.path.join(a.out, "claims_table.tex.tmp")
    with open(tmp, "w") as f:
        f.write(table(a.data, results))
    os.replace(tmp, os.path.join(a.out, "claims_table.tex"))


if __name__ == "__main__":
    main()
