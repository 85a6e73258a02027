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

CLAIMS = {
    "restitution": dict(
        claim="N(tau) in the glass has the same power law for any restitution below 1, constant "
              "or velocity-dependent (Eq. 2)",
        runs=[f"spheres2d_poly15 --set restitution.law=constant --set restitution.mu={mu}, "
              f"{SEEDS}" for mu in (0.5, 0.7, 0.9)],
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
        runs=[f"{g}_poly15 --set grains.polydispersity=0.075, {SEEDS}"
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
    "crystal": dict(
        claim="monodisperse grains crystallize and give alpha = 4",
        experiment="disks_mono, spheres3d_mono (1 seed): the published crystal checks (alpha "
                   "over TAU_WINDOW and the KS-chosen tail), smallest bulk phi in 3D",
        runs=[f"spheres2d_mono, {SEEDS}"],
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
        runs=[f"{g}_poly15 --set grains.polydispersity=0.26, {SEEDS} (std/mean = 0.15)"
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
