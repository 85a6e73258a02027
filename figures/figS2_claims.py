"""Fig. S2, the claims as experiments (figures/claims.py): (a) alpha in the glass against the
restitution (constant mu, spheres in 2D) beside Eq. 2; (b) alpha against the radius spread;
(c) N(tau) in the most and the least ordered region of the dense column of one run (bond
order, figures/order.py); (d) N(tau) of the three geometries' glass against tau / <tau>.

    /usr/bin/python3 -m figures.figS2_claims --data paper/data --out results/committed/figures/figS2
"""
import argparse
import math
import os


from figures import checks_collisions as cc
from figures import checks_profiles as cp
from figures import claims_experiments as ce
from figures import runs
from figures import style
from figures.analysis.binning import centres
from figures.checks_collisions import glass_region
from figures.claims_rules import GEOMETRIES
from figures.published import ALPHA_GLASS, TAU_WINDOW

HERE = os.path.dirname(os.path.abspath(__file__))


ORDER_RUN = "spheres3d_mono"  # the run of panel (c): ordered and disordered glass regions


def band(ax, lo, hi, text):
    ax.axhspan(lo, hi, color="0.85", lw=0, zorder=0)
    ax.text(
        0.02,
        hi,
        text,
        transform=ax.get_yaxis_transform(),
        fontsize=style.SMALL,
        color="0.4",
        va="bottom",
    )


def seed1_alpha(d, run="spheres2d_poly15"):
    with ce.one_seed(d, run) as s1:
        return ce.glass_alpha(s1, run) if ce.has(s1, run) else None


def restitution_panel(ax, data):
    """Seed 1 of each constant mu against seed 1 of Eq. 2 run like them (claim_eq2tc)."""
    committed = ce.glass_alpha(data, "spheres2d_poly15")
    base = seed1_alpha(ce.variant_dir(data, ce.BASELINE))
    ax.axhline(committed.value, color="0.4", lw=0.8, ls="--", label="Eq. 2, committed (no TC)")
    if base:
        ax.axhspan(base.value - 0.12, base.value + 0.12, color=style.COLOURS[1], alpha=0.15, lw=0)
        ax.axhline(base.value, color=style.COLOURS[1], lw=0.8, label="Eq. 2, TC (seed 1)")
    pts = [
        (ce.variant_mu(data, v), a) for v in ce.MU if (a := seed1_alpha(ce.variant_dir(data, v)))
    ]
    if pts:
        ax.errorbar(
            [m for m, _ in pts],
            [a for _, (a, _) in pts],
            [e for _, (_, e) in pts],
            ls="none",
            **style.series(0),
            label=r"constant $\mu$ (seed 1)",
        )
    else:
        style.note(ax, "constant-mu runs not yet made")
    band(ax, *ALPHA_GLASS["tolerance"], "letter: 2.81")
    ax.set(xlabel=r"restitution $\mu$", ylabel=r"$\alpha$, $\tau\in[0.01,0.1]$", xlim=(0.4, 1.0))
    ax.legend(loc="center right")


def spread_panel(ax, data):
    for k, g in enumerate(("disks", "spheres2d")):
        run, pts = f"{g}_poly15", []
        for d in (
            ce.variant_dir(data, "claim_poly075"),
            data,
            ce.variant_dir(data, "claim_poly26"),
        ):
            if ce.has(d, run):
                a = ce.glass_alpha(d, run)
                half = runs.info(d, run)["scene"].polydispersity  # from the stored scene
                pts.append((half / math.sqrt(3), *a))  # std/mean of a uniform a(1 +- half)
        if pts:
            x, y, e = zip(*pts)
            ax.errorbar(x, y, e, ls="-", lw=0.6, **style.series(k), label=style.GEOMETRY[g])
    band(ax, *ALPHA_GLASS["tolerance"], "letter: 2.81")
    ax.set(xlabel="radius std / mean", ylabel=r"$\alpha$, $\tau\in[0.01,0.1]$")
    ax.legend(loc="center right")


def histogram(ax, d, run, region, k, label, scale=False):
    e, b = cc.tau_blocks(d, run, region)
    if b is None:
        return
    n = b.sum(axis=0)
    x, y = centres(e), runs.density(n, e) / n.sum()
    if scale:
        m = cc.mean_tau(e, b)
        x, y = x / m, y * m
    ax.plot(x, y, lw=0.9, color=style.COLOURS[k], label=label)


def column_order(d, run):
    """{region: ordered fraction} of the regions inside the dense column (profile phi > 0.5 at
    the region's centre), from the first seed's final state."""
    import numpy as np
    from figures import order
    from figures.claims_rules import ORDER, ORDER_HALF

    prof = cp.profile(d, run)
    path = runs.seed_files(d, run)[0]
    got = order.ordered(path, ORDER)
    if prof is None or got is None:
        return {}
    r, mask = got
    y, phi = prof["y"][0], np.nanmean(np.atleast_2d(prof["phi"]), axis=0)
    out = {}
    for k, c in order.region_centres(path).items():
        if np.interp(c[1], y, phi) > 0.5:
            out[k] = (order.fraction_near(r, mask, c, ORDER_HALF)[0], 0)
    return out


def order_panel(ax, data):
    o = column_order(data, ORDER_RUN)
    if not o:
        style.note(ax, "no snapshot")
        return
    hi, lo = max(o, key=lambda r: o[r][0]), min(o, key=lambda r: o[r][0])
    histogram(ax, data, ORDER_RUN, hi, 1, f"{style.region_name(hi)}, ordered {o[hi][0]:.2f}")
    histogram(ax, data, ORDER_RUN, lo, 2, f"{style.region_name(lo)}, ordered {o[lo][0]:.2f}")
    ax.axvspan(*TAU_WINDOW, color="0.92", lw=0, zorder=0)
    style.guide(ax, -4.0, 0.05, 3.0, decades=1.0, text=r"$\tau^{-4}$")
    ax.set(
        xscale="log",
        yscale="log",
        xlabel=r"$\tau\ (\sqrt{a/g})$",
        ylabel=r"$N(\tau)$",
        title="monodisperse 3D spheres",
    )
    ax.legend(loc="lower left")


def collapse_panel(ax, data):
    for k, g in enumerate(GEOMETRIES):
        run = f"{g}_poly15"
        _, region = glass_region(data, run)
        if region:
            histogram(ax, data, run, region, k, style.GEOMETRY[g], scale=True)
    style.guide(ax, -2.81, 10.0, 1e-3, decades=1.0, text=r"$x^{-2.81}$")
    ax.set(
        xscale="log",
        yscale="log",
        xlabel=r"$\tau / \langle\tau\rangle$",
        ylabel=r"$\langle\tau\rangle N(\tau)$",
        ylim=(1e-9, None),
    )
    ax.legend(loc="lower left")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", default=os.path.join(HERE, "..", "paper", "data"))
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    fig = style.figure("full", 4.6)
    axes = fig.subplots(2, 2).ravel()
    for ax, fn, letter in zip(
        axes, (restitution_panel, spread_panel, order_panel, collapse_panel), "abcd"
    ):
        fn(ax, a.data)
        style.label(ax, letter)
    fig.tight_layout()
    style.save(fig, a.out, "committed long runs and claim experiments (paper/data)")


if __name__ == "__main__":
    main()
