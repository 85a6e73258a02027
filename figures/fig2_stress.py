"""Fig. 2: shear stress and velocity across the chute (spheres3d_poly15, /observers/width).

    /usr/bin/python3 -m figures.fig2_stress --runs DIR --numbers numbers.json --out fig2

(a) P_xy(x) at the glass heights h = 50, 100, 150, 200 (filled markers, style.series 0-3); (b)
v_y(x) there and in the fluid (open black squares: the width window nearest the centre of the fluid
layer detected by measure.py, else h = 280) with the fitted parabola v_y = c0 + c1 x + c2 x^2.
Glass heights are those of a 400a chute, scaled by L_y / 400 in shorter ones.
"""
import numpy as np

from figures import runs
from figures import style

RUN = "spheres3d_poly15"
GLASS, FLUID = (50, 100, 150, 200), 280
FLUID_LOOK = dict(color="k", marker="s")


def pick(heights, ly, wanted):
    """Index of the width height nearest wanted * L_y / 400, if within 1% of L_y."""
    i = int(np.argmin(np.abs(heights - wanted * ly / 400)))
    return i if abs(heights[i] - wanted * ly / 400) < 0.01 * ly else None


def points(ax, x, m, e, i, filled, look, label, samples):
    """Row i of a width table with look = dict(color, marker), filled or open, bins that held a
    grain centre only, +- the seed error."""
    ok = np.isfinite(m[i]) & (samples[i] > 0)
    c, mk = look["color"], look["marker"]
    ax.errorbar(
        x[ok],
        m[i][ok],
        yerr=e[i][ok] if np.isfinite(e[i][ok]).any() else None,
        fmt=mk,
        ms=2.8,
        color=c,
        mfc=c if filled else "white",
        mew=0.6,
        ls="none",
        elinewidth=0.5,
        label=label,
    )


def main():
    a = runs.arguments(__doc__)
    nums = runs.numbers(a.numbers)
    fig = style.figure("full", 2.7)
    ax = fig.subplots(
        1, 2, gridspec_kw=dict(wspace=0.28, left=0.08, right=0.98, bottom=0.16, top=0.85)
    )
    for x, letter in zip(ax, "ab"):
        style.label(x, letter)
        x.set_xlabel(r"$x$ ($a$)")
    ax[0].set_ylabel(r"$P_{xy}$ ($Mg/a^2$)")
    ax[1].set_ylabel(r"$v_y$ ($\sqrt{ga}$)")
    w, inf = runs.observer(a.runs, RUN, "width"), runs.info(a.runs, RUN)
    if w is None:
        for x in ax:
            style.note(x, f"no {RUN} width profiles")
        style.save(fig, a.out, style.source(a.numbers))
        return
    x, heights, ly, n = w["x"][0], w["heights"][0], inf["box"][1], w["samples"][0]
    for k, h in enumerate(GLASS):
        i = pick(heights, ly, h)
        if i is not None:
            lab = rf"$h={heights[i]:g}a$"
            points(ax[0], x, *w["pxy"], i, True, style.series(k), lab, n)
            points(ax[1], x, *w["vy"], i, True, style.series(k), lab, n)
    par = runs.fit(nums, "parabola_fluid_spheres3d", "coeffs", "h")
    # the fluid window: the one measure.py fitted (nearest the detected layer's centre), else the
    # paper's h = 280 scaled
    i = int(np.argmin(np.abs(heights - par["h"]))) if par else pick(heights, ly, FLUID)
    xs = x
    if i is not None:
        xs = x[np.isfinite(w["vy"][0][i]) & (n[i] > 0)]
        points(ax[1], x, *w["vy"], i, False, FLUID_LOOK, rf"$h={heights[i]:g}a$ (fluid)", n)
    if par:
        xs = np.linspace(xs.min(), xs.max(), 200) if len(xs) else xs
        ax[1].plot(xs, np.polyval(par["coeffs"][::-1], xs), **style.FIT, label="parabola fit")
    ax[0].axhline(0, color="0.6", lw=0.5, ls=":")
    h, lab = ax[1].get_legend_handles_labels()  # lines (the parabola) come first: move it last
    k = 1 if par else 0
    if h:
        fig.legend(h[k:] + h[:k], lab[k:] + lab[:k], loc="upper center", ncol=6)
    note = f"$L_y = {ly:g}a$" + (": $h$ scaled by $L_y/400$" if ly != 400 else "")
    frac = runs.weight_on_walls(a.runs, RUN)
    if np.isfinite(frac):
        note += f"\nside walls carry {100 * frac:.1f}% of the weight"
    style.note(ax[0], note, x=0.03, ha="left")
    style.save(fig, a.out, style.source(a.numbers))


if __name__ == "__main__":
    main()
