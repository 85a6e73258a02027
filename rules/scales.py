"""The workflow's scales and runs: which scenes each figure needs, and how big and long they are.

A run is a scene of sim/scenes/paper/ resized to a scale: the widths (x, and z in 3D chutes) and
the height are set, the grain count follows the volume (so the column fills the same fraction of
the height), and warm-up, duration and seeds are set. rules/scenes.py writes the
scene of one (run, scale, seed) with the observers the figures read. The values of each scale are
in config/config.yaml.
"""

import json
import pathlib

import yaml

ROOT = pathlib.Path(__file__).resolve().parent.parent
CONFIG = ROOT / "config" / "config.yaml"


def load(path=CONFIG):
    """The configuration file (validated by the Snakefile against config/schema.yaml)."""
    with open(path) as f:
        return yaml.safe_load(f)


# The scales (sizes, lengths, seeds, checkpoints, skipped runs) and the variants:
# config/config.yaml.
# The workflow replaces them with its own config (--config, --configfile: use()).
_config = load()
SCALES = _config["scales"]
VARIANTS = _config.get("variants", {})
CLAIMS = list(_config.get("claims", []))  # the variants of the target `claims`
# The sieve's re-entry rules (name -> scene overrides) and the rule of the main job.
REENTRY_RULES = _config["reentry_rules"]
REENTRY = {"main": _config["reentry"]}


def use(config):
    """Takes the scales and variants of the workflow's config (after --config and --configfile)."""
    SCALES.clear()
    SCALES.update(config["scales"])
    VARIANTS.clear()
    VARIANTS.update(config.get("variants", {}))
    CLAIMS[:] = config.get("claims", [])
    REENTRY_RULES.clear()
    REENTRY_RULES.update(config["reentry_rules"])
    REENTRY["main"] = config["reentry"]
    rules = [config["reentry"]] + [v.get("settings", {}).get("reentry") for v in VARIANTS.values()]
    unknown = sorted({r for r in rules if r is not None and r not in REENTRY_RULES})
    if unknown:
        raise ValueError(f"reentry: {', '.join(unknown)} not in reentry_rules (config/config.yaml)")
    unknown = [v for v in CLAIMS if v not in VARIANTS]
    if unknown:
        raise ValueError(f"claims: {', '.join(unknown)} not in variants (config/config.yaml)")


# Runs other than the sweep, by the figures that read them. A run named here is a scene of
# sim/scenes/paper/ with the same name.
RUNS = ["spheres3d_poly15", "spheres3d_poly01", "spheres3d_mono", "disks_poly15", "disks_mono",
        "spheres2d_poly15", "spheres2d_mono"]


def is_3d_chute(run):
    return run.startswith("spheres3d") or run.startswith("sweep")


def param(run, scale, key, variant=None):
    """A setting of the scale: the variant's `settings` where it gives one, else the run's own
    value where the scale's `runs` gives one, else the scale's (for `reentry`: the main job's)."""
    s = SCALES[scale]
    own = VARIANTS[variant].get("settings", {}) if variant else {}
    fallback = s.get(key, REENTRY["main"]) if key == "reentry" else s[key]
    return own.get(key, s.get("runs", {}).get(run, {}).get(key, fallback))


def variant_runs(variant, scale):
    """The runs a variant changes: its `runs`, where `all` stands for every run of the scale."""
    names = VARIANTS[variant]["runs"]
    if "all" in names:
        names = RUNS + sweep_runs(scale)
    return present(scale, names)


def seeds(run, scale, variant=None):
    kind = "sweep" if run.startswith("sweep") else ("3d" if is_3d_chute(run) else "")
    return param(run, scale, "seeds" + ("_" + kind if kind == "sweep" else kind), variant)


def scene_source(run):
    """The scene file of sim/scenes/paper/ a run is made from, and the sieve's p it sets (None:
    the file's own). The Fig. 3 sweep is one scene, sweep16.toml, run as sweep16_p<p>."""
    if run.startswith("sweep16_p"):
        return "sim/scenes/paper/sweep16.toml", float(run[len("sweep16_p"):])
    return f"sim/scenes/paper/{run}.toml", None


def sweep_runs(scale):
    """The Fig. 3 sweep: the 16a x 16a scenes of the paper shrunk to the scale."""
    return [f"sweep16_p{p:g}" for p in SCALES[scale]["sweep"]]


def present(scale, names):
    """The runs of `names` that a scale makes (its `skip` left out)."""
    return [r for r in names if r not in SCALES[scale].get("skip", [])]


def all_runs(scale):
    """(run, seed) pairs of a scale."""
    names = present(scale, RUNS + sweep_runs(scale))
    return [(r, s) for r in names for s in seeds(r, scale)]


# The runs each figure shows (its DAG: a figure depends on these runs only).
FIGURE_RUNS = {
    "fig1": lambda scale: ["spheres3d_poly15", "spheres3d_poly01"],
    "fig2": lambda scale: ["spheres3d_poly15"],
    "fig3": sweep_runs,
    "fig4": lambda scale: ["spheres3d_poly15", "disks_poly15", "spheres2d_poly15",
                           "spheres3d_mono", "disks_mono", "spheres2d_mono"],
    "fig5": lambda scale: ["spheres2d_poly15"],
}


def settings(run, scale, seed, variant=None):
    """Everything a run's scene takes from the configuration (the scene rule's params): box,
    lengths, seed, checkpoint interval (the variant's `settings` replacing the scale's), and the
    variant's `--set` overrides."""
    kind = "sweep" if run.startswith("sweep") else ("3d" if is_3d_chute(run) else "2d")
    suffix = "_sweep" if kind == "sweep" else kind
    if variant and run not in variant_runs(variant, scale):
        raise ValueError(f"variant {variant} has no run {run} (its runs: "
                         f"{', '.join(variant_runs(variant, scale))})")

    def get(key):
        return param(run, scale, key, variant)
    has_checkpoint = "checkpoint" in SCALES[scale] or "checkpoint" in (
        VARIANTS[variant].get("settings", {}) if variant else {})
    return dict(kind=kind, width=get("width" + suffix), height=get("height"),
                warmup=get("warmup" + suffix), duration=get("duration" + suffix), seed=int(seed),
                checkpoint=get("checkpoint") if has_checkpoint else None,
                set=list(REENTRY_RULES[get("reentry")])
                + (list(VARIANTS[variant].get("set", [])) if variant else []))


def tree_parts(tree):
    """(scale, variant or None) of a tree of results/: results/<scale>/ or
    results/<scale>/<variant>/."""
    scale, _, variant = tree.partition("/")
    return scale, variant or None


def settings_json(tree, run, seed):
    """settings() of a run in a tree of results/ as JSON (the scene rule's params)."""
    scale, variant = tree_parts(tree)
    return json.dumps(settings(run, scale, seed, variant), sort_keys=True)


def variant_files(scale, variant):
    """The reduced files of a variant's runs at a scale."""
    if not variant:
        raise ValueError("target variant: give --config variant=NAME, one of "
                         f"{', '.join(VARIANTS) or '(none)'} (config/config.yaml: variants)")
    return [f"results/{scale}/{variant}/reduced/{r}_s{s}.h5"
            for r in variant_runs(variant, scale) for s in seeds(r, scale, variant)]


def claim_runs(scale):
    """(variant, run, seed) of every run of the target `claims` at a scale."""
    return [(v, r, s) for v in CLAIMS for r in variant_runs(v, scale) for s in seeds(r, scale, v)]


def run_files(scale, fig, where="reduced"):
    """The (reduced) files of the runs a figure shows, every seed."""
    return [f"results/{scale}/{where}/{r}_s{s}.h5"
            for r in present(scale, FIGURE_RUNS[fig](scale)) for s in seeds(r, scale)]
