# The paper's workflow: runs -> reduced runs -> measurements -> figures -> paper/main.pdf.
#   snakemake --cores 2 figures|paper|test [--config scale=smoke|quick|long|paper]
#   snakemake --cores 2 variant --config scale=smoke variant=NAME
# Scales, variants and cluster resources: config/config.yaml (schema: config/schema.yaml); the runs
# of each figure: rules/scales.py. The committed long runs (paper/data/) enter the paper's table
# through ancient(), so a newer binary does not re-run them (rules/data.smk).
import re

from snakemake.exceptions import WorkflowError
from snakemake.utils import validate


# Each job's shell waits for its command when it gets SIGTERM, then exits with the command's
# status (bash runs a trap only once the foreground command has ended). SLURM sends SIGTERM to
# every process of a job step (the profile's --signal before a time limit, the limit itself,
# scancel): a shell killed at once ends the job, the step ends, and SLURM kills what is left of
# it, chute before it has written its checkpoint (seen on the one-node SLURM of
# envs/slurm-local). Snakemake's own prefix is "set -euo pipefail; ".
shell.prefix("set -euo pipefail; trap 'exit $?' TERM; ")


# Next to the Snakefile itself (also when it is a link, as in a checkout of links to the workflow).
CONFIG_DIR = Path(workflow.main_snakefile).resolve().parent / "config"


configfile: str(CONFIG_DIR / "config.yaml")


validate(config, str(CONFIG_DIR / "schema.yaml"))


include: "rules/common.smk"


wildcard_constraints:
    scale="|".join(re.escape(s) for s in SCALES),
    run="|".join(re.escape(r) for r in sorted(ALL_RUN_NAMES, key=len, reverse=True)),
    seed="[0-9][0-9]*",
    fig="fig[0-9]",
    committed="committed(/capped)?",


include: "rules/simulate.smk"
include: "rules/figures.smk"
include: "rules/data.smk"
include: "rules/accuracy.smk"
include: "rules/claims.smk"
include: "rules/flux.smk"
include: "rules/paper.smk"


# Everything but the simulation runs is small: on a cluster it runs where snakemake runs. The
# cluster jobs are the rules of SIMULATIONS; a new rule must be added to one of the two lists.
SIMULATIONS = {"run", "run_paper", "accuracy_warm", "accuracy_run"}


localrules:
    figures,
    test,
    binary,
    scene,
    reduce,
    variant,
    measure,
    provenance,
    figure,
    provenance_committed,
    figure_committed,
    data,
    reduce_data,
    data_capped,
    reduce_data_capped,
    measure_committed,
    accuracy,
    accuracy_scene,
    accuracy_reduce,
    accuracy_collect,
    figure_accuracy,
    accuracy_generated,
    generated,
    paper,


_unplaced = {r.name for r in workflow.rules} - workflow._localrules - SIMULATIONS
if _unplaced:
    raise WorkflowError(f"rules neither local nor simulations (Snakefile): {sorted(_unplaced)}")


rule figures:
    input:
        expand("results/{scale}/figures/{fig}.{ext}", scale=SCALE, fig=FIGURES, ext=["pdf", "png"]),
        expand("results/committed/figures/{fig}.{ext}", fig=FIGURES, ext=["pdf", "png"]),
        expand("results/committed/capped/figures/{fig}.{ext}", fig=FIGURES, ext=["pdf", "png"]),
        rules.figure_accuracy.output,


rule test:
    input:
        "build/bin/chute",
        "paper/main.pdf",
    log:
        f"results/{SCALE}/logs/test.log",
    params:
        py=PY,
    threads: workflow.cores
    conda:
        "envs/environment.yml"  # relative to this file
    shell:
        "(ctest --test-dir build --output-on-failure -j{threads} && "
        "{params.py} -m pytest -q tests) > {log} 2>&1"
