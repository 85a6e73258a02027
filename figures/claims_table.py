"""The claims' LaTeX table (claims_table.tex: each claim, its experiment with what it cost and
what would resolve it, the measured result and the verdict) and the summary macros
(claims_summary.tex), written by figures/claims.py from its CLAIMS and their results."""
import json
import os
import pathlib


from figures import runs
from rules import scales  # noqa: E402  (the claim variants of config/config.yaml)
from figures.claims_rules import CONTRADICTED, NOT_RUN, SUPPORTED, UNRESOLVED


def tex(s):
    """Plain text of this module as LaTeX text mode."""
    for a, b in (
        ("\\", r"\textbackslash{}"),
        ("&", r"\&"),
        ("%", r"\%"),
        ("#", r"\#"),
        ("_", r"\_"),
        ("--", "-{}-"),
        ("^", r"\^{}"),
        ("~", r"\~{}"),
        ("+-", r"$\pm$"),
        ("<=", r"$\le$"),
        ("<", r"$<$"),
        (">", r"$>$"),
        ("|", r"$|$"),
    ):
        s = s.replace(a, b)
    return s


def run_minutes(d, run):
    """Wall-clock minutes of each seed file of a run in the folder d (its cost here)."""
    out = []
    for p in runs.seed_files(d, run):
        out.append(float(runs.attributes(p)["wall_seconds"]) / 60)
    return out


def predicted(data):
    """{variant/run_sN: minutes or None} of the planner, recorded before the runs."""
    path = os.path.join(data, "claims", "predicted.json")
    if not os.path.exists(path):
        return {}
    with open(path) as f:
        return {k: v.get("predicted_minutes") for k, v in json.load(f)["runs"].items()}


def planner_minutes(run, settings):
    """The planner's wall-clock minutes here (figures/plan.py) for one run of `run` at the long
    scale with the scale settings `settings` replaced, and its notes on borrowed polydispersity;
    (None, []) when it cannot plan it (no binary to resolve the scene, or no runs of the
    geometry)."""
    import tempfile

    from figures import plan
    from rules import scenes

    s = dict(scales.settings(run, "long", 1), **{k: v for k, v in settings.items()})
    if "width3d" in settings:
        s["width"] = settings["width3d"]
    try:
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "scene.toml")
            scenes.write(pathlib.Path(path), "# planned", scenes.build_from(run, s))
            summary = plan.scene_summary(path)
        with open(plan.DEFAULT_STUDY) as f:
            p = plan.plan(json.load(f), summary, {})
        return p["wall_seconds_own"] / 60, [n for n in p["notes"] if "nearest" in n]
    except (OSError, ValueError):
        return None, []


def resolve_text(c):
    """What would resolve a claim not resolved here: runs (run, scale settings, seeds, caveat)
    with the planner's cost."""
    out = []
    for run, settings, n, note in c.get("resolve", []):
        m, notes = planner_minutes(run, settings)
        size = f" at {settings['width3d']:g}a" if "width3d" in settings else ""
        s = dict(scales.settings(run, "long", 1), **settings)
        size += f", {s['warmup']:g} + {s['duration']:g} time units"
        out.append(
            f"{run}{size}, {n} seed{'s' if n > 1 else ''}: "
            + (f"planner {n} x {m:.0f} min" if m is not None else "planner: no estimate")
            + "".join(f" ({x})" for x in notes + ([note] if note else []))
        )
    return "would resolve: " + "; ".join(out) if out else ""


def runs_text(data, c):
    """The cost of a claim's experiments: per variant, its runs, the planner's prediction and
    the wall-clock minutes they took here; and the runs that would resolve what is not run,
    each costed as the committed run of its base scene."""
    out, plan = [], predicted(data)
    for v in c.get("variants", []):
        d = os.path.join(data, "claims", v)
        took = (
            [m for r in scales.VARIANTS[v]["runs"] for m in run_minutes(d, r)]
            if os.path.isdir(d)
            else []
        )
        pred = [m for k, m in plan.items() if k.startswith(v + "/")]
        p = (
            f"predicted {sum(pred):.0f} min"
            if pred and None not in pred
            else "no prediction (outside the planner's runs)"
        )
        out.append(
            f"{v}: {len(took) or len(pred)} runs, {p}, "
            + (f"took {sum(took):.0f} min" if took else "not yet run")
        )
    for r, n in c.get("runs", []):
        m = run_minutes(data, r.split()[0].rstrip(","))
        out.append(
            r
            + (
                f" ({n} x {sum(m) / len(m):.0f} min)"
                if m
                else f" ({n} runs; no committed run of the scene to time)"
            )
        )
    return "cost: " + "; ".join(out) if out else ""


def row(data, claims, key, r):
    c = claims[key]
    parts = [c.get("experiment", ""), runs_text(data, c)]
    if r["verdict"] == UNRESOLVED:
        parts.append(resolve_text(c))
    exp = "; ".join(x for x in parts if x)
    return (
        f"{tex(c['claim'])} & {tex(exp)} & {tex(r['result']) or '---'} & "
        f"{tex(r['verdict'])} \\\\"
    )


HEAD = r"""\begin{table*}
\caption{Every claim of the letter as an experiment. The decision rule of each, in
\texttt{figures/claims.py}, was committed before its value was computed; alpha over
TAU\_WINDOW is the binned maximum-likelihood exponent over $\tau \in [0.01, 0.1]\sqrt{a/g}$;
``equal'' means $|\Delta| \le \max(3\sigma_\Delta, 0.12)$, $0.12$ being twice the letter's
error on $\alpha$. Errors: one standard error from time blocks or seeds. Runs not yet made are
\texttt{--set} overrides of the scenes of \texttt{sim/scenes/paper/} at the size of the
committed runs; their cost: runs $\times$ the wall-clock minutes of the committed run of that
scene on this machine.}
\label{tab:claims}
\scriptsize
\setlength{\tabcolsep}{3pt}
\begin{tabular}{p{0.16\textwidth}p{0.37\textwidth}p{0.34\textwidth}p{0.09\textwidth}}
\toprule
claim & experiment & measured & verdict \\
\midrule
"""
TAIL = "\\bottomrule\n\\end{tabular}\n\\end{table*}\n"


CONTINUED = (
    r"""\begin{table*}
\caption{Table~\ref{tab:claims}, continued.}
\label{tab:claims-b}
"""
    + HEAD[HEAD.index(r"\scriptsize") :]
)


def table(data, claims, results):
    """Two floats, so that each fits a page (the first claims have the longer rows)."""
    rows = [row(data, claims, k, results[k]) for k in claims]
    half = len(rows) // 2 - 1
    return (
        HEAD
        + "\n".join(rows[:half])
        + "\n"
        + TAIL
        + "\n"
        + CONTINUED
        + "\n".join(rows[half:])
        + "\n"
        + TAIL
    )


def summary(claims, results):
    """LaTeX macros \\claimsSupported, \\claimsContradicted, \\claimsUnresolved and
    \\claimsNotRun: the short names of the claims with each verdict, joined into a list."""
    names = dict(
        Supported=SUPPORTED, Contradicted=CONTRADICTED, Unresolved=UNRESOLVED, NotRun=NOT_RUN
    )
    out = []
    for macro, verdict in names.items():
        keys = [claims[k]["short"] for k, r in results.items() if r["verdict"] == verdict]
        text = (
            (", ".join(keys[:-1]) + " and " + keys[-1])
            if len(keys) > 1
            else (keys[0] if keys else "none")
        )
        out.append(f"\\newcommand{{\\claims{macro}}}{{{text}}}")
    return "\n".join(out) + "\n"
