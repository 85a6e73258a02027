"""Fig. S3, the size study (figures/size_study.py): each published number of the 3D chute against
the chute's width W, with the fit q_inf + c / W and the letter's tolerance; and its table.

    /usr/bin/python3 -m figures.figS3_size --study results/committed/numbers/size.json \
        --out results/committed/figures/figS3 --table paper/generated/size_table.tex
"""
import argparse
import json
import os

import numpy as np

from figures import style
from figures.published import CHECKS


NAMES = dict(
    freefall_accel="free-fall acceleration (g)",
    wall_weight="wall share, face momenta",
    wall_weight_local="wall share, local",
    phi_glass_poly15=r"$\phi$ in the glass",
    alpha_window_spheres3d=r"$\alpha$, $\tau\in[0.01,0.1]$",
    alpha_glass_spheres3d=r"$\alpha$, KS-chosen tail",
    fluid_layer="fluid layer (a)",
)


def panel(ax, key, v):
    pts = np.array(v["points"], float)
    if len(pts):
        ax.errorbar(pts[:, 0], pts[:, 1], pts[:, 2], ls="none", **style.series(0))
    apart = np.array(v.get("no_column", []), float)
    if len(apart):
        ax.plot(
            apart[:, 0],
            apart[:, 1],
            ls="none",
            marker="o",
            mfc="none",
            mec=style.COLOURS[2],
            label="no column",
        )
    f = v["fit"]
    if f:
        w = np.linspace(7.0, 34.0, 60)
        ax.plot(w, f["q_inf"] + f["c"] / w, **style.FIT)
    tol = v["tolerance"]
    if tol:
        ax.axhspan(*tol, color="0.88", lw=0, zorder=0)
    ax.set(xlabel="width $W$ ($a$)", xticks=[8, 16, 24, 32])
    ax.set_title(NAMES[key], fontsize=style.SMALL + 0.5)
    style.note(ax, v["verdict"], y=0.95, va="top")


def tex_table(study):
    """The size table: each number at every width, the fit at 32a, the verdict."""
    widths = sorted(study["widths"], key=float)
    head = " & ".join(f"${float(w):g}a$" for w in widths)
    rows = []
    for k, v in study["numbers"].items():
        at = {f"{w:g}": f"{q:.3g}" for w, q, e in v["points"]}
        at.update({f"{w:g}": f"({q:.3g})" for w, q, e in v.get("no_column", [])})
        cells = " & ".join(at.get(w, "---") for w in widths)
        f = v["fit"]
        fit = f"{f['at32']:.3g} $\\pm$ {f['at32_err']:.2g}" if f else "---"
        pub = CHECKS[k]["published"].replace("+-", "$\\pm$").replace("~", "$\\sim$")
        rows.append(f"{NAMES[k]} & {pub} & {cells} & {fit} & " f"{v['verdict']} \\\\")
    lengths = ", ".join(
        f"${float(w):g}a$: {study['widths'][w]['duration']:g} "
        f"($\\times${study['widths'][w]['seeds']})"
        for w in widths
    )
    return (
        "\\begin{table*}\n\\caption{The size study: the 3D chute's numbers against its width "
        "(measured time per run in $\\sqrt{a/g}$ and seeds: " + lengths + "). Fit: $q_\\infty "
        "+ c/W$ over the widths with a column, at $W = 32a$; in parentheses: a width that "
        "formed no "
        "column (left out of the fit). Verdict: reproduced at $32a$ (or the fit inside the "
        "tolerance there), or whether the deviation shrinks, grows or stays flat "
        "($|c| \\le 2\\sigma_c$) toward the letter's size.}\n"
        "\\label{tab:size}\n\\small\n\\begin{tabular}{ll" + "r" * len(widths) + "ll}\n\\toprule\n"
        f"number & letter & {head} & fit at $32a$ & verdict \\\\\n\\midrule\n"
        + "\n".join(rows).replace("%", "\\%")
        + "\n\\bottomrule\n\\end{tabular}\n\\end{table*}\n"
    )


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--study", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--table", required=True)
    a = ap.parse_args()
    with open(a.study) as f:
        study = json.load(f)
    fig = style.figure("full", 3.8)
    axes = fig.subplots(2, 4).ravel()
    for ax, (k, v) in zip(axes, study["numbers"].items()):
        panel(ax, k, v)
    axes[-1].axis("off")
    axes[-1].text(
        0.0,
        0.5,
        "points: runs (seed errors)\nopen: no column formed\n"
        "(left out of the fit)\nline: $q_\\infty + c/W$\ngrey: the letter's tolerance",
        fontsize=style.SMALL,
        va="center",
    )
    fig.tight_layout()
    style.save(fig, a.out, "3D chute, committed 16a runs and claim experiments (paper/data)")
    os.makedirs(os.path.dirname(os.path.abspath(a.table)), exist_ok=True)
    tmp = a.table + ".tmp"
    with open(tmp, "w") as f:
        f.write(tex_table(study))
    os.replace(tmp, a.table)


if __name__ == "__main__":
    main()
