"""Fig. S1, what accuracy costs: (a-d) rms error of each headline result against the reference
versus wall-clock time, with the 1/sqrt(T) expectation and the fitted model; (e) wall-clock time
per simulated time unit against the number of grains; (f) speed-up against bias for each shortcut;
(g) N(tau) in the glass under the TC model against the exact runs, t_c marked.

    /usr/bin/python3 -m figures.figS1_accuracy --study paper/data/accuracy.json --out PREFIX
"""
import argparse
import json

import numpy as np

from figures import style
from figures.analysis import cost
from figures.analysis.binning import centres


MARK = {"alpha": "o", "phi": "s", "wall": "^"}
SHORT = {"alpha": r"$\alpha$", "phi": r"$\phi$", "wall": "wall share"}


def error_panel(ax, study, key, em):
    errs = cost.errors(study, key, study["runs"])
    T = np.array(sorted(errs))
    rms = np.array([errs[t][0] for t in T])
    n = np.array([errs[t][3] for t in T])
    wall = np.array([errs[t][2] for t in T])
    held = [t for t in T if f"{cost.MAIN}_T{t:g}" in cost.HELD_OUT]
    ax.errorbar(
        wall,
        rms,
        yerr=rms / np.sqrt(2 * n),
        fmt="o",
        color="k",
        ms=3,
        label="grid (rms over seeds)",
    )
    for t in held:
        k = list(T).index(t)
        ax.plot(
            wall[k],
            rms[k],
            "o",
            mfc="none",
            mec=style.COLOURS[2],
            mew=1,
            ms=6,
            label="held out of the fit",
        )
    x = np.geomspace(wall.min() / 1.5, wall.max() * 3, 50)
    ax.plot(x, rms[0] * np.sqrt(wall[0] / x), **style.GUIDE, label=r"$\propto T^{-1/2}$")
    tt = x / wall[-1] * T[-1]
    ax.plot(
        x,
        [em.rms(key, t) for t in tt],
        "--",
        color=style.COLOURS[1],
        lw=0.8,
        label="model $A/T + B^2$",
    )
    ref_err = study["reference"].get(f"{key}_err")
    if ref_err:
        ax.axhline(ref_err, color="0.5", lw=0.6, ls=":", label="reference's own error")
    ax.set(xscale="log", yscale="log", xlabel="wall-clock time per run (s)", ylabel="rms error")
    ax.set_title(cost.LABEL[key], loc="right")  # right-aligned: clear of the panel label


def cost_panel(ax, study, cm):
    for k, (prefix, lab) in enumerate((("disks", "disks"), ("sweep", r"3D sweep, $8a\times8a$"))):
        rs = [
            r
            for r in study["runs"]
            if r["name"].startswith(prefix) and r["shortcut"] is None and r["T"] >= 15
        ]
        N = np.array([r["grains"] for r in rs])
        c = np.array([r["wall_seconds"] / r["sim_time"] for r in rs])
        ax.plot(N, c, ls="none", mfc="none", **style.series(k), label=lab)
    rs = [r for r in study["runs"] if r["name"].startswith("disks") and r["shortcut"] is None]
    Ns = np.geomspace(min(r["grains"] for r in rs) / 1.3, max(r["grains"] for r in rs) * 1.3, 30)
    ax.plot(
        Ns,
        [cm.wall(n, 1.0, 32 * n / 2400, 400) - cm.per_event[2]["t0"] for n in Ns],
        "--",
        color=style.COLOURS[1],
        lw=0.8,
        label="cost model, height $400a$",
    )
    at = next(r for r in rs if r["warm"] == cost.MAIN)
    ax.plot(
        Ns,
        at["wall_seconds"] / at["sim_time"] * Ns / at["grains"],
        **style.GUIDE,
        label=r"$\propto N$",
    )
    ax.set(xscale="log", yscale="log", xlabel="grains $N$", ylabel="wall-clock s per time unit")


def shortcut_colours(study):
    """A palette colour per shortcut, the same in (f) and (g): the TC ones (drawn as lines in
    (g)) take blue, vermillion and bluish green, the others the rest."""
    names = sorted(study["design"]["shortcuts"], key=lambda c: not c.startswith("tc"))
    order = (1, 2, 3, 0, 4, 5, 6, 7)
    return {c: style.COLOURS[order[k % len(order)]] for k, c in enumerate(names)}


def shortcut_panel(ax, study, sh):
    """Speed-up against |bias| / seed spread: a colour per shortcut, a marker per result."""
    colour = shortcut_colours(study)
    for key in ("alpha", "phi", "wall"):
        sd = [e[key][2] for e in sh.values()][0]
        for c, e in sh.items():
            bias, err, _ = e[key]
            ax.errorbar(
                abs(bias) / sd,
                e["speedup"],
                xerr=err / sd,
                fmt=MARK[key],
                ms=3.5,
                mfc="none",
                mew=0.9,
                color=colour[c],
            )
    for c in sh:
        ax.plot([], [], "o", color=colour[c], label=style.shortcut_name(c))
    for key, m in MARK.items():
        ax.plot([], [], m, mfc="none", color="k", label=SHORT[key])
    ax.axvline(1.0, color="0.6", lw=0.6, ls=":")
    ax.set(
        xscale="symlog",
        ylabel="speed-up",
        xlabel="|bias| / seed spread at $T = %g$" % study["design"]["shortcut_T"],
    )
    ax.set_xlim(left=0)


def tau_panel(ax, study):
    """N(tau) / n (n: all the intervals) in the glass of the exact runs (grey) and of the TC runs,
    each t_c marked in its run's colour."""
    t = study["tau_glass"]
    e = np.array(t["edges"])
    x = centres(e)
    colours = dict(shortcut_colours(study), exact="0.55")
    for label in ["exact"] + [c for c in t if c.startswith("tc")]:
        c = np.array(t[label], dtype=float)
        dens = np.where(c > 0, c / np.diff(e) / c.sum(), np.nan)
        colour = colours[label]
        ax.plot(
            x,
            dens,
            color=colour,
            lw=0.9,
            label="exact" if label == "exact" else style.shortcut_name(label),
        )
        if label != "exact":
            tc = study["design"]["shortcuts"][label]["restitution"]["tc"]
            ax.axvline(tc, color=colour, lw=0.6, ls=":")
    ax.set(
        xscale="log",
        yscale="log",
        xlabel=r"$\tau$ ($\sqrt{a/g}$)",
        ylabel=r"$N(\tau)/n$ ($\sqrt{g/a}$)",
    )
    ax.set_title("glass, TC model", loc="right")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--study", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    with open(a.study) as f:
        study = json.load(f)
    records = cost.fitted_runs(study)
    cm, em = cost.CostModel(study, records), cost.ErrorModel(study, records)
    fig = style.figure("full", 5.8)
    axes = fig.subplots(2, 4).ravel()
    for ax, key in zip(axes[:4], cost.RESULTS):
        error_panel(ax, study, key, em)
    cost_panel(axes[4], study, cm)
    sh = cost.shortcuts(study, records)
    shortcut_panel(axes[5], study, sh)
    h, lab = axes[5].get_legend_handles_labels()  # the shortcuts' colours, then the markers
    axes[5].legend(h[len(sh) :], lab[len(sh) :], loc="center right")
    tau_panel(axes[6], study)
    axes[6].legend(loc="lower left")
    # the legend of (a)-(d) above them; the last cell holds those of (e) and of (f)'s shortcuts
    fig.legend(*axes[0].get_legend_handles_labels(), loc="upper center", ncol=5, title="(a)-(d)")
    axes[7].axis("off")
    top = axes[7].legend(
        *axes[4].get_legend_handles_labels(),
        loc="upper left",
        title="(e)",
        bbox_to_anchor=(-0.1, 1.1),
        labelspacing=0.3,
    )
    axes[7].add_artist(top)
    axes[7].legend(
        h[: len(sh)],
        lab[: len(sh)],
        loc="lower left",
        title="(f) shortcuts",
        bbox_to_anchor=(-0.1, -0.18),
        labelspacing=0.3,
    )
    for ax, letter in zip(axes[:7], "abcdefg"):
        style.label(ax, letter)
    fig.tight_layout(rect=(0, 0, 1, 0.93))
    style.save(fig, a.out)


if __name__ == "__main__":
    main()
