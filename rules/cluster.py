"""Cluster resources of the simulation runs: the wall-clock minutes a run asks for.

runtime = margin x the planner's prediction (figures/analysis/cost.py, the cost model fitted on the
committed accuracy study paper/data/accuracy.json, applied as figures/plan.py does) for the run's
own scene (a variant's settings and overrides included), at least `min_runtime`, times the attempt
(a retry after a time-out asks for more and resumes from its checkpoint). Where the model has
nothing for a run (no committed run of its geometry, or the study or numpy missing) the scale's
`default_runtime` of config/config.yaml is used, times the attempt. `runtime`, a map from trees of
results/ (a scale, or scale/variant) to minutes, replaces both for the runs of that tree (a
variant's own entry first, then its scale's). `max_runtime`, when set, caps it (a run cut there is
resumed from its checkpoint by the retry).
"""
import functools
import json
import math
import pathlib
import sys

from rules import scales
from rules import scenes

ROOT = pathlib.Path(__file__).resolve().parent.parent
STUDY = ROOT / "paper" / "data" / "accuracy.json"


@functools.lru_cache(maxsize=1)
def _model():
    """(study, cost model), or None when either cannot be had."""
    try:
        from figures.analysis import cost

        with open(STUDY) as f:
            study = json.load(f)
        return study, cost.CostModel(study, study["runs"])
    except Exception:  # noqa: BLE001 -- no model: the stated default
        return None


@functools.lru_cache(maxsize=None)
def predicted_seconds(run, tree, seed):
    """The planner's wall-clock seconds of a run of a tree of results/ (a scale, or
    scale/variant: the variant's scene), or None."""
    m = _model()
    if m is None:
        return None
    study, cm = m
    try:
        from figures.analysis.scene import summary  # the planner's (figures/plan.py)

        scale, variant = scales.tree_parts(tree)
        sc = summary(scenes.build_from(run, scales.settings(run, scale, seed, variant)))
        nu, _ = cm.nu_scene(study, sc)
        return cm.wall_nu(sc["D"], sc["grains"], sc["warmup"] + sc["duration"], nu)
    except Exception:  # noqa: BLE001 -- a geometry the model has no runs of
        return None


def runtime(config, run, tree, seed, attempt=1):
    """Minutes a run of a tree of results/ (a scale, or scale/variant) asks for at this attempt."""
    c = config.get("cluster", {})
    scale, _ = scales.tree_parts(tree)
    fixed = c.get("runtime", {})
    if tree in fixed or scale in fixed:  # the configuration's own figure for these runs
        minutes = fixed.get(tree, fixed.get(scale))
    else:
        s = predicted_seconds(run, tree, int(seed))
        if s is None:
            minutes = c.get("default_runtime", {}).get(scale, 4320)
        else:
            minutes = max(c.get("min_runtime", 10), math.ceil(c.get("margin", 2.0) * s / 60))
    minutes *= attempt
    if c.get("max_runtime"):  # a partition's limit: a longer run continues from its checkpoint
        minutes = min(minutes, c["max_runtime"])
    return int(minutes)


if __name__ == "__main__":  # the runtimes of a scale's or a variant's runs: cluster.py TREE
    cfg = scales.load()
    tree = sys.argv[1]
    scale, variant = scales.tree_parts(tree)
    runs = (
        [
            (r, s)
            for r in scales.variant_runs(variant, scale)
            for s in scales.seeds(r, scale, variant)
        ]
        if variant
        else scales.all_runs(scale)
    )
    for r, s in runs:
        p = predicted_seconds(r, tree, s)
        print(
            f"{r}_s{s}: predicted {'-' if p is None else f'{p / 3600:.2f} h'}, "
            f"asks {runtime(cfg, r, tree, s)} min"
        )
