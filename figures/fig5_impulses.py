"""Fig. 5: impulses and collision times in the glass of spheres2d_poly15 ("spheres in 2D").

    /usr/bin/python3 -m figures.fig5_impulses --runs DIR --numbers numbers.json --out fig5

(a) counts of (tau, |J|) on log bins, |J| of the collision that ends the interval, with the
cut-off J_c; (b) P(|J|) = n / (n_tot dJ), semi-log, with the exponential tail
P = (n_>/n_tot) e^(-(J - xmin)/s) / s and (inset, log-log) the low-|J| power law P ~ J^-beta;
(c) N(tau) of the intervals whose ending collision has |J| >= J_c (reading A) and of the intervals
between a grain's collisions above J_c (reading B), fits over the fixed tau window, guide -1.5.
"""
import numpy as np

from figures import runs
from figures import style

RUN = "spheres2d_poly15"


def cutoff(nums, je, nj):
    """(J_c, where it comes from): the fit's jc, the tail's start, else the median |J|."""
    for name, key in (
        ("alpha_cutoff_spheres2d", "jc"),
        ("impulse_tail_spheres2d", "jc"),
        ("impulse_tail_spheres2d", "xmin"),
    ):
        f = runs.fit(nums, name, key)
        if f:
            return f[key], "the stored cut-off nearest\nthe exp. tail's start"
    c = np.cumsum(nj)
    return je[np.searchsorted(c, 0.5 * c[-1]) + 1], "the median $|J|$ (no fit)"


def joint(ax, te, je, tj, jc):
    """log10 of the (tau, |J|) counts, cropped to the filled bins, and the line |J| = J_c."""
    with np.errstate(divide="ignore"):
        z = np.where(tj > 0, np.log10(tj), np.nan)
    m = ax.pcolormesh(te, je, z.T, cmap="Greys", shading="flat", rasterized=True)
    ax.set(xscale="log", yscale="log")
    rows, cols = np.nonzero(tj)
    ax.set_xlim(te[rows.min()] / 3, te[rows.max() + 1] * 3)
    ax.set_ylim(je[cols.min()] / 3, je[cols.max() + 1] * 3)
    bar = ax.figure.colorbar(m, ax=ax, pad=0.02, fraction=0.06)
    bar.set_label(r"$\log_{10}$ counts", labelpad=1)
    ax.axhline(jc, color="k", lw=0.8)


def impulses(ax, je, nj, nums):
    """P(|J|) density, semi-log; inset log-log with the low-|J| upturn."""
    P, J = runs.density(nj, je) / nj.sum(), np.sqrt(je[:-1] * je[1:])
    ax.semilogy(J, P, "k.", ms=2)
    ins = style.inset(ax, [0.55, 0.55, 0.42, 0.4])
    ins.loglog(J, P, "k.", ms=1)
    tail = runs.fit(nums, "impulse_tail_spheres2d", "scale")
    up = runs.fit(nums, "impulse_upturn_spheres2d", "beta", "xmax")
    lo = next((tail[k] for k in ("jc", "xmin") if tail and runs.finite(tail.get(k))), None)
    if lo is not None:
        s = tail["scale"]
        x = np.linspace(lo, J[np.isfinite(P)].max(), 50)
        y = nj[je[:-1] >= lo].sum() / nj.sum() * np.exp(-(x - lo) / s) / s
        ax.semilogy(x, y, **style.FIT, label=rf"$e^{{-|J|/{s:.3g}}}$, $|J|>{lo:.3g}$")
        ins.loglog(x, y, **style.FIT)
        ax.legend(loc="lower left")
    if up:
        lo = up["xmin"] if runs.finite(up.get("xmin")) else je[np.nonzero(nj)[0][0]]
        sel = (je[:-1] >= lo) & (je[1:] <= up["xmax"])
        amp = runs.power_law_amplitude(nj[sel].sum() / nj.sum(), up["beta"], lo, up["xmax"])
        x = np.geomspace(lo, up["xmax"], 20)
        ins.loglog(x, amp * x ** -up["beta"], **style.FIT)
        ins.text(
            0.05,
            0.05,
            rf"$|J|^{{{-up['beta']:.2f}}}$",
            transform=ins.transAxes,
            fontsize=style.SMALL,
            color=style.FIT["color"],
        )
    ax.set_xlim(0, je[np.nonzero(nj)[0][-1] + 1])


def above_cutoff(ax, te, je, tj, jc, nums, b_counts=None):
    """N(tau) = counts / dtau over the |J| bins above J_c (reading A), the intervals between
    retained collisions (reading B, the observer's cut-off) and all |J| in grey; fits over the
    window of published.TAU_WINDOW."""
    tau = np.sqrt(te[:-1] * te[1:])
    ax.loglog(tau, runs.density(tj.sum(1), te), color="0.7", lw=0.7, label="all $|J|$")
    n = tj[:, je[:-1] >= jc * (1 - 1e-9)].sum(1)
    N = runs.density(n, te)
    ax.loglog(tau, N, "k-", label=rf"A: $|J|\geq{jc:.3g}$")
    if b_counts is not None and b_counts.sum():
        ax.loglog(tau, runs.density(b_counts, te), "k--", lw=0.8, label=rf"B: $|J|>{jc:.3g}$ only")
    for name, ls in (("alpha_cutoff_spheres2d", "-"), ("alpha_cutoff_b_spheres2d", "--")):
        f = runs.fit(nums, name, "alpha", "lo", "hi", "n")
        if f:
            t = np.geomspace(f["lo"], f["hi"], 50)
            amp = runs.power_law_amplitude(f["n"], f["alpha"], f["lo"], f["hi"])
            ax.loglog(
                t,
                amp * t ** -f["alpha"],
                **dict(style.FIT, ls=ls),
                label=rf"{f.get('reading', '')} "
                rf"$\alpha={style.pm(f['alpha'], f.get('alpha_err'))}$",
            )
    if n.sum():
        median = tau[np.searchsorted(np.cumsum(n), 0.5 * n.sum())]
        full = np.isfinite(N)
        style.guide(
            ax,
            -1.5,
            median,
            3 * N[full][np.argmin(np.abs(np.log(tau[full] / median)))],
            label="slope $-1.5$",
        )
    ax.legend(loc="lower left")


def main():
    a = runs.arguments(__doc__)
    nums = runs.numbers(a.numbers)
    fig = style.figure("full", 2.6)
    ax = fig.subplots(
        1, 3, gridspec_kw=dict(wspace=0.5, left=0.07, right=0.99, bottom=0.16, top=0.88)
    )
    reg = runs.region(nums, "glass_region", RUN, "h100")
    fig.text(
        0.5,
        0.99,
        f"{style.run_name(RUN)}: the glass region at {style.region_name(reg)}",
        ha="center",
        va="top",
    )
    te, je = runs.edges(a.runs, RUN, "tau_log_edges"), runs.edges(a.runs, RUN, "impulse_edges")
    tj = runs.counts(a.runs, RUN, reg, "tau_impulse_counts")
    nj = runs.counts(a.runs, RUN, reg, "impulse_counts")
    if tj is None or not tj.sum() or not nj.sum():
        for x in ax:
            style.note(x, f"no collisions in {style.run_name(RUN, reg)}", x=0.5, y=0.5, ha="center")
    else:
        jc, origin = cutoff(nums, je, nj)
        joint(ax[0], te, je, tj, jc)
        impulses(ax[1], je, nj, nums)
        b = runs.fit(nums, "alpha_cutoff_b_spheres2d", "jc")
        cut = runs.edges(a.runs, RUN, "cutoffs")
        bc = None
        if b is not None and cut is not None and len(cut):
            k = int(np.argmin(np.abs(np.log(np.asarray(cut) / b["jc"]))))
            bc = runs.counts(a.runs, RUN, reg, "cutoff_tau_counts")[k]
        above_cutoff(ax[2], te, je, tj, jc, nums, bc)
        style.note(ax[0], f"$J_c={jc:.3g}$: {origin}", x=0.03, y=0.03, ha="left", va="bottom")
    for x, letter, xl, yl in zip(
        ax,
        "abc",
        (r"$\tau$ ($\sqrt{a/g}$)", r"$|J|$ ($M\sqrt{ga}$)", r"$\tau$ ($\sqrt{a/g}$)"),
        (
            r"$|J|$ ($M\sqrt{ga}$)",
            r"$P(|J|)$ ($1/M\sqrt{ga}$)",
            r"$N(\tau)$ (counts per unit $\tau$)",
        ),
    ):
        style.label(x, letter)
        x.set(xlabel=xl, ylabel=yl)
    style.save(fig, a.out, style.source(a.numbers))


if __name__ == "__main__":
    main()
