"""The published checks under each re-entry rule of the sieve (docs/model.md, "The sieve and
re-entry"): the folder of each rule's committed long runs, the deviations under the capped
re-entry, and deviation(key, rule) for both. The checks, tolerances and readings are those of
figures/published.py, the same for both rules; its DEVIATIONS and CAUSE are the line's.
"""
from figures.published import CHECKS, CURVATURE, CURVED, SUSPECTED, UNKNOWN

RULES = ("line", "capped")
DATA = {"line": "paper/data", "capped": "paper/data/capped"}
CAP = "capped re-entry, paper/data/capped/, "
NOT_MEASURED_CAPPED = (
    "not measured: monodisperse spheres in 2D are left out of the long scale "
    "(skip in config/config.yaml) under both rules; 0 runs"
)
DEVIATIONS_CAPPED = {
    "alpha_window_disks": (
        "measured alpha = 2.595 [2.580, 2.610] over tau in [0.01, 0.1] ("
        + CAP
        + "five seeds, 95% t-interval); "
        + CURVED.format(d="0.50 +- 0.02")
        + "; the window [3, 30] <tau> gives 2.69 +- 0.01"
    ),
    "alpha_window_spheres2d": (
        "not settled: alpha = 2.758 [2.727, 2.790] over tau in [0.01, 0.1] ("
        + CAP
        + "five seeds, 95% t-interval): the lower bound 2.75 lies "
        "inside the interval (seeds 2.72-2.79); " + CURVED.format(d="0.35 +- 0.02")
    ),
    "alpha_window_crystal_disks": "measured alpha = 3.12 +- 0.05 over tau in [0.01, 0.1] ("
    + CAP
    + "one seed x 10 blocks, phi = 0.88 in the column); "
    + CURVED.format(d="0.63 +- 0.09"),
    "alpha_window_crystal_spheres2d": NOT_MEASURED_CAPPED,
    "alpha_window_crystal_spheres3d": "measured alpha = 2.25 +- 0.04 over tau in [0.01, 0.1] ("
    + CAP
    + "8a x 8a, one seed; phi = 0.606 in its densest "
    "region, a glass by the rule, not a crystal)",
    "power_law_decade_spheres3d": (
        "the decade tau in [0.032, 0.32] changes slope by 0.29 +- 0.10 "
        "(alpha from 3.37 to 3.66; " + CAP + "five seeds)"
    ),
    "alpha_glass_disks": (
        "KS-chosen tail tau in [0.050, 1.12] (1.35 decades) gives alpha = 3.10 "
        "+- 0.06 (" + CAP + "five seeds)"
    ),
    "alpha_glass_spheres2d": (
        "KS-chosen tail tau in [0.020, 1.26] (1.8 decades) gives alpha = "
        "2.99 "
        "+- 0.05 (" + CAP + "five seeds)"
    ),
    "alpha_glass_spheres3d": (
        "KS-chosen tail tau in [0.063, 0.79] (1.1 decades) gives alpha = "
        "3.77 "
        "+- 0.10 (" + CAP + "five seeds)"
    ),
    "alpha_crystal_disks": "KS-chosen tail gives alpha = 3.58 +- 0.13 (" + CAP + "one seed, phi "
    "= 0.88 in the column)",
    "alpha_crystal_spheres2d": NOT_MEASURED_CAPPED,
    "alpha_crystal_spheres3d": "KS-chosen tail gives alpha = 3.20 +- 0.19 in the densest region of "
    "the 8a monodisperse column (" + CAP + "phi = 0.606: a glass by "
    "the rule, no crystal)",
    "alpha_cutoff_spheres2d": (
        "reading A: alpha = 1.95 +- 0.07 above J_c = 1.5 over tau in [0.01, "
        "0.1] (" + CAP + "five seeds, asymptotic error; the rule's edge "
        "1.41)"
    ),
    "alpha_cutoff_b_spheres2d": (
        "reading B: alpha = 0.69 +- 0.05 above J_c = 1.5 (" + CAP + "five "
        "seeds x 10 blocks; <tau> = 1.9, far above the window)"
    ),
    "impulse_shape_spheres2d": (
        "beta = -1.00 below a tenth of the mode of P(|J|): no low-impulse "
        "upturn, and Vuong's test prefers neither law in the tail (" + CAP.rstrip(", ") + ")"
    ),
    "slope_dv_vy": "slope 0.758 [0.708, 0.809] (three seeds, 95% t-interval: 0.761, 0.758, "
    "0.756; not settled, the bound 0.74 inside) over the seven sweep points with a glass (p = "
    "0.4-0.995; "
    + CAP
    + "150 time units each); the three seeds pooled give 0.803 +- 0.005, the fit weighted by the "
    "seed spread of each point, which three seeds estimate poorly; the reflected fraction is "
    "0.48-0.50 at p = 0.01 and 0.1, far above p",
    "phi_bulk_poly01": "phi = 0.597 in the glass of the 8a 1% chute (" + CAP + "one seed), below "
    "0.64: no crystal",
    "freefall_accel": (
        "dv_y/dt = -0.954 [-0.956, -0.953] g over 47 slabs of the dilute stream ("
        + CAP
        + "16a, five seeds, 95% t-interval): closer to free fall than "
        "under the line (-0.81 g), 0.017 g short of the bound"
    ),
    "wall_weight": (
        "0.9179 [0.9175, 0.9182] of the weight on the side walls (" + CAP + "16a, "
        "five seeds, 95% t-interval): a slow plug takes less wall friction than "
        "the line's fast one (0.970)"
    ),
    "wall_weight_local": (
        "1.023 [1.021, 1.026] (" + CAP + "16a, five seeds, 95% t-interval); the "
        "stress balance closes to 1.030 there; the stream's load on the "
        "column top is 3.9 (P_yy peaks at 5.7 at 253a)"
    ),
    "pressure_jamming": (
        "ratio 1.45 [1.38, 1.52] to the free-volume form at phi_c = 0.64 ("
        + CAP
        + "16a, five seeds; 1.36 and 1.54 at phi_c = 0.635 and 0.645): the "
        "glass is at phi = 0.605, nearer phi_c, where the form is steep (it "
        "would hold at phi_c = 0.615, the mean over the glass's slabs)"
    ),
    "power_law_decade_spheres2d": (
        "the best decade, tau in [0.020, 0.20], changes alpha by "
        "0.091 +- "
        "0.043 (2.92 to 3.01; " + CAP + "five seeds), just above the "
        "rule's two errors (0.086); with two seeds it held"
    ),
}
CAUSE_CAPPED = {
    "alpha_window_disks": CURVATURE,
    "alpha_window_spheres2d": CURVATURE,
    "alpha_window_crystal_disks": UNKNOWN,
    "alpha_window_crystal_spheres2d": None,
    "alpha_window_crystal_spheres3d": SUSPECTED,  # the 8a column does not crystallize
    "power_law_decade_spheres2d": CURVATURE,
    "power_law_decade_spheres3d": CURVATURE,
    "alpha_glass_disks": CURVATURE,
    "alpha_glass_spheres2d": CURVATURE,
    "alpha_glass_spheres3d": CURVATURE,
    "alpha_crystal_disks": UNKNOWN,
    "alpha_crystal_spheres2d": None,
    "alpha_crystal_spheres3d": SUSPECTED,  # no crystal by the rule (phi 0.606)
    "alpha_cutoff_spheres2d": UNKNOWN,
    "alpha_cutoff_b_spheres2d": UNKNOWN,
    "impulse_shape_spheres2d": UNKNOWN,
    "slope_dv_vy": SUSPECTED,  # an 8a chute, and p is not the reflected fraction
    "phi_bulk_poly01": SUSPECTED,  # too narrow or too short to crystallize
    "freefall_accel": SUSPECTED,  # the lossy walls brake the stream (-1.05 g with reflecting walls)
    "wall_weight": SUSPECTED,  # a slower plug: the flux, not the rule, sets the wall share
    "wall_weight_local": UNKNOWN,
    "pressure_jamming": SUSPECTED,  # phi_c = 0.64 against a glass at 0.605
}


def deviation(key, rule):
    """(reason, cause state) of a check that does not reproduce under a rule, or None."""
    if rule == "line":
        c = CHECKS[key]
        return (c["deviation"], c["cause"]) if "deviation" in c else None
    if key in DEVIATIONS_CAPPED:
        return DEVIATIONS_CAPPED[key], CAUSE_CAPPED[key]
    return None
