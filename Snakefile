# The paper's workflow: runs -> reduced runs -> measurements -> figures -> paper/main.pdf.
#   snakemake --cores 2 figures|paper|test [--config scale=smoke|quick|long|paper]
# Scales and runs: rules/scales.py. The committed long runs (paper/data/) enter the paper's
# table through ancient(), so a newer binary does not re-run them (rules/data.smk).


wildcard_constraints:
    scale="smoke|quick|long|paper",
    run="[a-z][a-z0-9_.]*?",
    seed="[0-9][0-9]*",
    fig="fig[0-9]",


include: "rules/common.smk"
include: "rules/simulate.smk"
include: "rules/figures.smk"
include: "rules/data.smk"
include: "rules/accuracy.smk"
include: "rules/paper.smk"


rule figures:
    input:
        expand("results/{scale}/figures/{fig}.{ext}", scale=SCALE, fig=FIGURES, ext=["pdf", "png"]),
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
        CONDA
    shell:
        "(ctest --test-dir build --output-on-failure -j{threads} && "
        "{params.py} -m pytest -q tests) > {log} 2>&1"
