"""Writes the paper's generated inputs from the measurements:

    /usr/bin/python3 -m figures.tables --scale quick --figure-numbers results/quick/numbers \
        --committed results/committed/numbers \
        --committed-capped results/committed/capped/numbers --figures ../results/quick/figures/ \
        --timings paper/data/timings.json --out paper/generated

numbers.tex: \\res@long@KEY, \\res@capped@KEY, \\res@fig@KEY, \\pub@KEY, \\tol@KEY,
\\verdict@KEY, \\cause@KEY, \\verdict@capped@KEY, \\cause@capped@KEY for every check (long =
the committed runs of paper/data/, the waiting line; capped = those of paper/data/capped/, the
capped re-entry; fig = the scale of the figures), \\info@long_KEY_DETAIL and
\\info@fig_KEY_DETAIL for the numeric details of each check, and \\info@KEY for the scales
and costs; table.tex: the published-versus-reproduced table; setup.tex: \\scalename and the
figures' directory.
"""
import argparse
import glob
import json
import math
import os

from figures.published import CHECKS
from figures.published_rules import deviation
from rules.scales import SCALES


def load(directory):
    """Merged numbers.json of every figure in a directory."""
    out = dict(checks={}, runs={}, fits={})
    for path in sorted(glob.glob(os.path.join(directory, "fig*.json"))):
        with open(path) as f:
            d = json.load(f)
        for k in out:
            out[k].update(d.get(k, {}))
    return out


def fmt(value, err=None, dof=None):
    """value +- err, the error to two significant digits, or to one when it rests on at most two
    degrees of freedom (its own relative uncertainty is then ~50% or more: 1/sqrt(2 dof));
    three digits without an error."""
    if value is None:
        return "--"
    if err is None or not math.isfinite(err) or err <= 0:
        return f"{value:.3g}"
    sig = 1 if dof is not None and dof <= 2 else 2
    digits = max(0, sig - 1 - int(math.floor(math.log10(err))))
    return f"{value:.{digits}f} \\pm {err:.{digits}f}"


def load_seeds(directory):
    """{check: interval} of seeds.json (figures/seeds.py) in a directory, {} if absent."""
    path = os.path.join(directory, "seeds.json")
    if not os.path.exists(path):
        return {}
    with open(path) as f:
        return {k: v for k, v in json.load(f)["checks"].items() if v.get("n", 0) >= 2}


def verdict(key, check, iv=None):
    """reproduced / not reproduced / not measured, on the data against the tolerance; for a
    headline reading with a seed interval `iv`, the interval's verdict (also: not settled)."""
    if iv:
        return iv["verdict"]
    if check is None or check.get("pass") is None:
        return "not measured"
    return "reproduced" if check["pass"] else "not reproduced"


def cause(key, check, rule="line", iv=None):
    """The state of the cause of a deviation under a rule (published_rules.deviation); '--' where
    there is none."""
    if verdict(key, check, iv) == "reproduced":
        return "--"
    why = deviation(key, rule)
    return (why[1] if why else None) or "--"


def verdict_cell(key, check, rule, iv=None):
    """The verdict, with the state of a deviation's cause in parentheses."""
    v, c = verdict(key, check, iv), cause(key, check, rule, iv)
    why = deviation(key, rule)
    if v == "not measured" and why and why[0].startswith("not measured: "):
        return tex_escape(why[0].split(" (")[0])  # why a check is never measured, in short
    return v if c == "--" else f"{v} ({c})"


def seed_text(iv):
    """mean and its t-interval over the seeds, to the digits of the interval's half-width."""
    half = 0.5 * (iv["hi"] - iv["lo"])
    digits = max(0, 1 - int(math.floor(math.log10(half)))) if half > 0 else 3
    return (
        f"${iv['mean']:.{digits}f}$ [{iv['lo']:.{digits}f}, {iv['hi']:.{digits}f}]"
        f"$^{{{iv['n']}}}$"
    )


def cell(c, iv, dof=None):
    """The value cell: the seed interval where there is one, else value_text."""
    return seed_text(iv) if iv else value_text(c, dof)


def run_files(numbers, key):
    """The numbers' run records of the files behind a check."""
    names = CHECKS[key]["run"].split()
    return {
        k: r
        for k, r in numbers.get("runs", {}).items()
        if any(k.startswith(n + "_") for n in names)
    }


def dof(numbers, key):
    """Degrees of freedom of a check's error: seeds - 1 (seed errors), seeds x blocks - 1 (block
    bootstrap), None for fit errors."""
    files = run_files(numbers, key)
    how = CHECKS[key]["err_from"]
    if not files or how == "fit":
        return None
    if how == "seeds":
        return len(files) - 1
    return sum(r.get("blocks", 0) for r in files.values()) - 1


def tolerance(key):
    tol = CHECKS[key]["tolerance"]
    rule = CHECKS[key].get("rule", "")
    if tol is None:
        return rule
    return f"[{tol[0]:g}, {tol[1]:g}]" + (f" {rule}" if rule else "")


def tex_escape(s):
    return (
        str(s)
        .replace("\\", "\\textbackslash{}")
        .replace("%", "\\%")
        .replace("&", "\\&")
        .replace("_", "\\_")
        .replace("#", "\\#")
        .replace("~", "$\\sim$")
        .replace("+-", "$\\pm$")
        .replace("^2", "$^2$")
        .replace(">", "$>$")
        .replace("<", "$<$")
        .replace("|", "$|$")
    )


def define(name, text):
    return f"\\expandafter\\def\\csname {name}\\endcsname{{{text}}}\n"


def value_text(c, dof=None):
    """The value and error; '(1 dof)' when the error rests on one or two degrees of freedom."""
    if c is None or c.get("value") is None:
        return "--"
    text = f"${fmt(c['value'], c.get('err'), dof)}$"
    if dof is not None and dof <= 2 and c.get("err") is not None:
        text += f" ({dof} dof)"
    return text


def sci(x):
    """x as $m \\times 10^{e}$ (two significant digits)."""
    if x <= 0:
        return "0"
    e = int(math.floor(math.log10(x)))
    return f"${x / 10 ** e:.1f} \\times 10^{{{e}}}$"


def cost(runs):
    """Core hours and events of a set of runs (each seed counted once)."""
    seconds = sum(r.get("wall_seconds", 0.0) for r in runs.values())
    events = sum(r.get("events", 0) for r in runs.values())
    return seconds / 3600.0, events


def numbers_tex(fig, long, timings, capped, seeds):
    out = ["% generated by figures/tables.py: do not edit\n"]
    sl, sc = seeds["line"], seeds["capped"]
    for key in CHECKS:
        cl, cf, cc = long["checks"].get(key), fig["checks"].get(key), capped["checks"].get(key)
        il, ic = sl.get(key), sc.get(key)
        out.append(define(f"res@long@{key}", cell(cl, il, dof(long, key))))
        out.append(define(f"res@capped@{key}", cell(cc, ic, dof(capped, key))))
        out.append(define(f"verdict@capped@{key}", verdict(key, cc, ic)))
        out.append(define(f"cause@capped@{key}", cause(key, cc, "capped", ic)))
        out.append(define(f"res@fig@{key}", value_text(cf, dof(fig, key))))
        out.append(define(f"pub@{key}", tex_escape(CHECKS[key]["published"])))
        out.append(define(f"tol@{key}", tex_escape(tolerance(key))))
        out.append(define(f"verdict@{key}", verdict(key, cl, il)))
        out.append(define(f"cause@{key}", cause(key, cl, "line", il)))
    for tag, ivs in seeds.items():  # \info@seeds_RULE_KEY_{mean,lo,hi,n}
        for key, iv in ivs.items():
            for k in ("mean", "lo", "hi", "n"):
                out.append(define(f"info@seeds_{tag}_{key}_{k}", f"{iv[k]:.4g}"))
            for k, v in zip(("minus", "plus"), iv.get("ratio_shifted", [])):  # phi_c -+ 0.005
                out.append(define(f"info@seeds_{tag}_{key}_phic_{k}", f"{v:.3g}"))
    for tag, numbers in (("line", long), ("capped", capped)):  # verdict counts per rule
        verdicts = [verdict(k, numbers["checks"].get(k), seeds[tag].get(k)) for k in CHECKS]
        for v in ("reproduced", "not reproduced", "not settled", "not measured"):
            out.append(define(f"info@count_{tag}_{v.replace(' ', '_')}", str(verdicts.count(v))))
    out.append(define("info@count_checks", str(len(CHECKS))))
    for scale, s in SCALES.items():
        for k, v in s.items():
            if k in ("runs", "skip"):
                continue
            text = ", ".join(f"{x:g}" for x in v) if isinstance(v, list) else f"{v:g}"
            out.append(define(f"info@{scale}_{k}", text))
    hours, events = cost(long["runs"])
    out.append(define("info@long_run_hours", f"{hours:.1f}"))
    out.append(define("info@long_events", sci(events)))
    fh, _ = cost(fig["runs"])
    out.append(define("info@fig_run_hours", f"{fh:.2f}"))
    for tag, numbers in (("long", long), ("capped", capped), ("fig", fig)):
        for key, c in numbers["checks"].items():
            for k, v in c.items():
                if (
                    k not in ("value", "err", "pass", "measured")
                    and isinstance(v, (int, float))
                    and not isinstance(v, bool)
                ):
                    out.append(define(f"info@{tag}_{key}_{k}", f"{v:.3g}"))
    for scale, t in timings.items():
        out.append(define(f"info@{scale}_wall_minutes", f"{t['wall_minutes']:.2g}"))
    return "".join(out)


def table_tex(scale, fig, long, capped, seeds):
    """Two floats (the checks of Fig. 4; those of Figs. 1-3 and 5), so that each fits a page."""
    rows = {True: [], False: []}
    for key, c in CHECKS.items():
        cl, cf, cc = long["checks"].get(key), fig["checks"].get(key), capped["checks"].get(key)
        il, ic = seeds["line"].get(key), seeds["capped"].get(key)
        rows[c["figure"] == "fig4"].append(
            " & ".join(
                [
                    tex_escape(c["what"]) + f" [{tex_escape(c['unit'])}]",
                    c["figure"].replace("fig", ""),
                    tex_escape(c["published"]),
                    tex_escape(tolerance(key)),
                    cell(cl, il, dof(long, key)),
                    verdict_cell(key, cl, "line", il),
                    cell(cc, ic, dof(capped, key)),
                    verdict_cell(key, cc, "capped", ic),
                    value_text(cf, dof(fig, key)),
                ]
            )
            + r" \\"
        )
    caption = (
        r"Published numbers against the reproduced ones, under each re-entry rule of the"
        r" sieve. \emph{Line}: the committed runs of \texttt{paper/data/}, where a blocked grain"
        r" waits above the lid (the sieve reflects $p$); \emph{capped}: the same scenes and seeds"
        r" in \texttt{paper/data/capped/}, where a blocked grain is reflected (the top caps the"
        r" flux). Each verdict is read against the tolerance fixed in advance;"
        rf" \emph{{{scale}}}: the runs of the figures' scale (line). Errors: block bootstrap and"
        r" seed to seed (one standard error; ``1 dof'': two seeds, one degree of freedom, the"
        r" error to one digit). The headline readings, marked $^n$, give the mean over $n$"
        r" independent seeds and its 95\% Student-$t$ interval in brackets"
        r" (Sec.~\ref{sec:seeds}); their"
        r" verdict is read on the interval and is ``not settled'' where a bound of the tolerance"
        r" lies inside it. Verdict: reproduced, not reproduced (reported in"
        r" Sec.~\ref{sec:deviations}, with the state of its cause: shown by an experiment,"
        r" suspected, unknown), not settled, or not measured. Runs: Sec.~\ref{sec:scales}."
    )
    head = [
        r"\scriptsize",
        r"\setlength{\tabcolsep}{3pt}",
        r"\begin{tabular}{p{0.21\textwidth}cp{0.07\textwidth}p{0.13\textwidth}"
        r"p{0.08\textwidth}p{0.1\textwidth}p{0.08\textwidth}p{0.1\textwidth}"
        r"p{0.07\textwidth}}",
        r"\hline",
        rf"observable [unit] & Fig. & published & tolerance & line & verdict & capped & verdict"
        rf" & {scale} \\",
        r"\hline",
    ]
    tail = [r"\hline", r"\end{tabular}", r"\end{table*}"]
    return "\n".join(
        [
            r"\begin{table*}",
            r"\caption{" + caption + " This part: the checks of Fig.~4.}",
            r"\label{tab:checks}",
            *head,
            *rows[True],
            *tail,
            "",
            r"\begin{table*}",
            r"\caption{Table~\ref{tab:checks}, continued: the checks of" r" Figs.~1--3 and 5.}",
            r"\label{tab:checks-b}",
            *head,
            *rows[False],
            *tail,
            "",
        ]
    )


def write(path, text):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def main():
    ap = argparse.ArgumentParser(description="the paper's generated numbers and table")
    ap.add_argument("--scale", required=True)
    ap.add_argument("--figure-numbers", required=True)
    ap.add_argument("--committed", required=True, help="numbers of paper/data/ (the line)")
    ap.add_argument(
        "--committed-capped",
        required=True,
        help="numbers of paper/data/capped/ (the capped re-entry)",
    )
    ap.add_argument("--figures", required=True, help="figures' directory, relative to paper/")
    ap.add_argument("--timings", required=True, help="measured workflow wall-clock per scale")
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    fig, long, capped = load(a.figure_numbers), load(a.committed), load(a.committed_capped)
    seeds = dict(line=load_seeds(a.committed), capped=load_seeds(a.committed_capped))
    with open(a.timings) as f:
        timings = json.load(f)
    os.makedirs(a.out, exist_ok=True)
    write(os.path.join(a.out, "numbers.tex"), numbers_tex(fig, long, timings, capped, seeds))
    write(os.path.join(a.out, "table.tex"), table_tex(a.scale, fig, long, capped, seeds))
    write(
        os.path.join(a.out, "setup.tex"),
        f"\\newcommand{{\\scalename}}{{{a.scale}}}\n\\graphicspath{{{{{a.figures}}}}}\n",
    )


if __name__ == "__main__":
    main()
