"""Fig. 1: the 3D chute and its height profiles (spheres3d_poly01, spheres3d_poly15).

    /usr/bin/python3 -m figures.fig1_profiles --runs DIR --numbers numbers.json --out fig1

(a) grains of the last snapshot of spheres3d_poly01 within |z - L_z/2| < 2a, the whole chute
and, magnified, a window as wide as the chute at the top of its dense column (top); (b) phi(y),
1% dashed, 15% solid; (c) v_y(y); (d) a_y = u_y du_y/dy (inset |a_y|, log); (e) P_xx, P_yy
(inset: P / (D n kT) against phi with Donev's 1 / (1 - phi/phi_c)), all for 15%.
"""
import numpy as np
from matplotlib.collections import EllipseCollection
from matplotlib.patches import ConnectionPatch, Rectangle

from figures import checks_profiles as cp
from figures import runs
from figures import style

SLAB = 2.0  # half-depth of the rendered slab, a


def grains(ax, inf, snap, y=(-np.inf, np.inf)):
    """Circles of the true radius in x-y of the grains reaching into y[0] < y < y[1], grey level
    = depth z; the side walls in black."""
    lx, ly, lz = inf["box"]
    pos, r = snap["position"], snap["radius"]
    keep = (np.abs(pos[:, 2] - lz / 2) < SLAB) & (pos[:, 1] + r > y[0]) & (pos[:, 1] - r < y[1])
    ax.add_collection(
        EllipseCollection(
            2 * r[keep],
            2 * r[keep],
            0,
            units="xy",
            offsets=pos[keep, :2],
            offset_transform=ax.transData,
            array=pos[keep, 2],
            cmap="Greys",
            clim=(lz / 2 - 2 * SLAB, lz / 2 + SLAB),
            edgecolors="k",
            linewidths=0.1,
        )
    )
    for x in (0, lx):
        ax.plot([x, x], [0, ly], "k", lw=0.8)


def column_top(prof):
    """y of the top of the dense column: the highest slab whose phi exceeds the midpoint of the
    profile's maximum and its mean over the top quarter of the chute."""
    y, phi = prof["y"][0], prof["phi"][0]
    top = np.nanmean(phi[y > 0.75 * prof["box"][1]])
    return float(y[np.nonzero(phi > (np.nanmax(phi) + top) / 2)[0][-1]])


def chute(ax, zoom, runs_dir, run):
    """(a): the whole chute in ax, at true aspect; in `zoom` the window of its width (and of the
    zoom axes' aspect) centred on the top of the dense column, its place marked in ax."""
    inf, snap, prof = (
        runs.info(runs_dir, run),
        runs.snapshot(runs_dir, run),
        cp.profile(runs_dir, run),
    )
    if snap is None:
        for x in (ax, zoom):
            x.set_xticks([]), x.set_yticks([])
        style.note(zoom, f"no snapshot of {run}", x=0.5, y=0.5, ha="center")
        return
    lx, ly, _ = inf["box"]
    grains(ax, inf, snap)
    ax.plot([0, lx], [0, 0], color="0.3", lw=1.2, ls=(0, (1, 0.6)))
    ax.text(lx / 2, -0.01 * ly, "sieve", ha="center", va="top", fontsize=style.SMALL)
    ax.set(xlim=(-0.5, lx + 0.5), ylim=(-0.06 * ly, ly), aspect="equal", ylabel=r"$y$ ($a$)")
    ax.set_xticks([])  # the width is read on the zoom; y = 0 is the sieve's label
    ax.set_yticks([t for t in ax.get_yticks() if 0 < t <= ly])
    w, h = zoom.get_position().size * zoom.figure.get_size_inches()
    height = (lx + 1) * h / w
    y0 = min(max(column_top(prof) - height / 2, 0), ly - height) if prof else ly - height
    grains(zoom, inf, snap, (y0, y0 + height))
    zoom.set(xlim=(-0.5, lx + 0.5), ylim=(y0, y0 + height), aspect="equal")
    zoom.set_xticks([0, lx]), zoom.set_xlabel(r"$x$ ($a$)")
    zoom.yaxis.set_label_position("right"), zoom.yaxis.tick_right()
    ax.add_patch(Rectangle((-0.5, y0), lx + 1, height, fill=False, ec=style.COLOURS[2], lw=0.8))
    for yy in (y0, y0 + height):
        ax.figure.add_artist(
            ConnectionPatch(
                (lx + 0.5, yy),
                (-0.5, yy),
                "data",
                "data",
                axesA=ax,
                axesB=zoom,
                color=style.COLOURS[2],
                lw=0.5,
            )
        )


def curve(ax, y, m, e, **kw):
    """Line of seed means with a band of +- one standard error (when there are seeds)."""
    ax.plot(y, m, **kw)
    if np.isfinite(e).any():
        ax.fill_between(y, m - e, m + e, color=kw.get("color", "k"), alpha=0.2, lw=0)


def jamming_inset(ax, prof, nums):
    """Reduced pressure Z = P / (D n kT) against phi (checks_profiles.reduced_pressure) with
    Donev's 1 / (1 - phi/phi_c)."""
    fit = runs.fit(nums, "pressure_jamming_spheres3d", "phi_c")
    phic = fit["phi_c"] if fit else cp.PHI_C
    phi, z = cp.reduced_pressure(prof)
    ok = np.isfinite(z) & (z > 0) & (phi > 0) & (phi < phic)
    ins = style.inset(ax, [0.2, 0.52, 0.3, 0.42])
    ins.semilogy(phi[ok], z[ok], ".", ms=2, color="k")
    x = np.linspace(0, phic * 0.99, 100)
    ins.semilogy(x, 1 / (1 - x / phic), "-", color=style.COLOURS[1], lw=0.8)
    ins.set_xlabel(r"$\phi$", fontsize=style.SMALL, labelpad=1)
    ins.set_ylabel(r"$P/(Dnk_BT)$", fontsize=style.SMALL, labelpad=1)
    ins.set_xlim(0, 0.7), ins.set_xticks([0, 0.3, 0.6])
    ins.text(
        0.06,
        0.94,
        rf"$\phi_c={phic:.3g}$" + ("" if fit else " (assumed)"),
        transform=ins.transAxes,
        fontsize=style.SMALL,
        va="top",
    )


def main():
    a = runs.arguments(__doc__)
    nums = runs.numbers(a.numbers)
    fig = style.figure("full", 4.3)
    gs = fig.add_gridspec(
        2,
        3,
        width_ratios=[0.5, 1, 1],
        wspace=0.4,
        hspace=0.35,
        left=0.06,
        right=0.98,
        bottom=0.1,
        top=0.95,
    )
    sub = gs[:, 0].subgridspec(1, 2, wspace=0.3, width_ratios=[1, 3])
    a_whole, a_zoom = (fig.add_subplot(c) for c in sub)
    ax = [fig.add_subplot(gs[i, j]) for i in (0, 1) for j in (1, 2)]
    chute(a_whole, a_zoom, a.runs, "spheres3d_poly01")
    style.label(a_whole, "a")
    poly = {k: cp.profile(a.runs, k) for k in ("spheres3d_poly01", "spheres3d_poly15")}
    p15 = poly["spheres3d_poly15"]
    for k, ls, c in (("spheres3d_poly01", "--", 1), ("spheres3d_poly15", "-", 0)):
        if poly[k]:
            curve(
                ax[0],
                poly[k]["y"][0],
                *poly[k]["phi"],
                ls=ls,
                color=style.COLOURS[c],
                label=style.run_name(k),
            )
    if any(poly.values()):
        ax[0].legend(loc="lower left")
    ax[0].set_ylim(bottom=0)
    if p15:
        y = p15["y"][0]
        curve(ax[1], y, p15["velocity"][0][:, 1], p15["velocity"][1][:, 1], color="k")
        curve(ax[2], y, *p15["acceleration_y"], color="k")
        ins = style.inset(ax[2], [0.24, 0.52, 0.32, 0.42])
        ins.semilogy(y, np.abs(p15["acceleration_y"][0]), "k", lw=0.7)
        ins.axhline(1, color="0.5", ls=":", lw=0.7)
        ins.set_xlabel(r"$y$ ($a$)", fontsize=style.SMALL, labelpad=1)
        ins.set_ylabel(r"$|a_y|$ ($g$)", fontsize=style.SMALL, labelpad=1)
        pr, pe = p15["pressure"]
        curve(ax[3], y, pr[:, 0, 0], pe[:, 0, 0], color="k", label=r"$P_{xx}$")
        curve(
            ax[3], y, pr[:, 1, 1], pe[:, 1, 1], color=style.COLOURS[1], ls="--", label=r"$P_{yy}$"
        )
        ax[3].legend(loc="center right", bbox_to_anchor=(1, 0.32))
        jamming_inset(ax[3], p15, nums)
    else:
        for x in ax[1:]:
            style.note(x, "no spheres3d_poly15 run")
    ax[2].axhline(-1, color="0.6", ls=":", lw=0.7)
    ylab = [r"$\phi$", r"$v_y$ ($\sqrt{ga}$)", r"$dv_y/dt$ ($g$)", r"$P$ ($Mg/a^2$)"]
    for i, x in enumerate(ax):
        x.set_ylabel(ylab[i]), x.set_xlabel(r"$y$ ($a$)"), style.label(x, "bcde"[i])
    style.save(fig, a.out, style.source(a.numbers))


if __name__ == "__main__":
    main()
