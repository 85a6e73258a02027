"""Measures the numbers of one figure from its reduced runs and sets them beside the published
ones (figures/published.py). Writes numbers.json (schema in figures/runs.py's readers):

    /usr/bin/python3 -m figures.measure --figure fig4 --runs DIR --scale quick --out fig4.json

A check's `pass` is true or false when the value could be measured, null when it could not (too
few counts or slabs: expected at the smoke scale).
"""
import argparse
import json
import math
import os

from figures import checks_collisions as cc
from figures import checks_profiles as cp
from figures import rules_summary
from figures import runs
from figures.analysis.errors import Measured
from figures.published import CHECKS, IMPULSE_TAIL_MIN, TAU_WINDOW, in_tolerance
from rules.scales import FIGURE_RUNS


GEOMETRIES = ("disks", "spheres2d", "spheres3d")


class Numbers:
    def __init__(self, scale):
        self.out = dict(
            scale=scale, glass_region={}, fluid_region={}, glass_y={}, fits={}, checks={}
        )

    def check(self, key, value, err=math.nan, rule_ok=True, **detail):
        """Records a check; value NaN: not measured (pass null)."""
        measured = value is not None and math.isfinite(value)
        ok = None
        if measured and rule_ok is not None:
            tol = CHECKS[key]["tolerance"]
            ok = bool(rule_ok and (tol is None or in_tolerance(key, value)))
        self.out["checks"][key] = dict(
            published=CHECKS[key]["published"],
            tolerance=CHECKS[key]["tolerance"],
            value=value if measured else None,
            err=err if err is not None and math.isfinite(err) else None,
            measured=measured,
            **{"pass": ok},
            **detail,
        )


def fig1(d, n):
    p15, p01 = cp.profile(d, "spheres3d_poly15"), cp.profile(d, "spheres3d_poly01")
    if p15 is not None:
        n.out["glass_y"]["spheres3d_poly15"] = cp.glass_y(p15)
        phi, err, slope = cp.phi_glass(p15)
        n.check(
            "phi_glass_poly15",
            phi,
            err,
            rule_ok=abs(slope) < 1e-4 if math.isfinite(slope) else None,
            slope=slope,
            glass_y=cp.glass_y(p15),
        )
        ratio, per_slab = cp.pressure_jamming(p15)
        n.out["fits"]["pressure_jamming_spheres3d"] = dict(
            phi_c=cp.PHI_C, ratio=ratio, slabs=per_slab
        )
        n.check(
            "pressure_jamming",
            ratio,
            phi_c=cp.PHI_C,
            phi_c_effective=per_slab["phi_c_effective"] if per_slab else None,
        )
        a, a_err, slabs = cp.free_fall(p15)
        n.check("freefall_accel", a, a_err, width=p15["box"][0], slabs=slabs)
        w, w_err = cp.wall_weight(d, "spheres3d_poly15")
        n.check("wall_weight", w, w_err, width=p15["box"][0])
        f, f_err, detail = cp.wall_weight_local(d, "spheres3d_poly15")
        n.check("wall_weight_local", f, f_err, width=p15["box"][0], **detail, **cp.top_load(p15))
    if p01 is not None:
        n.out["glass_y"]["spheres3d_poly01"] = cp.glass_y(p01)
        n.check("phi_bulk_poly01", cp.phi_bulk_min(p01), glass_y=cp.glass_y(p01))


def fig2(d, n):
    p15 = cp.profile(d, "spheres3d_poly15")
    if p15 is None:
        return
    thick, span = cp.fluid_layer(p15)
    h = cp.fluid_window(d, "spheres3d_poly15", span)
    coeffs, r2, h_used = cp.parabola(d, "spheres3d_poly15", h)
    if coeffs is not None:
        n.out["fits"]["parabola_fluid_spheres3d"] = dict(coeffs=coeffs, r2=r2, h=h_used)
    centre = 0.5 * (span[0] + span[1]) if math.isfinite(thick) else math.nan
    n.check(
        "fluid_layer",
        thick,
        rule_ok=(r2 >= 0.9) if math.isfinite(r2) else None,
        span=span,
        parabola_r2=r2,
        parabola_h=h_used,
        layer_centre=centre,
        parabola_offset=h_used - centre if h_used is not None else None,
    )
    chi2 = cp.plug_chi2(d, "spheres3d_poly15")
    n.check(
        "plug_profiles",
        chi2,
        rule_ok=chi2 < 3 if math.isfinite(chi2) else None,
        chi2_levels=cp.plug_chi2(d, "spheres3d_poly15", normalised=False),
    )


def fig3(d, n):
    """The dv-v_y slope over the sweep points that have a glass: phi of the plateau within
    checks_profiles.GLASS_DROP of the densest point's (the glass rule of one profile applied
    across the sweep); the fit over all points is recorded beside it, and each point's
    reflected fraction of sieve arrivals."""
    pts, errs, how, info = [], [], set(), []
    for p, run in runs.sweep(d):
        prof = cp.profile(d, run)
        gv = cp.glass_velocities(d, run)
        if prof is None or gv is None:
            continue
        y = cp.glass_y(prof)
        n.out["glass_y"][run] = y
        e, h = cp.glass_velocity_errors(d, run, y)
        pts.append((p, *gv))
        errs.append(e if e is not None else [math.nan] * 3)
        how.add(h)
        phi = cp.phi_glass(prof)[0]
        info.append(
            dict(phi=phi, reflected=rules_summary.one(runs.seed_files(d, run)[0])["reflected"])
        )
    densest = max((i["phi"] for i in info), default=math.nan)
    for i in info:
        i["glass"] = bool(i["phi"] >= densest - cp.GLASS_DROP)
    n.out["fits"]["sweep_points"] = [
        dict(p=p, vy=v, dv_full=a, dv_y=b, vy_err=e[0], dv_full_err=e[1], dv_y_err=e[2], **i)
        for (p, v, a, b), e, i in zip(pts, errs, info)
    ]
    glass = [i["glass"] for i in info]
    for name, col in (("slope_dv_vy_full", 2), ("slope_dv_vy_y", 3)):
        for tag, keep in (("", glass), ("_all", [True] * len(pts))):
            sel = [k for k, ok in enumerate(keep) if ok]
            n.out["fits"][name + tag] = cp.sweep_slopes(
                [pts[k][1] for k in sel],
                [pts[k][col] for k in sel],
                [errs[k][col - 1] for k in sel],
            )
    f, fa = n.out["fits"]["slope_dv_vy_full"], n.out["fits"]["slope_dv_vy_full_all"]
    n.check(
        "slope_dv_vy",
        f["slope"],
        f["slope_err"],
        slope_dv_y=n.out["fits"]["slope_dv_vy_y"]["slope"],
        points=f["points"],
        p=[q[0] for q, g in zip(pts, glass) if g],
        vy_range=[f["vy_min"], f["vy_max"]],
        vy_decades=f["decades"],
        slope_all=fa["slope"],
        slope_all_err=fa["slope_err"],
        points_all=fa["points"],
        slope_dv_y_all=n.out["fits"]["slope_dv_vy_y_all"]["slope"],
        neighbour_slopes=fa["neighbour_slopes"],
        neighbour_slope_errs=fa["neighbour_slope_errs"],
        weighted=f["weighted"],
        point_err_from=sorted(how),
        glass_phi_min=densest - cp.GLASS_DROP,
    )


def glass_region(d, n, run):
    """(profile, collision-time region nearest the middle of the glass: cc.glass_region),
    recorded in n; the region is None when the run has no glass, the whole result None when it
    has no file."""
    prof, region = cc.glass_region(d, run)
    if prof is None:
        return None
    n.out["glass_y"][run] = cp.glass_y(prof)
    if region is not None:
        n.out["glass_region"][run] = region
    return prof, region


def glass_fit(d, n, run, key):
    found = glass_region(d, n, run)
    if found is None:
        return
    prof, region = found
    if region is None:
        n.check(key, math.nan)
        return
    fit = cc.tau_power_law(d, run, region)
    if fit is None:
        n.check(key, math.nan, region=region)
        return
    n.out["fits"][key] = fit
    n.check(
        key,
        fit["alpha"],
        fit["alpha_err"],
        region=region,
        xmin=fit["xmin"],
        xmax=fit["xmax"],
        flat=fit["flat"],
        decades=fit["decades"],
        tau_slope_285=fit["tau_slope_285"],
        phi=cp.phi_glass(prof)[0],
    )


def window_fit(d, n, run, key):
    """alpha over published.TAU_WINDOW in the glass region, and alpha(tau) for the figure."""
    region = n.out["glass_region"].get(run)
    w = cc.tau_window(d, run, region, TAU_WINDOW) if region else None
    if w is None:
        n.check(key, math.nan, region=region)
        return None
    n.out["fits"][f"running_alpha_{run}"] = cc.tau_running(d, run, region)
    n.check(key, w["alpha"], w["alpha_err"], region=region, **w)
    return w


def decade_fit(d, n, run, key):
    region = n.out["glass_region"].get(run)
    t = cc.tau_decade(d, run, region) if region else None
    if t is None:
        n.check(key, math.nan, region=region)
    elif not t["found"]:
        n.check(key, math.nan, rule_ok=False, region=region, found=False)
    else:
        n.check(key, t["d"], t["d_err"], rule_ok=t["holds"], region=region, **t)


def fig4(d, n):
    for g in GEOMETRIES:
        glass_fit(d, n, f"{g}_poly15", f"alpha_glass_{g}")
        glass_fit(d, n, f"{g}_mono", f"alpha_crystal_{g}")
        window_fit(d, n, f"{g}_poly15", f"alpha_window_{g}")
        window_fit(d, n, f"{g}_mono", f"alpha_window_crystal_{g}")
        decade_fit(d, n, f"{g}_poly15", f"power_law_decade_{g}")
    prof, region = cc.fluid_region(d, "spheres3d_poly15")
    if prof is None:
        return
    if region is None:
        n.check("fluid_exponential", math.nan)
        return
    n.out["fluid_region"]["spheres3d_poly15"] = region
    ex = cc.fluid_exponential(d, "spheres3d_poly15", region)
    if ex is None:
        n.check("fluid_exponential", math.nan, region=region)
        return
    n.out["fits"]["exp_fluid_spheres3d"] = ex
    n.check(
        "fluid_exponential",
        ex["R"],
        rule_ok=ex["preferred"] == "exponential",
        region=region,
        p=ex["p"],
        preferred=ex["preferred"],
        tau0=ex["scale"],
        intervals=ex["n_total"],
        alpha_whole=ex["alpha_whole"],
        tail_start=ex.get("tail_xmin"),
        tail_fraction=ex["tail_n"] / ex["n_total"] if "tail_n" in ex else None,
        tail_R=ex.get("tail_R"),
        tail_preferred=ex.get("tail_preferred"),
        tail_tau0=ex.get("tail_scale"),
    )


def fig5(d, n):
    run = "spheres2d_poly15"
    found = glass_region(d, n, run)
    if found is None:
        return
    _, region = found
    if region is None:
        n.check("alpha_cutoff_spheres2d", math.nan)
        n.check("alpha_cutoff_b_spheres2d", math.nan)
        n.check("impulse_shape_spheres2d", math.nan)
        return
    tail = cc.impulse_tail(d, run, region, min_tail=IMPULSE_TAIL_MIN)
    up = cc.impulse_upturn(d, run, region, tail["mode"]) if tail else None
    if tail:
        n.out["fits"]["impulse_tail_spheres2d"] = tail
    if up:
        n.out["fits"]["impulse_upturn_spheres2d"] = up
    shape_ok = (
        None if not (tail and up) else bool(up["beta"] > 0 and tail["preferred"] == "exponential")
    )
    n.check(
        "impulse_shape_spheres2d",
        up["beta"] if up else math.nan,
        rule_ok=shape_ok,
        tail_preferred=tail["preferred"] if tail else None,
    )
    stored = cc.stored_cutoff(d, run, tail["jc"]) if tail else None
    jc = stored[1] if stored else (tail["jc"] if tail else None)
    fit = cc.cutoff_reading_a(d, run, region, jc, TAU_WINDOW) if tail else None
    fit_b = cc.cutoff_reading_b(d, run, region, stored[0], TAU_WINDOW) if stored else None
    if fit:
        n.out["fits"]["alpha_cutoff_spheres2d"] = fit
    if fit_b:
        n.out["fits"]["alpha_cutoff_b_spheres2d"] = fit_b
    common = dict(
        jc_rule=tail["jc"] if tail else None, jc=jc, region=region, window=list(TAU_WINDOW)
    )
    n.check(
        "alpha_cutoff_spheres2d",
        fit["alpha"] if fit else math.nan,
        fit["alpha_err"] if fit else math.nan,
        **common,
        jc_edge=fit["jc"] if fit else None,
        err_from=fit["err_from"] if fit else None,
        err_note=fit["err_note"] if fit else None,
        alpha_ks=fit["alpha_ks"] if fit else None,
        mean_tau=fit["mean_tau"] if fit else None,
        reading_b=fit_b["alpha"] if fit_b else None,
        reading_b_jc=fit_b["jc"] if fit_b else None,
    )
    n.check(
        "alpha_cutoff_b_spheres2d",
        fit_b["alpha"] if fit_b else math.nan,
        fit_b["alpha_err"] if fit_b else math.nan,
        **common,
        err_from=fit_b["err_from"] if fit_b else None,
        alpha_ks=fit_b.get("alpha_ks") if fit_b else None,
        mean_tau=fit_b["mean_tau"] if fit_b else None,
        reading_a=fit["alpha"] if fit else None,
    )


def run_costs(d, names):
    """{file stem: wall seconds, events, simulated time, collisions, box, grains, warm-up and
    measured duration, time blocks} of the runs of a figure."""
    out = {}
    for run in names:
        for path in runs.seed_files(d, run):
            sc, a = runs.scene(path), runs.attributes(path)
            blocks = runs.attributes(path, runs.CT).get("blocks", 0)
            out[os.path.basename(path)[:-3]] = dict(
                wall_seconds=float(a["wall_seconds"]),
                events=int(a["events"]),
                sim_time=float(a["sim_time"]),
                collisions=int(a["collisions"]),
                box=list(sc.box),
                grains=sc.grains,
                warmup=float(a["warmup"]),
                duration=float(a["duration"]),
                blocks=int(blocks),
            )
    return out


FIGURES = dict(fig1=fig1, fig2=fig2, fig3=fig3, fig4=fig4, fig5=fig5)


def clean(x):
    """JSON without NaN: non-finite floats become null."""
    if isinstance(x, float):
        return x if math.isfinite(x) else None
    if isinstance(x, Measured):  # as the (value, err) tuples it replaced
        return [clean(x.value), clean(x.err)]
    if isinstance(x, dict):
        return {k: clean(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [clean(v) for v in x]
    if hasattr(x, "item"):
        return clean(x.item())
    return x


def write_json(path, out):
    """Writes clean(out) to path through a temporary file (no half-written file on a kill)."""
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        json.dump(clean(out), f, indent=1, sort_keys=True)
    os.replace(tmp, path)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--figure", required=True, choices=sorted(FIGURES))
    ap.add_argument("--runs", required=True)
    ap.add_argument("--scale", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    n = Numbers(a.scale)
    FIGURES[a.figure](a.runs, n)
    n.out["runs_dir"] = a.runs
    n.out["runs"] = run_costs(a.runs, FIGURE_RUNS[a.figure](a.scale))
    write_json(a.out, n.out)


if __name__ == "__main__":
    main()
