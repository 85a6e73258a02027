"""The published numbers and their pre-registered tolerances (docs/model.md, "Published numbers and tolerances"), in one place.

Each check: the figure it belongs to, what is measured, the published value as printed, the
tolerance as an interval [lo, hi] on the measured value (None for checks that are a yes/no
statement), and, for a number that does not reproduce after investigation, the reason
(`deviation`) and the state of its cause (`cause`): the check then stays visible (a strict xfail
in tests/test_reproduction.py, "not reproduced" in the paper's table). Tolerances are never
changed to make a check pass.
"""

ALPHA_GLASS = dict(published="2.81 +- 0.06 (guide line 2.85)", tolerance=(2.75, 2.87))
ALPHA_CRYSTAL = dict(published="4", tolerance=(3.8, 4.2))

# The paper's reading of alpha (it gives no fit range; N(tau) is curved, so the value depends on
# where it is read): the binned maximum-likelihood exponent of N(tau) ∝ tau^-alpha truncated to
# the fixed decade 1e-2 <= tau <= 1e-1 sqrt(a/g), the same for the three geometries and the
# crystal. Reasons: (1) the paper shows the geometries on common axes in these units with one
# guide line (Fig. 4b, 4c), so its reading compares them over one absolute range of tau, not
# ranges scaled to each system; (2) the decade lies above the mean collision time (1e-3 to 5e-3
# in every committed glass and crystal), in the tail; (3) it is the highest full decade whose
# counts still give a local slope to about +-0.1 in every committed run (above 0.1 the block
# error of the local slope grows past 0.15). A window scaled to each run's mean collision time,
# [3, 30] <tau>, is recorded beside it (alpha_relative_window); it moves alpha by up to 0.3.
TAU_WINDOW = (1e-2, 1e-1)

# The impulse cut-off J_c of Fig. 5 (the paper: "at the start of the exponential tail of P(|J|)").
# Rule: on the impulse histogram of the glass region, J_c is the lowest bin edge at or above the
# mode of the density P(|J|) from which the binned maximum-likelihood exponential, fitted to every
# collision above the edge (at least IMPULSE_TAIL_MIN of them), passes the Kolmogorov-Smirnov test
# at the 5% level, sqrt(n) D < 1.36 (D the largest distance of the binned CDFs); if no edge passes,
# the edge of smallest D (recorded as rule "ks_min"). Both readings then use the observer's stored
# cut-off (/cutoffs) nearest that edge in log |J|. Reasons: (1) "start of the tail" is the lowest
# point from which the tail's law describes all the data above it: below it ln P bends away from
# the exponential's straight line and D grows far above its noise level n^-1/2; (2) the smallest
# D alone (Clauset, Shalizi & Newman 2009) drifts upwards on log bins, whose coarse CDF steps at
# large |J| make D small by construction: on synthetic data (density ∝ J^2 joined to an
# exponential at J0 = 0.3, 0.5, 1) the test finds the first edge at or above J0 and the smallest
# D lands up to three times higher; (3) the search starts at the mode because the tail is the
# falling side; (4) reading B can only be read at a cut-off the observer stored, and reading A
# uses the same one, so that the two readings differ only in what the detector sees. The rule's
# own edge is recorded beside the cut-off used (jc_rule).
IMPULSE_TAIL_MIN = 200

# Why a check does not reproduce on paper/data/ (measured values from figures/measure.py).
GLASS_TAIL = ("N(tau) in the glass has no extended power-law range: its local slope steepens "
              "continuously, from about -1 near tau = 3e-3 to -3.5 near tau = 0.1 (3D); the "
              "KS-chosen tail spans 1.1-1.6 decades above tau = 0.025-0.056 and gives ")
CURVED = ("N(tau) is curved: alpha(tau) rises through the window, by {d} across it, so the "
          "window's exponent is an average of a changing slope")
DEVIATIONS = {
    "alpha_window_glass": "disks fall outside: alpha = 2.64 +- 0.01 (disks), 2.80 +- 0.01 (spheres "
                          "in 2D), 2.77 +- 0.01 (spheres in 3D) over tau in [0.01, 0.1]; " +
                          CURVED.format(d="0.4-0.9"),
    "alpha_window_disks": "measured alpha = 2.64 +- 0.01 over tau in [0.01, 0.1] (two seeds x 10 "
                          "blocks); " + CURVED.format(d="0.47 +- 0.03"),
    "alpha_window_crystal_disks": "measured alpha = 3.07 +- 0.04 over tau in [0.01, 0.1] (one "
                                  "seed x 10 blocks); " + CURVED.format(d="0.76 +- 0.10"),
    "alpha_window_crystal_spheres2d": "not measured: monodisperse spheres in 2D are left out of "
                                      "the long scale",
    "alpha_window_crystal_spheres3d": "measured alpha = 2.25 +- 0.05 over tau in [0.01, 0.1] (one "
                                      "seed x 10 blocks), but the 8a x 8a monodisperse column did "
                                      "not crystallize (phi = 0.605, a glass)",
    "power_law_decade_spheres3d": "no decade above <tau> holds one slope: the best, tau in "
                                  "[0.018, 0.18], changes alpha by 0.66 +- 0.07 (3.01 to 3.66)",
    "alpha_glass_disks": GLASS_TAIL + "alpha = 3.06 +- 0.06 (disks, two seeds); the local slope "
                         "passes -2.85 near tau = 0.04",
    "alpha_glass_spheres2d": GLASS_TAIL + "alpha = 3.08 +- 0.02 (spheres in 2D, two seeds); the "
                             "local slope passes -2.85 near tau = 0.024",
    "alpha_glass_spheres3d": GLASS_TAIL + "alpha = 3.73 +- 0.09 (spheres in 3D, 16a wide, two "
                             "seeds, 180 time units); the local slope passes -2.85 near tau = 0.021",
    "alpha_crystal_disks": "measured alpha = 3.74 +- 0.13 for the crystallized monodisperse disks "
                           "(phi = 0.88 in the column), below the tolerance 3.8-4.2; one seed",
    "alpha_crystal_spheres2d": "not measured: monodisperse spheres in 2D are left out of the long "
                               "scale (front/back-wall hits in the 0.002a gap make a run cost "
                               "about two core-hours)",
    "alpha_crystal_spheres3d": "measured alpha = 3.57 +- 0.40, but the 8a x 8a monodisperse column "
                               "did not crystallize in 300 time units (phi = 0.605, a glass)",
    "alpha_cutoff_spheres2d": "measured alpha = 2.33 +- 0.04 (reading A over tau in [0.01, 0.1]; "
                              "error asymptotic only, the (tau, |J|) table is summed over time "
                              "blocks) at J_c = 1, the stored cut-off nearest the tail's start "
                              "0.71; the KS-chosen tail gives 2.39: high-impulse collisions keep "
                              "a steep tail, no 1.5 law",
    "alpha_cutoff_b_spheres2d": "measured alpha = 0.82 +- 0.02 (reading B over tau in [0.01, 0.1], "
                                "two seeds x 10 blocks) at J_c = 1: the window lies below the mean "
                                "interval between retained collisions (<tau> = 0.16), on the "
                                "rising side of N(tau); the KS-chosen tail (tau > 0.5) gives "
                                "2.53 +- 0.04; no 1.5 law",
    "impulse_shape_spheres2d": "the exponential tail is there (preferred over a power law), but "
                               "there is no low-|J| upturn: below its mode P(|J|) falls as "
                               "|J|^0.97 (beta = -0.97) towards small |J|",
    "slope_dv_vy": "measured slope 0.81 +- 0.03 over all six points (dv of all components; 0.77 "
                   "for dv_y), |v_y| = 0.26-2.07 (0.9 decade), sieve p = 0.01-0.995 in an 8a x 8a "
                   "chute, 150 time units each; the slope between neighbouring points rises "
                   "from 0.65-0.78 at low |v_y| to 1.36 at the top; the error is the scatter's "
                   "(one seed per point, profiles without time blocks)",
    "phi_bulk_poly01": "the 1% polydisperse column, 8a x 8a and 300 time units long, stays a glass: "
                       "smallest bulk phi 0.598, mean 0.606; no crystal above 0.64",
    "freefall_accel": "measured -0.953 +- 0.003 g at 16a width: the lossy side walls brake the "
                      "falling grains (about -0.88 g at 8a, -1.05 g with reflecting walls in a small "
                      "chute; the braking rate scales as 1/width)",
    "wall_weight_local": "measured f_wall = 1.024 +- 0.005 (two seeds, one degree of "
                         "freedom; h = 50, 100, 150, 200: 1.01, 1.00, 1.01, 1.08): the shear "
                         "gradient d_x P_xy carries all of the weight and more, because P_yy "
                         "grows upwards through the glass (d_y P_yy = 0.00 to +0.011 per a "
                         "against rho g = 0.145); the measured balance closes to 1.03",
    "wall_weight": "measured 0.918 +- 0.0003 at 16a width (0.93-0.95 in the 8a 3D chutes, "
                   "0.81-0.82 in the 2D chutes, 0.33 for the crystallized disks); not the "
                   "paper's reading (the local one is wall_weight_local); suspected, untested: "
                   "the bottom face, a sieve, takes the momentum of the grains it reflects, "
                   "which no gradient in the glass sees",
    "pressure_jamming": "with phi_c = 0.64 the measured pressure is 1.37 times Eq. (Donev) on the "
                        "dense fluid side; the phi_c that would make it exact is 0.615, close to "
                        "the glass packing fraction 0.605 rather than random close packing",
}

GEOMETRY_NAMES = dict(disks="disks", spheres2d="spheres in 2D", spheres3d="spheres in 3D")
WINDOW_TEXT = "fixed window tau in [0.01, 0.1]"

CHECKS = {
    "alpha_window_glass": dict(figure="fig4", what="alpha, glass, 15% poly, every geometry, "
                               + WINDOW_TEXT + " (the paper's reading)", **ALPHA_GLASS,
                               rule="all three geometries inside; value: the farthest"),
    **{f"alpha_window_{g}": dict(figure="fig4", what=f"alpha, glass, {name}, 15% poly, "
                                 + WINDOW_TEXT, **ALPHA_GLASS)
       for g, name in GEOMETRY_NAMES.items()},
    **{f"alpha_window_crystal_{g}": dict(figure="fig4", what=f"alpha, crystal, {name}, mono, "
                                         + WINDOW_TEXT, **ALPHA_CRYSTAL)
       for g, name in GEOMETRY_NAMES.items()},
    **{f"power_law_decade_{g}": dict(figure="fig4", what=f"N(tau), glass, {name}: one slope "
                                     "over a decade (change of alpha across it)",
                                     published="a power law", tolerance=None,
                                     rule="some decade above <tau> with |change| < 2 err, err "
                                          "<= 0.1")
       for g, name in GEOMETRY_NAMES.items()},
    "alpha_glass_disks": dict(figure="fig4", what="alpha, glass, disks, 15% poly, KS-chosen tail",
                              **ALPHA_GLASS),
    "alpha_glass_spheres2d": dict(figure="fig4", what="alpha, glass, spheres in 2D, 15% poly, "
                                  "KS-chosen tail", **ALPHA_GLASS),
    "alpha_glass_spheres3d": dict(figure="fig4", what="alpha, glass, spheres in 3D, 15% poly, "
                                  "KS-chosen tail", **ALPHA_GLASS),
    "alpha_crystal_disks": dict(figure="fig4", what="alpha, crystal, disks, monodisperse, "
                                "KS-chosen tail", **ALPHA_CRYSTAL),
    "alpha_crystal_spheres2d": dict(figure="fig4", what="alpha, crystal, spheres in 2D, mono, "
                                    "KS-chosen tail", **ALPHA_CRYSTAL),
    "alpha_crystal_spheres3d": dict(figure="fig4", what="alpha, crystal, spheres in 3D, mono, "
                                    "KS-chosen tail", **ALPHA_CRYSTAL),
    "fluid_exponential": dict(figure="fig4", what="N(tau) in the fluid region, 3D",
                              published="exponential", tolerance=None,
                              rule="exponential preferred over a power law (Vuong, p < 0.1), "
                                   "both fitted to every interval of the fluid region"),
    "alpha_cutoff_spheres2d": dict(figure="fig5", what="alpha above the impulse cut-off, spheres "
                                   "in 2D, reading A (tau since the previous collision, ending "
                                   "collision |J| >= J_c), " + WINDOW_TEXT,
                                   published="1.5", tolerance=(1.4, 1.6),
                                   rule="J_c: start of the exponential tail of P(|J|), nearest "
                                        "stored cut-off"),
    "alpha_cutoff_b_spheres2d": dict(figure="fig5", what="alpha above the impulse cut-off, spheres "
                                     "in 2D, reading B (tau between consecutive collisions with "
                                     "|J| > J_c of a grain), " + WINDOW_TEXT,
                                     published="1.5", tolerance=(1.4, 1.6),
                                     rule="J_c: start of the exponential tail of P(|J|), nearest "
                                          "stored cut-off"),
    "impulse_shape_spheres2d": dict(figure="fig5", what="P(|J|): low-|J| upturn and exponential tail",
                                    published="both present", tolerance=None,
                                    rule="power law with beta > 0 below the mode, and an "
                                         "exponential tail preferred over a power law"),
    "slope_dv_vy": dict(figure="fig3", what="slope of log dv against log v_y in the glass",
                        published="2/3", tolerance=(0.60, 0.74)),
    "phi_glass_poly15": dict(figure="fig1", what="phi in the glass, 3D, 15% poly",
                             published="0.60, flat", tolerance=(0.59, 0.61),
                             rule="and |dphi/dy| < 1e-4 per a"),
    "phi_bulk_poly01": dict(figure="fig1", what="phi in the bulk, 3D, 1% poly",
                            published="> 0.64", tolerance=(0.64, 0.7405)),
    "freefall_accel": dict(figure="fig1", what="acceleration in free fall, 3D (in g)",
                           published="-1", tolerance=(-1.03, -0.97)),
    "fluid_layer": dict(figure="fig2", what="thickness of the fluid layer, 3D (a)",
                        published="~25", tolerance=(15.0, 35.0),
                        rule="and a parabola fits v_y(x) (R^2 >= 0.9) in the width window "
                             "nearest the detected layer's centre (the paper: h = 280)"),
    "plug_profiles": dict(figure="fig2", what="v_y(x) at h = 50 ... 200 coincide, 3D",
                          published="coincide", tolerance=None,
                          rule="chi^2 / dof < 3 between each profile and their mean"),
    "wall_weight_local": dict(figure="fig1", what="weight share of the side walls, 3D, 15% poly: "
                              "d_x P_xy / (d_x P_xy + d_y P_yy) in the glass (the paper's reading)",
                              published="~0.98", tolerance=(0.95, 0.995),
                              rule="mean over h = 50, 100, 150, 200"),
    "wall_weight": dict(figure="fig1", what="weight share of the side walls, 3D, 15% poly: global "
                        "ratio of the face momenta, side / (side + bottom)",
                        published="~0.98", tolerance=(0.95, 0.995)),
    "pressure_jamming": dict(figure="fig1", what="P / (D n kT / (1 - phi/phi_c)) near jamming, 3D",
                             published="-> 1", tolerance=(0.8, 1.2)),
}


# The state of the cause of each deviation: "shown by an experiment" (a run or measurement made
# to test it), "suspected" (an explanation the data point to, untested), "unknown"; None when the
# check was not measured (nothing to explain).
SHOWN, SUSPECTED, UNKNOWN = "shown by an experiment", "suspected", "unknown"
CURVATURE = SUSPECTED  # N(tau) is measured curved; whether the paper's was straighter is untested
CAUSE = {
    "alpha_window_glass": CURVATURE, "alpha_window_disks": CURVATURE,
    "alpha_window_crystal_disks": UNKNOWN, "alpha_window_crystal_spheres2d": None,
    "alpha_window_crystal_spheres3d": SHOWN,   # phi = 0.605 measured: the column is a glass
    "power_law_decade_spheres3d": CURVATURE,
    "alpha_glass_disks": CURVATURE, "alpha_glass_spheres2d": CURVATURE,
    "alpha_glass_spheres3d": CURVATURE,
    "alpha_crystal_disks": UNKNOWN, "alpha_crystal_spheres2d": None,
    "alpha_crystal_spheres3d": SHOWN,
    "alpha_cutoff_spheres2d": UNKNOWN, "alpha_cutoff_b_spheres2d": UNKNOWN,
    "impulse_shape_spheres2d": UNKNOWN,
    "slope_dv_vy": SUSPECTED,        # an 8a chute, four times narrower than the published 32a
    "phi_bulk_poly01": SUSPECTED,    # too narrow or too short to crystallize
    "freefall_accel": SHOWN,         # reflecting walls and other widths were run
    "wall_weight_local": UNKNOWN,
    "wall_weight": SUSPECTED,        # the sieve's share of reflected grains
    "pressure_jamming": SUSPECTED,   # phi_c: the glass packing rather than random close packing
}

# What each row measures: its unit, the run it is measured on (for the run size, length and
# seeds in the table), and where its error comes from: "seeds" (seed to seed, seeds - 1 degrees
# of freedom), "blocks" (bootstrap over the time blocks of every seed), "fit" (the fit alone).
UNIT = dict(freefall_accel="g", fluid_layer="a", plug_profiles="chi^2 / dof",
            fluid_exponential="Vuong's R", impulse_shape_spheres2d="beta")
SEED_ERRORS = ("phi_glass_poly15", "freefall_accel", "wall_weight", "wall_weight_local")
FIT_ERRORS = ("alpha_cutoff_spheres2d", "impulse_shape_spheres2d", "slope_dv_vy",
              "fluid_exponential", "fluid_layer", "plug_profiles", "pressure_jamming",
              "phi_bulk_poly01")


def run_of(key):
    """The run a check is measured on (the sweep: 'sweep16')."""
    for g in ("disks", "spheres2d", "spheres3d"):
        if key.endswith("_" + g):
            return f"{g}_mono" if "crystal" in key else f"{g}_poly15"
    if key == "alpha_window_glass":
        return "disks_poly15 spheres2d_poly15 spheres3d_poly15"
    if key == "slope_dv_vy":
        return "sweep16"
    return "spheres3d_poly01" if key.endswith("poly01") else "spheres3d_poly15"


for _key, _c in CHECKS.items():
    _c.update(unit=UNIT.get(_key, "1"), run=run_of(_key),
              err_from="seeds" if _key in SEED_ERRORS else "fit" if _key in FIT_ERRORS
              else "blocks")
for _key, _why in DEVIATIONS.items():
    CHECKS[_key].update(deviation=_why, cause=CAUSE[_key])


def in_tolerance(key, value):
    lo, hi = CHECKS[key]["tolerance"]
    return lo <= value <= hi
