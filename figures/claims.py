"""Every claim of the paper as a controlled experiment: the claim, the runs and measurement that
test it, a decision rule fixed before the value was computed, the measured result and a verdict.

    /usr/bin/python3 -m figures.claims --out paper/generated [--committed results/committed/numbers]

writes claims_table.tex and claims_summary.tex (macros listing the claims by verdict;
figures/claims_table.py). Claims the committed long runs (paper/data/) can answer are measured
there (figures/claims_committed.py, with the published checks of measure.py, read from
--committed or measured again); the claims that need runs of their own are measured on the
experiments of `snakemake --cores 2 claims` in paper/data/claims/<variant>/
(figures/claims_experiments.py; the variants are in config/config.yaml). The shared decision
rules and thresholds are in figures/claims_rules.py.
"""
import argparse
import os

from figures import runs
from rules import scales  # noqa:F401  (the claim variants of config/config.yaml)
from figures.claims_rules import (  # noqa:F401  (names the claims' rules re-export)
    ALPHA_CRYSTAL,
    CONTRADICTED,
    CUTOFF_WALL,
    ISOTROPIC,
    NOT_RUN,
    SEEDS,
    SUPPORTED,
    UNRESOLVED,
    combine,
    equal,
    result,
)
from figures.claims_committed import COMMITTED
from figures.claims_experiments import EXPERIMENTS
from figures import claims_table

HERE = os.path.dirname(os.path.abspath(__file__))


CLAIMS = {
    "restitution": dict(
        short=r"the independence of the restitution law",
        claim="N(tau) in the glass has the same power law for any restitution below 1, constant "
        "or velocity-dependent (Eq. 2)",
        experiment="spheres2d_poly15 with a constant mu = 0.5, 0.7, 0.9 (restitution.law = "
        "constant, the TC model at tc = 1e-4, 750 time units after the warm-up, "
        f"{SEEDS}; mu = 0.7 seed 1) against claim_eq2tc, Eq. 2 run like them (the "
        "same TC model, length and cubes at rest, seed 1): alpha over TAU_WINDOW in "
        "the region nearest the middle of each run's glass, seed 1 of each; the "
        "committed Eq. 2 runs (no TC, 1500 time units) beside",
        variants=["claim_eq2tc", "claim_mu05", "claim_mu07", "claim_mu09"],
        rule="(amended before the baseline claim_eq2tc ran: the committed Eq. 2 runs differ from "
        "the mu runs in the TC model and the length) alpha of seed 1 of every mu equal "
        "(shared rule) to seed 1 of claim_eq2tc",
    ),
    "geometries": dict(
        short=r"one glass exponent in the three geometries",
        claim="the glass exponent is the same in the three geometries",
        experiment="disks_poly15, spheres2d_poly15, spheres3d_poly15 (2 seeds each): alpha over "
        "TAU_WINDOW in the glass region (the published alpha_window checks)",
        rule="every pair of geometries equal (shared rule); KS-chosen tails recorded beside",
    ),
    "polydispersity": dict(
        short=r"7.5\% like 15\%, 1\% unlike monodisperse",
        claim="7.5% polydispersity gives the power laws of 15%; 1% differs from monodisperse",
        experiment="(a) disks_poly15 and spheres2d_poly15 with grains.polydispersity = 0.075, "
        f"{SEEDS}, against the committed 15% runs; (b) spheres3d_poly01 against "
        "spheres3d_mono (8a x 8a, 1 seed): alpha over TAU_WINDOW in each glass region",
        variants=["claim_poly075"],
        resolve=[("spheres3d_mono", {"width3d": 16.0}, 1, "")],
        rule="(a) alpha equal (shared rule) to the 15% runs; (b) supported if the two differ; "
        "if they do not and the monodisperse column did not crystallize (smallest bulk "
        "phi <= CRYSTAL_PHI_3D), not resolved at this size; else contradicted",
    ),
    "location": dict(
        short=r"independence of the region's place in the glass",
        claim="where in the glass the region lies does not change N(tau)",
        experiment="the 15% runs of the three geometries: alpha over TAU_WINDOW in every "
        "collision-time region whose height band lies inside the detected glass",
        rule="in each geometry every pair of regions equal (shared rule; errors from time "
        "blocks); supported if all three geometries pass",
    ),
    "distance": dict(
        short=r"the distance between collisions following $\tau$",
        claim="the distance between consecutive collisions has the power law of tau",
        experiment="the 15% runs, glass region: distance_counts (centre displacement between a "
        "grain's consecutive collisions) against tau_log_counts, each fitted over "
        "[3, 30] times its own mean (the fixed tau window has no distance analogue)",
        rule="in each geometry the two exponents equal (shared rule); supported if all three "
        "pass; KS-chosen tails recorded beside",
    ),
    "order": dict(
        short=r"$\alpha = 4$ where grains crystallized",
        claim="where the grains crystallized N(tau) has alpha = 4; a glass is disordered",
        experiment="the final state of every run with collision-time regions: bond order per "
        "grain (ORDER), the ordered fraction of the grains within ORDER_HALF of each "
        "region's centre, and the KS-chosen tail exponent of N(tau) (the window "
        "[0.01, 0.1] lies below a crystal's tail) in the ordered regions (ordered "
        "fraction > 0.5) and in the disordered ones (< 0.2) of the same run; 3D "
        "chutes narrower than WALL_TEMPLATE_3D not counted (their walls template "
        "the order)",
        rule="(amended before the regions' tails were computed) per run: the ordered regions' "
        "mean tail exponent against the published crystal tolerance (contradicted only "
        "outside it by more than SIGMAS errors); inside it, supported if it differs "
        "(shared rule) from the disordered regions'; not resolved where a run has no "
        "ordered or no disordered region, lies within SIGMAS errors of the tolerance or "
        "is a 3D chute narrower than WALL_TEMPLATE_3D; the ordered fraction of each glass "
        "recorded beside",
    ),
    "crystal": dict(
        short=r"$\alpha = 4$ for monodisperse grains",
        claim="monodisperse grains crystallize and give alpha = 4",
        experiment="disks_mono, spheres3d_mono (1 seed): the published crystal check read on "
        "the tail only, the KS-chosen tail (the window [0.01, 0.1] lies mostly "
        "below it: recorded beside); smallest bulk phi and width in 3D",
        runs=[(f"spheres2d_mono, {SEEDS}", 2)],
        resolve=[
            (
                "spheres2d_mono",
                {},
                2,
                "monodisperse spheres in 2D hit the front and back "
                "walls about a thousand times as often as polydisperse ones: config/config.yaml"
                " records about two core-hours per run",
            ),
            ("spheres3d_mono", {"width3d": 16.0}, 1, ""),
        ],
        rule="(amended after the window was found to lie below the tail; the KS tails were "
        "already in this table) per geometry: supported if the KS tail lies in the "
        f"published crystal tolerance {ALPHA_CRYSTAL['tolerance']}, contradicted if it "
        "lies outside by more than SIGMAS errors, else not resolved (the seeds that would "
        "decide named); in 3D not resolved if the column did not crystallize (smallest "
        "bulk phi <= CRYSTAL_PHI_3D) or the chute is narrower than WALL_TEMPLATE_3D",
    ),
    "states": dict(
        short=r"$N(\tau)$ telling fluid, crystal and glass apart",
        claim="N(tau) tells a fluid (exponential), a crystal (alpha = 4) and a glass (2.8) apart",
        experiment="fluid region of spheres3d_poly15 (published fluid_exponential); per "
        "geometry, a disordered polydisperse glass (bond order: ordered fraction of "
        "the glass < 0.2) against a crystal (> 0.5; in 3D also smallest bulk phi > "
        "CRYSTAL_PHI_3D in a chute at least WALL_TEMPLATE_3D wide) among the "
        "committed runs and the claim experiments: KS-chosen tails of their glass "
        "regions",
        resolve=[
            (
                "spheres3d_mono",
                {"width3d": 16.0},
                1,
                "a 3D crystal beside the disordered " "15% glass of the committed 16a runs",
            )
        ],
        rule="(amended before the pairs were sought: the 15% disks that served as the glass "
        "are half ordered) contradicted if the fluid check fails; else supported if in a "
        "geometry with both the glass and the crystal tails differ (shared rule), "
        "contradicted if they are equal, not resolved if no geometry has both",
    ),
    "impulses": dict(
        short=r"the shape of $P(|J|)$",
        claim="P(|J|) turns up at low |J| in the jammed state; the fluid too has an exponential "
        "tail",
        experiment="(a) the published impulse_shape check (spheres2d_poly15, glass); (b) "
        "impulse_tail in the fluid region of spheres3d_poly15 and spheres2d_poly15",
        rule="(a) the published rule (beta > 0 below a tenth of the mode, exponential tail "
        "preferred); (b) the tail start found by the KS test (not the KS minimum) and "
        "Vuong's test preferring the exponential, in both runs",
    ),
    "anisotropy": dict(
        short=r"the anisotropy of the fluctuations",
        claim="velocity fluctuations are anisotropic in the glass and in free fall, nearly "
        "isotropic in the fluid",
        experiment="spheres3d_poly15 (2 seeds): A = dv_y^2 / mean(dv_x^2, dv_z^2) of the slab "
        "profiles, averaged over the glass, the fluid layer and the falling slabs",
        rule=f"fluid: A inside {ISOTROPIC}; glass and free fall: A outside it by more than "
        "SIGMAS seed errors (by any amount when one seed gives no error); supported if "
        "all three hold",
    ),
    "kurtosis": dict(
        short=r"non-Maxwellian velocities",
        claim="the velocity distribution is not Maxwellian (kurtosis)",
        experiment="spheres3d_poly15 (2 seeds): kurtosis_vy of the slab profiles, taken about "
        "the slab's mean, averaged over the glass; beside, the share of the glass's "
        "v_y variance that the x-profile of the mean v_y carries (observers/width)",
        resolve=[
            (
                "spheres3d_poly15",
                {},
                2,
                "with <c_y^4> about the mean of x-z bins, an "
                "observer output the simulator does not write",
            )
        ],
        rule="(amended: K about the slab mean mixes the plug's profile across the chute into "
        "the distribution) not resolved while no fourth moment about a local mean is "
        "written; with one, supported if |K - 3| > max(SIGMAS seed errors, "
        "KURTOSIS_RESOLUTION) in the glass",
    ),
    "pressure": dict(
        short=r"the pressure near jamming",
        claim="the pressure approaches Donev's form D n kT / (1 - phi/phi_c) near jamming",
        experiment="spheres3d_poly15: the published pressure_jamming check",
        rule="the published tolerance (0.8, 1.2) on the ratio",
    ),
    "poly_reading": dict(
        short=r"our reading of ``15\% polydispersity''",
        claim="'15% polydispersity' is the half-width of a uniform radius distribution (our "
        "reading; std/mean = 0.087)",
        experiment="disks_poly15 with grains.polydispersity = 0.26 (std/mean = 0.15), "
        f"{SEEDS}, against the committed runs (half-width 0.15); spheres in 2D not "
        "run (cost); the one-sided reading (no radius above a) is not a distribution "
        "the simulator offers",
        variants=["claim_poly26"],
        rule="the reading whose disks glass alpha over TAU_WINDOW lies nearer the published "
        "2.81, in units of the published tolerance's half-width (the letter gives no 2D "
        "phi); not resolved if the two alphas are equal (shared rule); glass phi, column "
        "top and ordered fraction recorded beside (rule amended before the runs "
        "finished: phi dropped, spheres in 2D dropped)",
    ),
    "wall_hits": dict(
        short=r"the 1.5 law of wall hits above a cut-off",
        claim="the wall-hit intervals, the analogue of the experiment's transducer, give "
        "alpha = 1.5 above an impulse cut-off",
        experiment="spheres2d_poly15 (2 seeds), glass region (mid-width: its grains reach no "
        "side wall, so every wall hit is on the front/back walls): "
        "wall_cutoff_tau_counts at the stored cut-off nearest the start of the "
        "exponential tail of the wall-hit P(|J|) (published IMPULSE_CUTOFF_RULE), "
        "fitted over [3, 30] times their own mean, where their tail lies (the window "
        "[0.01, 0.1] lies below their mean: recorded beside)",
        rule="(amended before the relative window was fitted) not resolved if fewer than "
        "MIN_TAIL intervals fall in the relative window (the run length that would give "
        f"them named); else supported if alpha lies in {CUTOFF_WALL} (the published 1.5 "
        "tolerance), contradicted if outside it by more than SIGMAS errors, else not "
        "resolved",
    ),
}


# --- the published checks on paper/data (measure.py), read from numbers.json or measured ---


def committed_numbers(data, numbers_dir=None, figs=("fig1", "fig4", "fig5")):
    """{checks, fits, glass_region, fluid_region} of measure.py's figures on `data`: from
    numbers_dir/<fig>.json when given, else measured again."""
    import json
    from figures import measure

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


MEASURED = {**COMMITTED, **EXPERIMENTS}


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
    "geometries": "contradicted: alpha over tau in [0.01, 0.1] = 2.15 +- 0.01 (disks), 2.36 +- "
    "0.01 (spheres in 2D), 2.01 +- 0.01 (spheres in 3D, 16a wide; five seeds "
    "each): spread 0.35, bound 0.12; the KS tails 3.54, 3.42, 3.91 differ too",
    "distance": "contradicted in 3D on five seeds: over [3, 30] <tau> tau gives 3.28 +- 0.02 and "
    "the distance 3.12 +- 0.03 (spheres in 3D, 16a); disks 2.71 against 2.68, "
    "spheres in 2D 2.90 against 2.88 agree (with two seeds all three agreed)",
    "polydispersity": "not resolved at this size: (a) holds, 7.5% against 15% is 2.22 +- 0.01 "
    "against 2.16 +- 0.01 (disks) and 2.31 +- 0.01 against 2.35 +- 0.01 "
    "(spheres in 2D), bound 0.12; (b) 1% 1.76 +- 0.03 against monodisperse "
    "1.72 +- 0.02 (|diff| 0.04, bound 0.12), but the 8a x 8a monodisperse "
    "column did not reach phi 0.64 (smallest bulk phi 0.580)",
    "location": "contradicted: across the glass regions alpha runs 2.16-2.30 (disks, 4 "
    "regions), 2.35-2.63 (spheres in 2D, 4 regions), 2.00-2.06 (spheres in 3D, the "
    "3 regions of its glass 21-127a), errors 0.01-0.02; the highest region (h200) "
    "is the steepest for spheres in 2D",
    "crystal": "not resolved at this size: read on the tail, monodisperse disks give a KS tail "
    "of 3.68 +- 0.17 from tau = 0.063, outside (3.8, 4.2) by less than 3 errors "
    "(about 19 seeds of 1500 time units would decide; with cubes at rest the tail "
    "gave 3.92 +- 0.20, inside); the window [0.01, 0.1] (2.13 +- 0.01) lies mostly "
    "below the tail; the 8a 3D column did not crystallize (smallest bulk phi 0.580) "
    "and its order is the walls'; spheres in 2D not yet run",
    "states": "not resolved at this size: the fluid is exponential, but no geometry has both a "
    "disordered glass and a crystal: the least ordered 2D glasses are 0.46 (disks) "
    "and 0.38 (spheres in 2D) ordered by bond order, the 15% 3D glass 0.00 but no 3D "
    "column crystallized",
    "impulses": "contradicted in part (a): below a tenth of the mode P(|J|) falls as "
    "|J|^0.95 (beta = -0.95 +- 0.05, no upturn); (b) holds: the fluid's P(|J|) has "
    "an exponential tail (scale 1.88 from |J| = 8.9 in 3D, 1.78 from |J| = 10 in "
    "2D)",
    "anisotropy": "contradicted: A = dv_y^2 / mean(dv_x^2, dv_z^2) = 2.84 +- 0.10 in the glass, "
    "1.80 +- 0.01 in free fall (anisotropic, as claimed), but 1.77 +- 0.05 in the "
    "fluid layer, outside (0.8, 1.25)",
    "kurtosis": "not resolved at this size: K of v_y about the slab mean is 3.10 +- 0.04 in the "
    "glass (fluid 3.16 +- 0.06), but the x-profile of the mean v_y carries 45% of "
    "the glass's v_y variance and no fourth moment about a local mean is written",
    "order": "contradicted: read on the KS tails, the ordered regions (bond order; ordered "
    "fraction > 0.5) of the 15% spheres in 2D give 3.38 +- 0.07, of the 7.5% disks "
    "3.24 +- 0.14, below (3.8, 4.2) by more than 3 errors; the monodisperse disks "
    "(all ordered) give 3.76 +- 0.20, within 3 errors of it; the 8a 3D chutes not "
    "counted (order the walls'); the 15% 2D glasses are about half ordered (0.58, "
    "0.49), the 15% 3D glass not (0.00)",
    "poly_reading": "not resolved at this size: disks with radii in a(1 +- 0.15) give 2.16 +- "
    "0.01, with a std of 15% 2.14 +- 0.02: equal (bound 0.12), both 11 "
    "tolerances from 2.81",
    "wall_hits": "contradicted on five seeds: the cut front/back-wall intervals (J_c = 2, the "
    "KS rule) have a mean of 0.87, far above the window [0.01, 0.1]; over [3, 30] "
    "times that mean 1,316 intervals give alpha = 2.97 +- 0.06, not 1.5 (with two "
    "seeds only 99 intervals fell there and the claim was not resolved)",
}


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
        f.write(claims_table.table(a.data, CLAIMS, results))
    os.replace(tmp, os.path.join(a.out, "claims_table.tex"))
    tmp = os.path.join(a.out, "claims_summary.tex.tmp")
    with open(tmp, "w") as f:
        f.write(claims_table.summary(CLAIMS, results))
    os.replace(tmp, os.path.join(a.out, "claims_summary.tex"))


if __name__ == "__main__":
    main()
