"""Space-time pictures of one run: the packing fraction phi(y, t) and the mean fall speed
v_y(y, t) from its profiles in time blocks (`[observe.profiles] block`, docs/output.md), to see a
column form, drain or hold.

    /usr/bin/python3 -m figures.spacetime RUN.h5 --out PREFIX

RUN.h5 is a run or reduced file; writes PREFIX.pdf and PREFIX.png. Block j is drawn over
[t_j, t_j + block] and slab k over [k dy, (k + 1) dy], so a partial last block or slab is drawn
at full size; v_y is drawn on a scale symmetric about 0, grey where a slab held no grain.
"""
import argparse
import sys

import numpy as np
from matplotlib import colormaps

from figures import runs
from figures import style


def draw(blocks):
    """The figure: phi (a) and v_y (b) over t (across) and y (up), each with its colour bar."""
    nb, ns = blocks["phi"].shape
    extent = (blocks["t0"], blocks["t0"] + nb * blocks["block"], 0.0, ns * blocks["dy"])
    vmax = np.nanmax(np.abs(blocks["vy"])) if np.isfinite(blocks["vy"]).any() else 1.0
    fig = style.figure("full", 2.6)
    axes = fig.subplots(1, 2)
    panels = (
        (blocks["phi"], "viridis", 0.0, None, r"$\phi$"),
        (blocks["vy"], "RdBu_r", -vmax, vmax, r"$v_y\ (\sqrt{ga})$"),
    )
    for ax, letter, (data, cmap, lo, hi, name) in zip(axes, "ab", panels):
        im = ax.imshow(
            data.T,
            origin="lower",
            aspect="auto",
            extent=extent,
            vmin=lo,
            vmax=hi,
            cmap=colormaps[cmap].with_extremes(bad="0.85"),
            interpolation="nearest",
        )
        fig.colorbar(im, ax=ax, label=name)
        ax.set_xlabel(r"$t\ (\sqrt{a/g})$")
        ax.set_ylabel(r"$y\ (a)$")
        style.label(ax, letter)
    fig.tight_layout()
    return fig


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run", help="run or reduced HDF5 file with /observers/profiles/blocks")
    ap.add_argument("--out", required=True, help="output prefix: writes PREFIX.pdf, PREFIX.png")
    args = ap.parse_args(argv)
    blocks = runs.profile_blocks(args.run)
    if blocks is None:
        sys.exit(f"{args.run}: no /observers/profiles/blocks (set [observe.profiles] block)")
    style.save(draw(blocks), args.out)


if __name__ == "__main__":
    main()
