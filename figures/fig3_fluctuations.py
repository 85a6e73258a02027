"""Fig. 3: velocity fluctuations against flow velocity in the glass, one point per sieve p.

    /usr/bin/python3 -m figures.fig3_fluctuations --runs DIR --numbers numbers.json --out fig3

Each sweep run is averaged over the slabs of its glass (numbers glass_y, else the slabs with phi
within 0.02 of its maximum): stars dv = (dv_x^2 + dv_y^2 + dv_z^2)^(1/2), triangles dv = dv_y,
against |v_y| (slab means of each, as measure.py fits them). Fitted lines
log10 dv = intercept + slope log10 |v_y|; grey: slope 2/3. The sieve p of each run labels its
points, in order of |v_y| alternately above the star and below the triangle, with the reflected
fraction of the sieve's arrivals after a slash where it differs from p by more than 0.02. Open
markers: points without a glass by measure.py's rule (left out of the fits).
"""
import numpy as np

from figures import runs
from figures import style

SERIES = (
    (
        "full",
        "*",
        r"$\delta v=(\delta v_x^2+\delta v_y^2+\delta v_z^2)^{1/2}$",
        5,
        "-",
        style.COLOURS[0],
    ),
    ("y", "^", r"$\delta v=\delta v_y$", 3.5, "--", style.COLOURS[1]),
)


def glass_point(prof, y_range):
    """(<|v_y|>, <dv_full>, <dv_y>), means over the glass slabs (NaN if there are none)."""
    y, phi = prof["y"][0], prof["phi"][0]
    if runs.finite(y_range):
        sel = (y >= y_range[0]) & (y <= y_range[1])
    else:
        sel = phi >= np.nanmax(phi) - 0.02 if np.any(phi > 0) else np.zeros(y.shape, bool)
    var, vy = prof["fluctuation"][0][sel], prof["velocity"][0][sel, 1]
    if not np.isfinite(var).all(axis=1).any():
        return np.nan, np.nan, np.nan
    return (
        np.nanmean(np.abs(vy)),
        np.nanmean(np.sqrt(var.sum(axis=1))),
        np.nanmean(np.sqrt(var[:, 1])),
    )


def main():
    a = runs.arguments(__doc__)
    nums = runs.numbers(a.numbers)
    fig = style.figure("column", 2.6)
    ax = fig.add_axes([0.17, 0.16, 0.79, 0.8])
    pts, sections = [], set()
    for p, run in runs.sweep(a.runs):
        prof, inf = runs.observer(a.runs, run, "profiles"), runs.info(a.runs, run)
        if prof is not None:
            pts.append((p, *glass_point(prof, nums.get("glass_y", {}).get(run))))
            sections.add(r"%g\times%g" % (inf["box"][0], inf["box"][2]))
    pts = np.array(pts, float).reshape(-1, 4)
    ok = np.all(np.isfinite(pts[:, 1:]), axis=1) & (pts[:, 1] > 0)
    sp = {q["p"]: q for q in nums.get("fits", {}).get("sweep_points", [])}
    glass = np.array([sp.get(p, {}).get("glass", True) for p in pts[:, 0]], bool)
    for col, (name, marker, lab, ms, ls, c) in enumerate(SERIES, start=2):
        good = ok & (pts[:, col] > 0)
        ax.loglog(
            pts[good & glass, 1],
            pts[good & glass, col],
            marker,
            color=c,
            ms=ms,
            ls="none",
            label=lab,
        )
        ax.loglog(
            pts[good & ~glass, 1],
            pts[good & ~glass, col],
            marker,
            color=c,
            mfc="white",
            ms=ms,
            ls="none",
        )
        f = runs.fit(nums, f"slope_dv_vy_{name}", "slope", "intercept")
        if f and good.any():
            v = np.geomspace(pts[good, 1].min(), pts[good, 1].max(), 20)
            ax.loglog(
                v,
                10 ** f["intercept"] * v ** f["slope"],
                color=c,
                ls=ls,
                lw=0.7,
                label=f"fit: slope ${style.pm(f['slope'], f.get('slope_err'))}$",
            )
    if ok.any():
        x0, y0 = np.exp(np.mean(np.log(pts[ok, 1]))), np.exp(np.mean(np.log(pts[ok, 2])))
        span = np.log10(pts[ok, 1].max() / pts[ok, 1].min())
        style.guide(ax, 2 / 3, x0, 1.3 * y0, decades=span + 0.2, text="2/3")
        for k, (p, v, full, dvy) in enumerate(pts[ok][np.argsort(pts[ok][:, 1])]):
            above = k % 2 == 0
            r = sp.get(p, {}).get("reflected")
            text = f"{p:g}" + (f"/{r:.2f}" if r is not None and abs(r - p) > 0.02 else "")
            ax.annotate(
                text,
                (v, full if above else dvy),
                xytext=(0, 5 if above else -5),
                textcoords="offset points",
                fontsize=style.SMALL,
                ha="center",
                va="bottom" if above else "top",
            )
    else:
        style.note(ax, "no sweep runs with a glass", x=0.5, y=0.5, ha="center")
    ax.set_xlabel(r"$|v_y|$ ($\sqrt{ga}$)")
    ax.set_ylabel(r"$\delta v$ ($\sqrt{ga}$)")
    title = (
        (
            "sweep runs "
            + ", ".join(f"${s}\\,a^2$" for s in sorted(sections))
            + "; labels: sieve $p$/reflected fraction"
        )
        if sections
        else None
    )
    if ok.any():  # room for the labels above the top star and the legend below the points
        ax.set_ylim(pts[ok, 3].min() / 6, pts[ok, 2].max() * 1.6)
    ax.legend(loc="lower right", title=title)
    style.plain_log_ticks(ax)
    style.save(fig, a.out, style.source(a.numbers))


if __name__ == "__main__":
    main()
