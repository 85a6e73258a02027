"""The shared decision rules of figures/claims.py and the measurements every claim uses.

Verdicts: supported, contradicted, not resolved at this size (the runs cannot decide: e.g. the
column did not reach the state the claim is about), not yet run.
  equal(a, b):  |a - b| <= max(SIGMAS * sqrt(err_a^2 + err_b^2), RESOLUTION)
  differ(a, b): |a - b| >  max(SIGMAS * sqrt(err_a^2 + err_b^2), RESOLUTION)
RESOLUTION = 0.12 is twice the paper's error bar on alpha (2.81 +- 0.06): two exponents the
paper could not tell apart count as equal even when our errors are smaller.
A claim of several parts: contradicted if a part is, else not resolved if a part is, else
supported if a part is (the parts not yet run named), else not yet run.
"""
import contextlib
import math
import os
import tempfile

from figures import checks_collisions as cc
from figures import checks_profiles as cp  # noqa: F401  (the claims' modules take cp here)
from figures.analysis.errors import Measured
from figures.published import ALPHA_CRYSTAL, TAU_WINDOW


SIGMAS = 3.0
RESOLUTION = 0.12
ISOTROPIC = (0.8, 1.25)  # A = dv_y^2 / mean(dv_x^2, dv_z^2) within 25% of 1: "nearly isotropic"
MAXWELL_KURTOSIS = 3.0  # <c^4>/<c^2>^2 of a Gaussian component
KURTOSIS_RESOLUTION = 0.3  # |K - 3| above a tenth of 3: "not Maxwellian"
CRYSTAL_PHI_3D = 0.64  # published phi_bulk_poly01: a 3D column above random close packing
CUTOFF_WALL = (1.4, 1.6)  # published alpha_cutoff tolerance on the experiment's 1.5
RELATIVE = (3.0, 30.0)  # window [3, 30] <x> of a histogram, in units of its own mean
GEOMETRIES = ("disks", "spheres2d", "spheres3d")
SUPPORTED, CONTRADICTED = "supported", "contradicted"
UNRESOLVED, NOT_RUN = "not resolved at this size", "not yet run"
SEEDS = "seeds 1, 2"
# Bond order from a run's final state. 2D (disks; spheres in 2D projected on x-y): psi_6 =
# |<exp(6 i theta_ij)>_j| over neighbours |r_ij| < NEIGHBOUR (R_i + R_j); ordered if psi_6 > 0.7.
# 3D: q_6m(i) over the same neighbours; a bond i-j is solid if the normalised q_6(i).q_6(j)* >
# 0.7; a grain is ordered with at least 8 solid bonds (ten Wolde, Ruiz-Montero and Frenkel).
ORDER = dict(neighbour=1.3, psi6=0.7, bond=0.7, solid_bonds=8)
ORDER_HALF = 5.0  # a: half-side of the square (cube) about a region's centre
ORDERED, DISORDERED = 0.5, 0.2  # ordered fraction of a region: ordered above, disordered below
# Fixed before the tail readings below were computed: a 3D chute narrower than WALL_TEMPLATE_3D
# (every grain within 4a of a side wall at 8a) holds order its walls template, not a crystal.
WALL_TEMPLATE_3D = 16.0
MIN_TAIL = 200  # intervals a relative window needs before its exponent is read
# The size study (figures/size_study.py): the 3D chute of spheres3d_poly15 at widths 8a, 16a
# (committed), 24a and 32a. Each number q is fitted as q(W) = q_inf + c / W (weighted least
# squares; a width with one seed takes the largest seed error of that number at any width); the
# table gives q at each width, the fit at 32a with its error, and per deviation: "reproduced at
# 32a" if the 32a value lies in the published tolerance, else "shrinks" if c moves q toward the
# tolerance as W grows with |c| > 2 err_c, "grows" if away with |c| > 2 err_c, else "flat".
SIZE_NUMBERS = (
    "freefall_accel",
    "wall_weight",
    "wall_weight_local",
    "phi_glass_poly15",
    "alpha_window_spheres3d",
    "alpha_glass_spheres3d",
    "fluid_layer",
)
SIZE_WIDTHS = (8.0, 16.0, 24.0, 32.0)
# Added after the 32a run was seen (it formed no column: a third of its grains wait in the
# sieve's line and the box holds a uniform stream at phi ~ 0.3): a width whose glass phi is below
# COLUMN_PHI has no column; its numbers are shown apart and left out of the fit, and the verdict
# at 32a then uses the fit's value there.
COLUMN_PHI = 0.5


def threshold(ea, eb):
    """The shared rule's bound on |a - b|."""
    s = math.sqrt(ea**2 + eb**2) if all(map(math.isfinite, (ea, eb))) else 0.0
    return max(SIGMAS * s, RESOLUTION)


def equal(a, ea, b, eb):
    return abs(a - b) <= threshold(ea, eb)


def combine(parts):
    """The verdict of a claim of several parts (module docstring)."""
    for v in (CONTRADICTED, UNRESOLVED, SUPPORTED):
        if v in parts:
            return v
    return NOT_RUN


def check(nums, key):
    """A published check as measured (value, err; NaN where not measured)."""
    c = nums["checks"].get(key) or {}
    v, e = c.get("value"), c.get("err")
    return Measured(
        float(v) if v is not None else math.nan, float(e) if e is not None else math.nan
    )


def pm(v, e, digits=2):
    """'v +- e' (e omitted when not finite)."""
    if not math.isfinite(v):
        return "not measured"
    return f"{v:.{digits}f} +- {e:.{digits}f}" if math.isfinite(e) else f"{v:.{digits}f}"


def result(verdict, text, **values):
    return dict(verdict=verdict, result=text, **values)


def window(d, run, region):
    """alpha over TAU_WINDOW in one region (cc.tau_window), NaN if it cannot be fitted."""
    w = cc.tau_window(d, run, region, TAU_WINDOW) if region else None
    return Measured(w["alpha"], w["alpha_err"]) if w else Measured()


def in_crystal_tolerance(v):
    lo, hi = ALPHA_CRYSTAL["tolerance"]
    return lo <= v <= hi


def tail_verdict(v, e, band=None):
    """A tail exponent against a tolerance (the crystal's by default): supported inside it,
    contradicted outside it by more than SIGMAS errors, else not resolved."""
    lo, hi = band or ALPHA_CRYSTAL["tolerance"]
    if lo <= v <= hi:
        return SUPPORTED
    margin = SIGMAS * e if math.isfinite(e) else 0.0
    return CONTRADICTED if (v + margin < lo or v - margin > hi) else UNRESOLVED


def seeds_to_decide(v, e, band=None):
    """Seeds of the same length that would shrink e until |v - band| exceeds SIGMAS errors."""
    lo, hi = band or ALPHA_CRYSTAL["tolerance"]
    dist = max(lo - v, v - hi)
    return math.ceil((SIGMAS * e / dist) ** 2) if dist > 0 and math.isfinite(e) else math.nan


def narrow_3d(run, info):
    """True for a 3D chute (spheres3d_*) narrower than WALL_TEMPLATE_3D in x or z."""
    return run.startswith("spheres3d") and min(info["box"][0], info["box"][2]) < WALL_TEMPLATE_3D


@contextlib.contextmanager
def one_seed(d, run, seed=1):
    """A folder holding only seed `seed` of `run` from d (a link): like-for-like reads."""
    with tempfile.TemporaryDirectory() as tmp:
        name = f"{run}_s{seed}.h5"
        if os.path.exists(os.path.join(d, name)):
            os.symlink(os.path.abspath(os.path.join(d, name)), os.path.join(tmp, name))
        yield tmp
