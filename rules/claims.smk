# Every claim of the letter as an experiment (figures/claims.py): its decision rule, the value
# measured on the committed long runs (paper/data/, through ancient() as in rules/data.smk) or
# the runs that would test it, and the verdict, as paper/generated/claims_table.tex. The
# published checks it reuses come from measure_committed's numbers. A local rule (Snakefile).


localrules:
    claims_generated,


rule claims_generated:
    input:
        committed=expand("results/committed/numbers/{fig}.json", fig=["fig1", "fig4", "fig5"]),
        runs=[ancient(f"paper/data/{r}_s{s}.h5") for r, s in all_runs(LONG)],
        script="figures/claims.py",
        checks=CHECK_SCRIPTS,
        loading="figures/runs.py",
        published="figures/published.py",
        analysis=ANALYSIS,
    output:
        table="paper/generated/claims_table.tex",
    log:
        "results/committed/logs/claims.log",
    params:
        py=PY,
    conda:
        CONDA
    shell:
        "{params.py} {input.script} --data paper/data --committed results/committed/numbers "
        "--out paper/generated > {log} 2>&1"
