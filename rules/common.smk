# Shared by the files of rules/ - the interpreter, the scale, the variant, the runs of a figure, the
# committed long runs of a figure.
# rules/ and figures/ are packages of the repository root, which snakemake puts on sys.path (the
# Snakefile's folder); the scripts run as modules from there (`{params.py} -m figures.measure`).
import glob
import sys

from rules import scales

scales.use(config)  # the scales and variants of config/config.yaml, --config and --configfile
from rules.scales import SCALES, VARIANTS, FIGURE_RUNS, RUNS, all_runs, present, run_files, seeds
from rules.scales import settings_json, tree_parts, variant_files, variant_runs
from rules import cluster

# The interpreter of the scripts: Snakemake's own (Debian's, with numpy and h5py), or under
# --use-conda the environment's `python`.
PY = "python" if workflow.use_conda else sys.executable
SCALE = config["scale"]
if SCALE not in SCALES:
    raise ValueError(f"--config scale={SCALE}: must be one of {', '.join(SCALES)}")
VARIANT = config.get("variant", "")
if VARIANT and VARIANT not in VARIANTS:
    raise ValueError(f"--config variant={VARIANT}: must be one of {', '.join(VARIANTS) or '(none)'}"
                     " (config/config.yaml: variants)")
FIGURES = sorted(FIGURE_RUNS)
LONG = "long"
CONDA = "../envs/environment.yml"  # relative to rules/, where the rules that use it live

# Every run name of every scale (the wildcard `run`), and the trees of results/: a scale
# (results/<scale>/) or a scale and a variant (results/<scale>/<variant>/).
ALL_RUN_NAMES = sorted({r for s in SCALES for r in RUNS + scales.sweep_runs(s)})
TREE = "({})(/({}))?".format("|".join(re.escape(s) for s in SCALES),
                             "|".join(re.escape(v) for v in VARIANTS) or "(?!)")



# The committed long runs of each re-entry rule: results/committed/ reads paper/data/ (the line),
# results/committed/capped/ reads paper/data/capped/ (the wildcard `committed`).
COMMITTED = {"committed": "paper/data", "committed/capped": "paper/data/capped"}


# The runs of the headline readings read seed by seed (figures/seeds.py).
HEADLINE_RUNS = ("disks_poly15", "spheres2d_poly15", "spheres3d_poly15")


def figure_script(w):
    """figures/figN_*.py, the drawing of figure N."""
    return next(str(p.relative_to(workflow.basedir))
                for p in Path(workflow.basedir, "figures").glob(f"{w.fig}_*.py"))


def figure_module(w):
    """The module of the drawing of figure N (figures.figN_...), run with `python -m`."""
    return ".".join(Path(figure_script(w)).with_suffix("").parts)


def committed_dir(w):
    return COMMITTED[w.get("committed", "committed")]


def flux_dirs(w):
    """The committed folders a rule's Fig. S4 reads: its long runs, and the 2D chutes along the
    flux (<its folder>/flux2d/<variant>/: paper/data/flux2d/, paper/data/capped/flux2d/)."""
    extra = sorted(glob.glob(f"{committed_dir(w)}/flux2d/*/"))
    return [committed_dir(w)] + [d.rstrip("/") for d in extra]


def committed_runs(w):
    """The committed long runs of a figure (paper/data/ or paper/data/capped/), read through
    ancient()."""
    return [ancient(f"{committed_dir(w)}/{r}_s{s}.h5")
            for r in present(LONG, FIGURE_RUNS[w.fig](LONG)) for s in seeds(r, LONG)]


# The runs of the target `claims` (rules/claims.smk): (variant, run, seed) at the long scale.
CLAIM_RUNS = scales.claim_runs(LONG)


# The claim experiments' files as rules/claims.smk reads them: committed, through ancient(); a
# variant not yet run is left out (its claims read "not yet run").
def claim_files(variants=None):
    return [ancient(f"paper/data/claims/{v}/{r}_s{s}.h5") for v, r, s in CLAIM_RUNS
            if (variants is None or v in variants)
            and os.path.exists(f"paper/data/claims/{v}/{r}_s{s}.h5")]


SIZE_VARIANTS = [v for v in scales.CLAIMS if v.startswith("claim_width")]
