"""Fig. S4: the headline readings against the plug speed, every committed run under each re-entry
rule (figures/flux.py), with the letter's tolerance as a grey band.

    /usr/bin/python3 figures/figS4_flux.py --line results/committed/numbers/flux.json \
        --capped results/committed/capped/numbers/flux.json --out results/committed/figures/figS4

Colour: the geometry (3D spheres: the 8a sweep over p joined by a line, the 16a runs alone);
filled: the waiting line, open: the capped re-entry. Abscissa: |v_y| of the plug over
h = 50-200 (the sieve's outcome of figures/rules_summary.py).
"""
import argparse
import json
import math

import numpy as np

import style
from published import CHECKS

PANELS = (  # (reading, axis label, published check or None)
    ("alpha_window", r"$\alpha$, $\tau\in[0.01,0.1]$", "alpha_window_spheres3d"),
    ("phi_glass", r"$\phi$ of the glass", "phi_glass_poly15"),
    ("freefall", r"free fall $a_y/g$", "freefall_accel"),
    ("wall_weight", r"wall share (global)", "wall_weight"),
    ("fluid_layer", r"fluid layer ($a$)", "fluid_layer"),
    ("dv", r"$\delta v$ in the glass ($\sqrt{ga}$)", None),
)
COLOUR = {"disks": style.COLOURS[1], "spheres2d": style.COLOURS[2], "spheres3d": style.COLOURS[0]}


def load(path):
    with open(path) as f:
        return json.load(f)["runs"]


def value(r, key):
    v = r.get(key)
    return v if isinstance(v, (int, float)) and math.isfinite(v) else np.nan


def draw(ax, rows, key, filled):
    """One rule's points of one reading; the 8a sweep joined in order of |v_y|."""
    for g, c in COLOUR.items():
        mine = [r for r in rows if r["geometry"] == g]
        sweep = sorted((r for r in mine if r["run"].startswith("sweep")),
                       key=lambda r: abs(r["plug_vy"]))
        alone = [r for r in mine if not r["run"].startswith("sweep")]
        face = c if filled else "white"
        if sweep:
            ax.plot([abs(r["plug_vy"]) for r in sweep], [value(r, key) for r in sweep], "-o",
                    color=c, mfc=face, ms=3, lw=0.6)
        if alone:
            ax.plot([abs(r["plug_vy"]) for r in alone], [value(r, key) for r in alone], "s",
                    color=c, mfc=face, ms=4, ls="none")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--line", required=True)
    ap.add_argument("--capped", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    line, capped = load(a.line), load(a.capped)
    fig = style.figure("full", 4.6)
    axes = fig.subplots(2, 3, sharex=True).ravel()
    for ax, (key, lab, check) in zip(axes, PANELS):
        if check and CHECKS[check]["tolerance"]:
            lo, hi = CHECKS[check]["tolerance"]
            ax.axhspan(lo, hi, color="0.85", zorder=0, lw=0)
        draw(ax, line, key, True)
        draw(ax, capped, key, False)
        ax.set_xscale("log")
        ax.set_ylabel(lab)
    for ax in axes[3:]:
        ax.set_xlabel(r"plug $|v_y|$ ($\sqrt{ga}$)")
    handles = [axes[0].plot([], [], "o", color=c, ms=4, label=style.GEOMETRY[g])[0]
               for g, c in COLOUR.items()]
    handles += [axes[0].plot([], [], "o", color="0.3", ms=4, label="waiting line")[0],
                axes[0].plot([], [], "o", color="0.3", mfc="white", ms=4,
                             label="capped re-entry")[0]]
    fig.legend(handles=handles, loc="upper center", ncol=5, frameon=False)
    fig.subplots_adjust(left=0.08, right=0.99, bottom=0.1, top=0.91, wspace=0.32, hspace=0.12)
    style.save(fig, a.out, "committed long runs; grey: the published tolerance")


if __name__ == "__main__":
    main()
