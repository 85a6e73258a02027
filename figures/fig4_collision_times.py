"""Fig. 4: collision-time distributions N(tau), counts per unit tau (unnormalized).

    /usr/bin/python3 figures/fig4_collision_times.py --runs DIR --numbers numbers.json --out fig4

(a) semi-log, fluid region of spheres3d_poly15 on the stored bins (linear or logarithmic) with the
most bins per fitted tau0, with the exponential fitted to all the intervals and to the KS-chosen
tail, N = n e^(-(tau-xmin)/tau0) / (tau0 (1 - e^(-(xmax-xmin)/tau0))); (b) log-log, glass region of
the 15% polydisperse runs, guide slope -2.85; (c) the monodisperse (crystallized) runs, guide -4.
Power-law fits N = A tau^-alpha, A = n_tail (alpha-1) / (xmin^(1-alpha) - xmax^(1-alpha)).
"""
import numpy as np

import runs
import style

GEOMS = (("disks", "disks", "-."), ("spheres2d", "spheres in 2D", ":"),
         ("spheres3d", "3D spheres", "-"))
FIT = dict(color="tab:red", lw=0.8)


def bins_per_tau0(e, n, tau0):
    """(bins per tau0 at tau0, at the 99th percentile of the intervals) of a histogram."""
    c = np.cumsum(n) / n.sum()
    k99 = min(int(np.searchsorted(c, 0.99)), len(n) - 1)
    k0 = min(max(int(np.searchsorted(e, tau0)) - 1, 0), len(n) - 1)
    w = np.diff(e)
    return tau0 / w[k0], tau0 / w[k99]


def fluid_histogram(a, run, reg, tau0):
    """The stored N(tau) of the fluid region with the most bins per fitted tau0 where the
    intervals are (the 99th percentile): the linear or the logarithmic bins. Returns
    (edges, counts, name, bins per tau0 at tau0 and at the 99th percentile) or None."""
    best = None
    for name in ("tau_lin", "tau_log"):
        n, e = runs.counts(a.runs, run, reg, f"{name}_counts"), runs.edges(a.runs, run,
                                                                          f"{name}_edges")
        if n is None or e is None or not n.sum():
            continue
        per = bins_per_tau0(e, n, tau0) if tau0 else (np.nan, np.nan)
        if best is None or (np.isfinite(per[1]) and per[1] > best[3][1]):
            best = (e, n, name, per)
    return best


def fluid_panel(ax, a, nums):
    """Semi-log N(tau) of the fluid region on the stored bins finest at the fitted tau0, with the
    exponential fitted to every interval (the judgement) and the KS-chosen tail fit."""
    run = "spheres3d_poly15"
    reg = runs.region(nums, "fluid_region", run, "h280")
    f = runs.fit(nums, "exp_fluid_spheres3d", "scale", "xmin", "xmax", "n")
    got = fluid_histogram(a, run, reg, f["scale"] if f else None)
    if got is None:
        style.note(ax, f"no intervals in {run} {reg}", x=0.5, y=0.5, ha="center")
        return
    e, n, name, per = got
    last = np.nonzero(n)[0][-1] + 1
    mid = (np.sqrt(e[:-1] * e[1:]) if name == "tau_log" else 0.5 * (e[:-1] + e[1:]))[:last]
    lab = f"{run}, {reg}"
    if np.all(np.isfinite(per)):
        lab += f"\n{per[0]:.0f} bins per $\\tau_0$ at $\\tau_0$, {per[1]:.1f} at 99%"
    ax.semilogy(mid, runs.density(n, e)[:last], "k.", ms=2, label=lab)
    if f:
        for (t0, lo, hi, cnt), ls, what in (((f["scale"], f["xmin"], f["xmax"], f["n"]), "-",
                                             "all intervals"),
                                            ((f.get("tail_scale"), f.get("tail_xmin"),
                                              f.get("tail_xmax"), f.get("tail_n")), "--", "tail")):
            if not all(runs.finite(v) for v in (t0, lo, hi, cnt)):
                continue
            t = np.linspace(lo, hi, 100)
            amp = cnt / (t0 * -np.expm1(-(hi - lo) / t0))
            ax.semilogy(t, amp * np.exp(-(t - lo) / t0), **dict(FIT, ls=ls),
                        label=rf"exp., {what}: $\tau_0={t0:.3g}$")
    ax.set_xlim(0, e[last])
    ax.legend(loc="upper right", fontsize=5.5)


def log_panel(ax, a, nums, poly, kind, slope):
    """Glass-region N(tau) of each geometry, shifted by powers of ten, with its fit."""
    anchor, low = None, np.inf  # (x0, tau, N) of the topmost curve: where the guide goes
    for k, (geom, name, ls) in enumerate(GEOMS):
        run = f"{geom}_{poly}"
        reg = runs.region(nums, "glass_region", run, "h100")
        n, e = runs.counts(a.runs, run, reg, "tau_log_counts"), runs.edges(a.runs, run,
                                                                          "tau_log_edges")
        if n is None or not n.sum():
            continue
        tau, N = np.sqrt(e[:-1] * e[1:]), runs.density(n, e)
        shift = 10.0 ** (2 * k - np.round(np.log10(n.sum())))  # ~ density x 100^k
        f = runs.fit(nums, f"alpha_{kind}_{geom}", "alpha", "xmin", "xmax", "n_tail")
        lab = rf"{name}, {reg} ($\times10^{{{np.log10(shift):.0f}}}$)"
        if f:
            lab += rf": $\alpha={style.pm(f['alpha'], f.get('alpha_err'))}$"
        ax.loglog(tau, N * shift, "k", ls=ls, label=lab)
        if f:
            t = np.geomspace(f["xmin"], f["xmax"], 50)
            amp = runs.power_law_amplitude(f["n_tail"], f["alpha"], f["xmin"], f["xmax"])
            ax.loglog(t, amp * t ** -f["alpha"] * shift, **FIT)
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
    ax.set_ylim(bottom=low * 1e-3)  # room for the legend below the curves
    ax.legend(loc="lower left", fontsize=5.5, title=r"shifted by $\times10^n$; red: fits",
              title_fontsize=5.5)


def main():
    a = runs.arguments(__doc__)
    nums = runs.numbers(a.numbers)
    fig = style.figure("full", 2.6)
    ax = fig.subplots(1, 3, gridspec_kw=dict(wspace=0.3, left=0.07, right=0.99, bottom=0.16,
                                             top=0.93))
    fluid_panel(ax[0], a, nums)
    log_panel(ax[1], a, nums, "poly15", "glass", -2.85)
    log_panel(ax[2], a, nums, "mono", "crystal", -4)
    for x, letter in zip(ax, "abc"):
        style.label(x, letter)
        x.set_xlabel(r"$\tau$ ($\sqrt{a/g}$)")
    ax[0].set_ylabel(r"$N(\tau)$ (counts per unit $\tau$)")
    style.save(fig, a.out, style.source(a.numbers))


if __name__ == "__main__":
    main()
