"""Fig. 4: collision-time distributions N(tau), counts per unit tau (unnormalized).

    /usr/bin/python3 -m figures.fig4_collision_times --runs DIR --numbers numbers.json --out fig4

(a) semi-log, fluid region of spheres3d_poly15 over SPAN fitted tau0 (inset: every interval),
with the exponential fitted to all the intervals and to the KS-chosen tail,
N = n e^(-(tau-xmin)/tau0) / (tau0 (1 - e^(-(xmax-xmin)/tau0))). Its bins are the logarithmic
ones (per_decade a decade, from [0, tau_min) for the underflow on; the linear bins,
linear_max / linear_bins = 0.1 wide, span a few tau0) merged from the left into bins at least
tau0 / PER_TAU0 wide, the wider ones kept: N = counts / width of each merged bin (tau0: the fit's,
else the mean interval). (b)
log-log, glass region of the 15% polydisperse runs, guide slope -2.85; (c) the monodisperse
(crystallized) runs, guide -4. Power-law fits N = A tau^-alpha,
A = n_tail (alpha-1) / (xmin^(1-alpha) - xmax^(1-alpha)).
"""
import numpy as np

from figures import runs
from figures import style

GEOMS = (("disks", "-.", 1), ("spheres2d", ":", 3), ("spheres3d", "-", 0))  # line, colour
SPAN, PER_TAU0 = 12, 5


def merged(e, n, width):
    """(edges, counts) of the bins e, n merged from the left into bins at least `width` wide
    (the last one what is left); bins wider than `width` stay as they are."""
    keep = [0]
    for k in range(1, len(e)):
        if e[k] - e[keep[-1]] >= width:
            keep.append(k)
    if keep[-1] != len(e) - 1:
        keep.append(len(e) - 1)
    c = np.concatenate([[0], np.cumsum(n)])
    return e[keep], np.diff(c[keep])


def exponentials(ax, f, lo_x, hi_x):
    """The exponential fits of all the intervals and of the tail, within [lo_x, hi_x]."""
    for (t0, lo, hi, cnt), ls, what in (
        ((f["scale"], f["xmin"], f["xmax"], f["n"]), "-", "all intervals"),
        (
            (f.get("tail_scale"), f.get("tail_xmin"), f.get("tail_xmax"), f.get("tail_n")),
            "--",
            "tail",
        ),
    ):
        if not all(runs.finite(v) for v in (t0, lo, hi, cnt)) or max(lo, lo_x) >= min(hi, hi_x):
            continue
        t = np.linspace(max(lo, lo_x), min(hi, hi_x), 100)
        amp = cnt / (t0 * -np.expm1(-(hi - lo) / t0))
        ax.semilogy(
            t,
            amp * np.exp(-(t - lo) / t0),
            **dict(style.FIT, ls=ls),
            label=rf"exp., {what}: $\tau_0={t0:.3g}$",
        )


def fluid_panel(ax, a, nums):
    """Semi-log N(tau) of the fluid region over SPAN tau0 on the merged logarithmic bins, with
    the exponential fitted to every interval (the judgement) and the KS-chosen tail fit; the
    inset shows every interval and both fits."""
    run = "spheres3d_poly15"
    reg = runs.region(nums, "fluid_region", run, "h280")
    f = runs.fit(nums, "exp_fluid_spheres3d", "scale", "xmin", "xmax", "n")
    n, e = (
        runs.counts(a.runs, run, reg, "tau_log_counts"),
        runs.edges(a.runs, run, "tau_log_edges"),
    )
    if n is None or e is None or not n.sum():
        style.note(ax, f"no intervals in {style.run_name(run, reg)}", x=0.5, y=0.5, ha="center")
        return
    under = runs.counts(a.runs, run, reg, "tau_log_underflow")  # [0, tau_min)
    n, e = np.concatenate([[under or 0], n]), np.concatenate([[0], e])
    mid = 0.5 * (e[:-1] + e[1:])
    tau0 = f["scale"] if f else float(np.sum(n * mid) / n.sum())  # else the mean interval
    e, n = merged(e, n, tau0 / PER_TAU0)
    last = np.nonzero(n)[0][-1] + 1
    e, n = e[: last + 1], n[:last]
    N = runs.density(n, e)
    ins = style.inset(ax, [0.56, 0.56, 0.41, 0.41])
    for x, hi in ((ax, SPAN * tau0), (ins, e[-1])):
        x.stairs(
            N,
            e,
            color="k",
            lw=0.7,
            baseline=None,
            label=f"{style.run_name(run, reg)}\nbins $\\geq\\tau_0/{PER_TAU0}$ wide",
        )
        if f:
            exponentials(x, f, 0, hi)
        shown = np.isfinite(N) & (e[:-1] < hi)
        x.set(yscale="log", xlim=(0, hi), ylim=(np.nanmin(N[shown]) / 3, np.nanmax(N) * 3))
    ax.set_ylim(bottom=np.nanmin(N[np.isfinite(N) & (e[:-1] < SPAN * tau0)]) / 100)  # legend
    ins.set_xlabel(r"$\tau$", fontsize=style.SMALL, labelpad=1)
    ax.legend(loc="lower left")


def log_panel(ax, a, nums, poly, kind, slope, title):
    """Glass-region N(tau) of each geometry, shifted by powers of ten, with its fit."""
    anchor, low = None, np.inf  # (x0, tau, N) of the topmost curve: where the guide goes
    for k, (geom, ls, c) in enumerate(GEOMS):
        run = f"{geom}_{poly}"
        reg = runs.region(nums, "glass_region", run, "h100")
        n = runs.counts(a.runs, run, reg, "tau_log_counts")
        e = runs.edges(a.runs, run, "tau_log_edges")
        if n is None or not n.sum():
            continue
        tau, N = np.sqrt(e[:-1] * e[1:]), runs.density(n, e)
        shift = 10.0 ** (2 * k - np.round(np.log10(n.sum())))  # ~ density x 100^k
        f = runs.fit(nums, f"alpha_{kind}_{geom}", "alpha", "xmin", "xmax", "n_tail")
        lab = (
            f"{style.GEOMETRY[geom]}, {style.region_name(reg)}, "
            rf"$\times10^{{{np.log10(shift):.0f}}}$"
        )
        if f:
            lab += "\n" + rf"$\alpha={style.pm(f['alpha'], f.get('alpha_err'))}$"
        ax.loglog(tau, N * shift, color=style.COLOURS[c], ls=ls, label=lab)
        if f:
            t = np.geomspace(f["xmin"], f["xmax"], 50)
            amp = runs.power_law_amplitude(f["n_tail"], f["alpha"], f["xmin"], f["xmax"])
            ax.loglog(t, amp * t ** -f["alpha"] * shift, **style.FIT)
        q90 = tau[np.searchsorted(np.cumsum(n), 0.9 * n.sum())]  # 90% of the intervals below
        anchor = (np.sqrt(f["xmin"] * f["xmax"]) if f else q90, tau, N * shift)
        low = min(low, np.nanmin(N * shift))
    if anchor is None:
        style.note(ax, "no intervals in the glass regions", x=0.5, y=0.5, ha="center")
        return
    x0, tau, N = anchor
    full = np.isfinite(N)
    y0 = 3 * N[full][np.argmin(np.abs(np.log(tau[full] / x0)))]  # nearest non-empty bin
    style.guide(ax, slope, x0, y0, text=f"slope ${slope:g}$")
    ax.set_ylim(bottom=low * 1e-4)  # room for the legend below the curves
    ax.set_xlim(right=ax.get_xlim()[1] * 10)  # and for the guide's label right of it
    ax.legend(loc="lower left", title=f"{title}; fits in vermillion")


def main():
    a = runs.arguments(__doc__)
    nums = runs.numbers(a.numbers)
    fig = style.figure("full", 2.6)
    ax = fig.subplots(
        1, 3, gridspec_kw=dict(wspace=0.3, left=0.07, right=0.99, bottom=0.16, top=0.93)
    )
    fluid_panel(ax[0], a, nums)
    log_panel(ax[1], a, nums, "poly15", "glass", -2.85, "15% poly.")
    log_panel(ax[2], a, nums, "mono", "crystal", -4, "monodisperse")
    for x, letter in zip(ax, "abc"):
        style.label(x, letter)
        x.set_xlabel(r"$\tau$ ($\sqrt{a/g}$)")
    ax[0].set_ylabel(r"$N(\tau)$ (counts per unit $\tau$)")
    for x in ax[1:]:
        x.set_ylabel(r"$N(\tau)\times10^n$ (counts per unit $\tau$)")
    style.save(fig, a.out, style.source(a.numbers))


if __name__ == "__main__":
    main()
