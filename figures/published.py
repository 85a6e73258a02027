"""The published numbers and their pre-registered tolerances (docs/model.md, "Published numbers
and tolerances"), in one place.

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
# Three realizations of the 18 long runs exist: the same scenes, seeds and physics with another
# round-off (neighbour cubes at rest, committed before bce1dbc; drifting cubes of engine fe90267,
# not committed, paper/data/rerun-drifting-cubes-2026-12-21.txt; drifting cubes of f802378, the
# committed set, compared with the first in paper/data/realizations-2026-12-21.txt). Three
# verdicts differ between them and are not settled by our data: alpha_crystal_disks (inside with
# cubes at rest, outside in both drifting sets), alpha_crystal_spheres3d and plug_profiles
# (outside with cubes at rest, inside in both drifting sets). The last two reproduce on the
# committed set and so carry no deviation here.
GLASS_TAIL = (
    "N(tau) in the glass has no extended power-law range: its local slope steepens "
    "continuously, from 0.5-0.9 near tau = 3e-3 through 1.1-1.6 at 0.01 to 3.1-3.4 "
    "near tau = 0.1 (the three geometries); the KS-chosen tail starts at tau = "
    "0.050-0.079, spans 1.0-1.2 decades and gives "
)
CURVED = (
    "N(tau) is curved: alpha(tau) rises through the window, by {d} across it, so the "
    "window's exponent is an average of a changing slope"
)
MONO3D = (
    "the 8a x 8a monodisperse column (2,700 spheres, one seed, 180 time units) did not "
    "crystallize by the pre-registered rule: phi = 0.587 in its dense region, below 0.64 "
    "(bond order finds about half of it ordered near the floor, figures/order.py)"
)
GLASS3D = "region h = 100, nearest the middle of the detected glass 23-137a"
S5 = "five seeds, 95% t-interval"
DEVIATIONS = {
    "alpha_window_disks": (
        "measured alpha = 2.154 [2.139, 2.168] over tau in [0.01, 0.1] (" + S5 + "; "
        "2,800 disks, 1,500 time units); "
        + CURVED.format(d="0.78 +- 0.02")
        + "; the window [3, 30] <tau> gives 2.71 +- 0.01"
    ),
    "alpha_window_spheres2d": (
        "measured alpha = 2.357 [2.345, 2.369] over tau in [0.01, 0.1] ("
        + S5
        + "; 2,700 spheres, 1,500 time units); "
        + CURVED.format(d="0.92 +- 0.02")
        + "; the window [3, 30] <tau> "
        "gives 2.90 +- 0.01"
    ),
    "alpha_window_spheres3d": (
        "measured alpha = 2.035 [2.011, 2.060] over tau in [0.01, 0.1] ("
        + S5
        + "; 10,800 spheres, 16a x 16a, 180 time units; "
        + GLASS3D
        + "); "
        + CURVED.format(d="1.16 +- 0.03")
        + "; the window [3, 30] <tau> "
        "gives 3.28 +- 0.02"
    ),
    "alpha_window_crystal_disks": "measured alpha = 2.13 +- 0.01 over tau in [0.01, 0.1] (2,800 "
    "disks, one seed x 10 blocks, phi = 0.84 in the column); "
    + CURVED.format(d="1.06 +- 0.03")
    + "; the KS-chosen tail "
    "(tau > 0.063) gives 3.68 +- 0.17, outside as well",
    "alpha_window_crystal_spheres2d": "not measured: monodisperse spheres in 2D are left out of "
    "the long scale (front/back-wall hits in the 0.002a gap "
    "make a run cost about two core-hours)",
    "alpha_window_crystal_spheres3d": "measured alpha = 1.72 +- 0.02 over tau in [0.01, 0.1] (one "
    "seed x 10 blocks), but " + MONO3D,
    "power_law_decade_disks": (
        "no decade above <tau> holds one slope: the best, tau in "
        "[0.045, 0.45], changes alpha by 0.95 +- 0.08 (2.92 to 3.87)"
    ),
    "power_law_decade_spheres2d": (
        "no decade above <tau> holds one slope: the best, tau in "
        "[0.045, 0.45], changes alpha by 0.81 +- 0.09 (3.20 to 4.01)"
    ),
    "power_law_decade_spheres3d": (
        "no decade above <tau> holds one slope: the best, tau in "
        "[0.045, 0.45], changes alpha by 1.54 +- 0.08 (3.14 to 4.69)"
    ),
    "alpha_glass_disks": (
        GLASS_TAIL + "alpha = 3.54 +- 0.11 (disks, tau in [0.079, 0.79], "
        "five seeds x 10 blocks); the local slope passes -2.85 near tau = "
        "0.067"
    ),
    "alpha_glass_spheres2d": (
        GLASS_TAIL + "alpha = 3.42 +- 0.15 (spheres in 2D, tau in "
        "[0.050, 0.79], five seeds x 10 blocks); the local slope passes "
        "-2.85 near tau = 0.047"
    ),
    "alpha_glass_spheres3d": (
        GLASS_TAIL + "alpha = 3.91 +- 0.12 (spheres in 3D, 16a wide, tau "
        "in [0.071, 0.71], five seeds x 10 blocks, 180 time units, "
        + GLASS3D
        + "); the local slope passes -2.85 near tau = 0.060"
    ),
    "alpha_crystal_disks": "measured alpha = 3.68 +- 0.17 (KS-chosen tail, tau in [0.063, 0.71], "
    "2,800 disks, one seed x 10 blocks, phi = 0.84 in the column), below "
    "the tolerance; not settled by our data: the run with cubes at rest "
    "gave 3.92 +- 0.20 over [0.079, 1.0], inside, the fe90267 rerun "
    "3.68 +- 0.11 over [0.071, 0.71]. Over one range the three "
    "realizations agree (tau in [0.079, 1.0]: 3.92, 3.77, 3.90; "
    "[0.063, 0.71]: 3.71, 3.60, 3.68): the crystal's N(tau) steepens "
    "through its tail too (local slope 3.0 near tau = 0.06, 4.2 near "
    "0.3), and the KS rule's cut-off, which moves by one or two bins "
    "between realizations, decides the verdict",
    "alpha_crystal_spheres2d": "not measured: monodisperse spheres in 2D are left out of the long "
    "scale (front/back-wall hits in the 0.002a gap make a run cost "
    "about two core-hours)",
    "alpha_cutoff_spheres2d": (
        "measured alpha = 2.28 +- 0.02 (reading A over tau in [0.01, 0.1], "
        "2,700 spheres, five seeds, 1,500 time units; error asymptotic "
        "only, the (tau, |J|) table is summed over time blocks) at J_c = "
        "1.5, the stored cut-off nearest the tail's start 1.41; the "
        "KS-chosen tail gives 3.04: high-impulse collisions keep a steep "
        "tail, no 1.5 law"
    ),
    "alpha_cutoff_b_spheres2d": (
        "measured alpha = 0.75 +- 0.01 (reading B over tau in [0.01, "
        "0.1], "
        "five seeds x 10 blocks) at J_c = 1.5: the window lies below "
        "the mean interval between retained collisions (<tau> = 0.15), "
        "on the rising side of N(tau); the KS-chosen tail gives 2.91; "
        "no 1.5 law"
    ),
    "impulse_shape_spheres2d": (
        "the exponential tail is there (preferred over a power law; from "
        "|J| = 1.41, scale 0.328), but there is no low-|J| upturn: below "
        "a tenth of the mode (0.47) P(|J|) falls as |J|^1.00 (beta = -1.00 "
        "+- 0.04, 3,159 collisions) towards small |J|"
    ),
    "slope_dv_vy": "measured slope 0.762 [0.702, 0.823] (three seeds, 95% t-interval: 0.775, "
    "0.753, 0.759; not settled, the bound 0.74 inside) over the six sweep points with a glass "
    "(p = 0.6-0.995, |v_y| = 0.26-1.72, 0.8 decades; dv of all components) in an 8a x 8a chute "
    "(2,700 spheres), 150 time units each; the three seeds pooled give 0.758 +- 0.009 (0.73 for "
    "dv_y), over all nine points 0.81 +- 0.01 (0.85 for dv_y)",
    "phi_glass_poly15": (
        "measured phi = 0.5802 [0.5798, 0.5807] (" + S5 + "; 16a x 16a, 10,800 "
        "spheres, 180 time units) over the glass 23-137a, and flat: flat as "
        "published, but 0.01 below the tolerance. Shown: the same scenes and "
        "seeds under the capped re-entry, whose plug falls 2.6 times slower, "
        "give 0.6047 [0.6046, 0.6049], inside (paper/data/capped/): the "
        "faster-fed glass packs more loosely. The size study (Fig. S3) shows "
        "that phi also grows with the width"
    ),
    "phi_bulk_poly01": "the 1% polydisperse column (2,700 spheres, 8a x 8a, one seed, 300 time "
    "units, its glass 17-95a) stays a glass: smallest bulk phi 0.580; no "
    "crystal above 0.64",
    "freefall_accel": (
        "measured -0.808 [-0.816, -0.800] g at 16a width (" + S5 + "; 26 slabs "
        "with phi < 0.25 above the column): the grains above the column fall as "
        "a dense stream fed at the sieve's flux, not in dilute free fall; "
        "collisions in the stream and with the lossy side walls brake it "
        "(Fig. S4: -0.61 to -0.95 g along the sweep, the slower the plug the "
        "nearer -1 g)"
    ),
    "wall_weight_local": (
        "measured f_wall = 1.018 [1.014, 1.023] (" + S5 + ") over h = 50 and "
        "100, the paper's heights inside the detected glass (23-137a); the "
        "stress balance closes to 1.06 there. Shown: P_yy peaks at 8.6 at "
        "235a, the top of the column, where the stream's momentum flux rho "
        "v_y^2 drops from 12.1 to 4.3 in the plug: a load of 7.8 on the "
        "column that the walls carry with the weight, so d_y P_yy > 0 in the "
        "glass and f_wall > 1"
    ),
}

GEOMETRY_NAMES = dict(disks="disks", spheres2d="spheres in 2D", spheres3d="spheres in 3D")
WINDOW_TEXT = "fixed window tau in [0.01, 0.1]"

CHECKS = {
    **{
        f"alpha_window_{g}": dict(
            figure="fig4", what=f"alpha, glass, {name}, 15% poly, " + WINDOW_TEXT, **ALPHA_GLASS
        )
        for g, name in GEOMETRY_NAMES.items()
    },
    **{
        f"alpha_window_crystal_{g}": dict(
            figure="fig4", what=f"alpha, crystal, {name}, mono, " + WINDOW_TEXT, **ALPHA_CRYSTAL
        )
        for g, name in GEOMETRY_NAMES.items()
    },
    **{
        f"power_law_decade_{g}": dict(
            figure="fig4",
            what=f"N(tau), glass, {name}: one slope " "over a decade (change of alpha across it)",
            published="a power law",
            tolerance=None,
            rule="some decade above <tau> with |change| < 2 err, err " "<= 0.1",
        )
        for g, name in GEOMETRY_NAMES.items()
    },
    "alpha_glass_disks": dict(
        figure="fig4", what="alpha, glass, disks, 15% poly, KS-chosen tail", **ALPHA_GLASS
    ),
    "alpha_glass_spheres2d": dict(
        figure="fig4",
        what="alpha, glass, spheres in 2D, 15% poly, " "KS-chosen tail",
        **ALPHA_GLASS,
    ),
    "alpha_glass_spheres3d": dict(
        figure="fig4",
        what="alpha, glass, spheres in 3D, 15% poly, " "KS-chosen tail",
        **ALPHA_GLASS,
    ),
    "alpha_crystal_disks": dict(
        figure="fig4",
        what="alpha, crystal, disks, monodisperse, " "KS-chosen tail",
        **ALPHA_CRYSTAL,
    ),
    "alpha_crystal_spheres2d": dict(
        figure="fig4",
        what="alpha, crystal, spheres in 2D, mono, " "KS-chosen tail",
        **ALPHA_CRYSTAL,
    ),
    "alpha_crystal_spheres3d": dict(
        figure="fig4",
        what="alpha, crystal, spheres in 3D, mono, " "KS-chosen tail",
        **ALPHA_CRYSTAL,
    ),
    "fluid_exponential": dict(
        figure="fig4",
        what="N(tau) in the fluid region, 3D",
        published="exponential",
        tolerance=None,
        rule="exponential preferred over a power law (Vuong, p < 0.1), "
        "both fitted to every interval of the fluid region",
    ),
    "alpha_cutoff_spheres2d": dict(
        figure="fig5",
        what="alpha above the impulse cut-off, spheres "
        "in 2D, reading A (tau since the previous collision, ending "
        "collision |J| >= J_c), " + WINDOW_TEXT,
        published="1.5",
        tolerance=(1.4, 1.6),
        rule="J_c: start of the exponential tail of P(|J|), nearest " "stored cut-off",
    ),
    "alpha_cutoff_b_spheres2d": dict(
        figure="fig5",
        what="alpha above the impulse cut-off, spheres "
        "in 2D, reading B (tau between consecutive collisions with "
        "|J| > J_c of a grain), " + WINDOW_TEXT,
        published="1.5",
        tolerance=(1.4, 1.6),
        rule="J_c: start of the exponential tail of P(|J|), nearest " "stored cut-off",
    ),
    "impulse_shape_spheres2d": dict(
        figure="fig5",
        what="P(|J|): low-|J| upturn and exponential tail",
        published="both present",
        tolerance=None,
        rule="power law with beta > 0 below the mode, and an "
        "exponential tail preferred over a power law",
    ),
    "slope_dv_vy": dict(
        figure="fig3",
        what="slope of log dv against log v_y in the glass",
        published="2/3",
        tolerance=(0.60, 0.74),
    ),
    "phi_glass_poly15": dict(
        figure="fig1",
        what="phi in the glass, 3D, 15% poly",
        published="0.60, flat",
        tolerance=(0.59, 0.61),
        rule="and |dphi/dy| < 1e-4 per a",
    ),
    "phi_bulk_poly01": dict(
        figure="fig1",
        what="phi in the bulk, 3D, 1% poly",
        published="> 0.64",
        tolerance=(0.64, 0.7405),
    ),
    "freefall_accel": dict(
        figure="fig1",
        what="acceleration in free fall, 3D (in g)",
        published="-1",
        tolerance=(-1.03, -0.97),
    ),
    "fluid_layer": dict(
        figure="fig2",
        what="thickness of the fluid layer, 3D (a)",
        published="~25",
        tolerance=(15.0, 35.0),
        rule="and a parabola fits v_y(x) (R^2 >= 0.9) in the width window "
        "nearest the detected layer's centre (the paper: h = 280)",
    ),
    "plug_profiles": dict(
        figure="fig2",
        what="v_y(x) at h = 50 ... 200 coincide, 3D",
        published="coincide",
        tolerance=None,
        rule="chi^2 / dof < 3 between each profile and their mean, each "
        "divided by its mean over x (shapes, not levels)",
    ),
    "wall_weight_local": dict(
        figure="fig1",
        what="weight share of the side walls, 3D, 15% poly: "
        "d_x P_xy / (d_x P_xy + d_y P_yy) in the glass (the paper's reading)",
        published="~0.98",
        tolerance=(0.95, 0.995),
        rule="mean over h = 50, 100, 150, 200",
    ),
    "wall_weight": dict(
        figure="fig1",
        what="weight share of the side walls, 3D, 15% poly: global "
        "ratio of the face momenta, side / (side + bottom)",
        published="~0.98",
        tolerance=(0.95, 0.995),
    ),
    "pressure_jamming": dict(
        figure="fig1",
        what="P / (D n kT / (1 - phi/phi_c)) near jamming, 3D",
        published="-> 1",
        tolerance=(0.8, 1.2),
    ),
}


# The state of the cause of each deviation: "shown by an experiment" (a run or measurement made
# to test it), "suspected" (an explanation the data point to, untested), "unknown"; None when the
# check was not measured (nothing to explain).
SHOWN, SUSPECTED, UNKNOWN = "shown by an experiment", "suspected", "unknown"
CURVATURE = SUSPECTED  # N(tau) is measured curved; whether the paper's was straighter is untested
CAUSE = {
    "alpha_window_disks": CURVATURE,
    "alpha_window_spheres2d": CURVATURE,
    "alpha_window_spheres3d": CURVATURE,
    "alpha_window_crystal_disks": UNKNOWN,
    "alpha_window_crystal_spheres2d": None,
    # phi = 0.587: no crystal by the rule, but bond order finds half of the column ordered
    "alpha_window_crystal_spheres3d": SUSPECTED,
    "power_law_decade_disks": CURVATURE,
    "power_law_decade_spheres2d": CURVATURE,
    "power_law_decade_spheres3d": CURVATURE,
    "alpha_glass_disks": CURVATURE,
    "alpha_glass_spheres2d": CURVATURE,
    "alpha_glass_spheres3d": CURVATURE,
    "alpha_crystal_disks": SHOWN,  # refits over fixed ranges of the three realizations: the
    # KS cut-off of a curved tail decides the verdict
    "alpha_crystal_spheres2d": None,
    "alpha_cutoff_spheres2d": UNKNOWN,
    "alpha_cutoff_b_spheres2d": UNKNOWN,
    "impulse_shape_spheres2d": UNKNOWN,
    "slope_dv_vy": SUSPECTED,  # an 8a chute, four times narrower than the published 32a
    "phi_glass_poly15": SHOWN,  # the capped re-entry's slower plug gives 0.605 (same scenes)
    "phi_bulk_poly01": SUSPECTED,  # too narrow or too short to crystallize
    "freefall_accel": SUSPECTED,  # a dense stream above the column (disks runs, docs/model.md)
    "wall_weight_local": SHOWN,  # the stream's momentum loads the column's top
}

# What each row measures: its unit, the run it is measured on (for the run size, length and
# seeds in the table), and where its error comes from: "seeds" (seed to seed, seeds - 1 degrees
# of freedom), "blocks" (bootstrap over the time blocks of every seed), "fit" (the fit alone).
UNIT = dict(
    freefall_accel="g",
    fluid_layer="a",
    plug_profiles="chi^2 / dof",
    fluid_exponential="Vuong's R",
    impulse_shape_spheres2d="beta",
)
SEED_ERRORS = ("phi_glass_poly15", "freefall_accel", "wall_weight", "wall_weight_local")
FIT_ERRORS = (
    "alpha_cutoff_spheres2d",
    "impulse_shape_spheres2d",
    "slope_dv_vy",
    "fluid_exponential",
    "fluid_layer",
    "plug_profiles",
    "pressure_jamming",
    "phi_bulk_poly01",
)


def run_of(key):
    """The run a check is measured on (the sweep: 'sweep16')."""
    for g in ("disks", "spheres2d", "spheres3d"):
        if key.endswith("_" + g):
            return f"{g}_mono" if "crystal" in key else f"{g}_poly15"
    if key == "slope_dv_vy":
        return "sweep16"
    return "spheres3d_poly01" if key.endswith("poly01") else "spheres3d_poly15"


for _key, _c in CHECKS.items():
    _c.update(
        unit=UNIT.get(_key, "1"),
        run=run_of(_key),
        err_from="seeds" if _key in SEED_ERRORS else "fit" if _key in FIT_ERRORS else "blocks",
    )
for _key, _why in DEVIATIONS.items():
    CHECKS[_key].update(deviation=_why, cause=CAUSE[_key])


def in_tolerance(key, value):
    lo, hi = CHECKS[key]["tolerance"]
    return lo <= value <= hi
