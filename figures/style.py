"""The figures' shared look: serif fonts at two-column article sizes, a colour-blind-safe palette
with distinct markers, the names a reader sees for runs, regions and shortcuts, panel labels,
guide lines.

    import style; fig = style.figure("full", 3.0); ...
    style.save(fig, "out/fig4", style.source(numbers))

Widths: one column 3.4 in, the full page 7 in; figures are drawn at print size, and no text is
smaller than SMALL points. `save` writes PREFIX.pdf (fonts embedded as TrueType, pdf.fonttype 42)
and PREFIX.png, each through a temporary file and a rename.
"""
import json
import os
import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib import ticker  # noqa: E402
from matplotlib.transforms import Bbox  # noqa: E402
import numpy as np  # noqa: E402
from cycler import cycler  # noqa: E402

WIDTH = {"column": 3.4, "full": 7.0}
SMALL = 6.5  # pt: the smallest text of any figure (legends, notes, insets)
FOOTER = 0.13  # inches below a figure for its source (save)
GUIDE = dict(color="0.6", lw=4, alpha=0.6, solid_capstyle="round", zorder=0)

# Okabe & Ito's colour-blind-safe palette (black, blue, vermillion, bluish green, orange, reddish
# purple, sky blue, yellow), ordered so that neighbours differ in lightness as well as hue; series
# k is drawn in COLOURS[k] with MARKERS[k], so print in grey still tells them apart.
COLOURS = ("#000000", "#0072B2", "#D55E00", "#009E73", "#E69F00", "#CC79A7", "#56B4E9", "#F0E442")
MARKERS = ("o", "s", "^", "D", "v", "P", "X", "*")
FIT = dict(color=COLOURS[2], lw=0.8)  # fitted curves: vermillion

RC = {
    "font.family": "serif",
    "font.serif": ["STIXGeneral", "DejaVu Serif"],
    "mathtext.fontset": "stix",
    "font.size": 8,
    "axes.labelsize": 8,
    "axes.titlesize": 8,
    "legend.fontsize": SMALL,
    "legend.title_fontsize": SMALL,
    "legend.frameon": False,
    "axes.prop_cycle": cycler(color=COLOURS),
    "xtick.labelsize": 7,
    "ytick.labelsize": 7,
    "xtick.direction": "in",
    "ytick.direction": "in",
    "xtick.top": True,
    "ytick.right": True,
    "axes.linewidth": 0.6,
    "lines.linewidth": 1.0,
    "lines.markersize": 3.5,
    "errorbar.capsize": 1.5,
    "savefig.dpi": 150,
    "pdf.fonttype": 42,
    "ps.fonttype": 42,
}
plt.rcParams.update(RC)


# Names a reader sees (run and region names are those of rules/scales.py and rules/scenes.py,
# shortcut names those of rules/accuracy.py).
GEOMETRY = {
    "disks": "disks",
    "spheres2d": "spheres in 2D",
    "spheres3d": "3D spheres",
    "sweep16": "3D sweep",
    "sweep8": "3D sweep",
}
SHORTCUT = (  # name pattern -> label of its value
    (r"tc(.+)", lambda v: rf"TC, $t_c = {tex_number(v)}$"),
    (r"constant(.+)", lambda v: rf"constant $\mu = {v}$"),
    (r"elastic(.+)", lambda v: rf"elastic below ${v}\sqrt{{ga}}$"),
    (r"every(.+)", lambda v: rf"observers every ${v}\sqrt{{a/g}}$"),
)


def tex_number(text):
    """Math text of a number: "1e-2" -> "10^{-2}", "3e-4" -> "3\\times10^{-4}", "0.9" -> "0.9"."""
    m = re.fullmatch(r"([0-9.]+)e([+-]?[0-9]+)", text)
    if not m:
        return text
    exp = f"10^{{{int(m[2])}}}"
    return exp if float(m[1]) == 1 else rf"{m[1]}\times{exp}"


def run_name(run, region=None):
    """ "spheres3d_poly15", "h290" -> "3D spheres, 15% poly., $h = 290a$"; "disks_mono" ->
    "disks, monodisperse"; "sweep16_p0.1" -> "3D sweep, $p = 0.1$". Unknown parts are kept."""
    geom, _, rest = run.partition("_")
    parts = [GEOMETRY.get(geom, geom)]
    if rest == "mono":
        parts.append("monodisperse")
    elif m := re.fullmatch(r"poly(\d+)", rest):
        parts.append(f"{int(m[1])}% poly.")
    elif m := re.fullmatch(r"p([0-9.]+)", rest):
        parts.append(f"$p = {m[1]}$")
    elif rest:
        parts.append(rest)
    if region:
        parts.append(region_name(region))
    return ", ".join(parts)


def region_name(region):
    """ "h290" -> "$h = 290a$" (a region's height in the chute); other names unchanged."""
    m = re.fullmatch(r"h(\d+)", region)
    return f"$h = {int(m[1])}a$" if m else region


def shortcut_name(name):
    """ "tc1e-2" -> "TC, $t_c = 10^{-2}$", "constant0.9" -> "constant $\\mu = 0.9$", ..."""
    for pattern, label in SHORTCUT:
        if m := re.fullmatch(pattern, name):
            return label(m[1])
    return name


def series(k):
    """Colour and marker of series k (COLOURS, MARKERS), for plot keywords."""
    return dict(color=COLOURS[k % len(COLOURS)], marker=MARKERS[k % len(MARKERS)])


def figure(width="column", height=2.6, **kw):
    """A figure `width` ("column", "full" or inches) wide and `height` inches tall."""
    w = WIDTH.get(width, width)
    return plt.figure(figsize=(w, height), **kw)


def label(ax, letter, **kw):
    """Panel label "(a)" just outside the upper left corner of ax."""
    ax.annotate(
        f"({letter})",
        xy=(0, 1),
        xycoords="axes fraction",
        xytext=(-3, 3),
        textcoords="offset points",
        ha="right",
        va="bottom",
        fontsize=9,
        **kw,
    )


def inset(ax, bounds):
    """An inset axes at `bounds` (axes fraction) with tick labels of SMALL points."""
    ins = ax.inset_axes(bounds)
    ins.tick_params(labelsize=SMALL)
    return ins


def note(ax, text, x=0.97, y=0.04, ha="right", va="bottom", **kw):
    """A small text box in axes coordinates (e.g. "no fit at this scale")."""
    ax.text(
        x,
        y,
        text,
        transform=ax.transAxes,
        ha=ha,
        va=va,
        fontsize=SMALL,
        bbox=dict(boxstyle="round,pad=0.25", fc="white", ec="0.7", lw=0.4),
        **kw,
    )


def guide(ax, slope, x0, y0, decades=None, text=None, label=None):
    """Thick grey guide line y = y0 (x / x0)^slope over `decades` decades of x centred on x0
    (default: at most 1.5, and 4 decades of y), with `text` beside it or `label` in the legend."""
    decades = decades or min(1.5, 4 / abs(slope))
    x = x0 * np.logspace(-decades / 2, decades / 2, 2)
    ax.plot(x, y0 * (x / x0) ** slope, **GUIDE, label=label)
    if text:  # on the upper side: left of the midpoint (slope > 0), right of the upper end
        up = slope > 0
        xt = x0 if up else x[0]
        ax.annotate(
            text,
            (xt, y0 * (xt / x0) ** slope),
            xytext=(-4 if up else 5, 3 if up else 0),
            textcoords="offset points",
            fontsize=SMALL,
            color="0.4",
            ha="right" if up else "left",
            va="bottom" if up else "center",
        )


def plain_log_ticks(ax):
    """Log-axis tick labels as plain numbers ("0.5", "2"); minor ones at 2, 3, 5 on axes that
    span less than about a decade. Call once the limits are final."""
    for axis, lim in ((ax.xaxis, ax.get_xlim()), (ax.yaxis, ax.get_ylim())):
        if axis.get_scale() != "log":
            continue
        short = np.log10(max(lim) / min(lim)) < 1.2
        axis.set_major_formatter(ticker.FuncFormatter(lambda v, _: f"{v:g}"))
        axis.set_minor_formatter(
            ticker.FuncFormatter(
                lambda v, _: f"{v:g}" if short and _mantissa(v) in (2, 3, 5) else ""
            )
        )


def _mantissa(v):
    """The leading digit of v if v is a digit times a power of ten, else 0."""
    m = v / 10 ** np.floor(np.log10(v) + 1e-9)
    return round(m) if abs(m - round(m)) < 1e-6 else 0


def pm(value, err, fmt=".2f"):
    """Math text "value \\pm err"; the error is left out when it is missing or NaN."""
    ok = isinstance(err, (int, float)) and np.isfinite(err)
    return f"{value:{fmt}}" + (rf"\pm{err:{fmt}}" if ok else "")


def source(numbers):
    """The label of the runs a figure shows ("committed long runs", "scale: quick"), with the
    code that measured them, from the provenance record beside its numbers file
    (DIR/figN.json -> DIR/provenance_figN.json, figures/provenance.py); None without a record."""
    path = os.path.join(os.path.dirname(numbers), "provenance_" + os.path.basename(numbers))
    try:
        with open(path) as f:
            rec = json.load(f)
    except (OSError, ValueError):
        return None
    label = rec.get("label") or f"scale: {rec.get('scale', '?')}"
    return f"{label} ({rec['describe']})" if rec.get("describe") else label


def save(fig, prefix, source=None):
    """Writes prefix.pdf and prefix.png atomically (a temporary name, then os.replace), with
    `source` (style.source) as a small footer in a strip of FOOTER inches added below the
    figure (its drawing and width unchanged); the PDF carries no creation date, so the same
    figure gives the same file."""
    bbox = None
    if source:
        w, h = fig.get_size_inches()
        fig.text(
            0.995, -FOOTER / 2 / h, source, ha="right", va="center", fontsize=SMALL, color="0.45"
        )
        bbox = Bbox.from_bounds(0, -FOOTER, w, h + FOOTER)
    os.makedirs(os.path.dirname(os.path.abspath(prefix)), exist_ok=True)
    for ext in ("pdf", "png"):
        tmp = f"{prefix}.tmp.{ext}"
        meta = {"CreationDate": None} if ext == "pdf" else None
        fig.savefig(tmp, format=ext, metadata=meta, bbox_inches=bbox)
        os.replace(tmp, f"{prefix}.{ext}")
    plt.close(fig)
