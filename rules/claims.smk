# Every claim of the letter as an experiment (figures/claims.py): its decision rule, the value
# measured on the committed long runs (paper/data/, through ancient() as in rules/data.smk) or
# the runs that would test it, and the verdict, as paper/generated/claims_table.tex. The
# published checks it reuses come from measure_committed's numbers.
#
# `snakemake --cores 2 claims` makes the experiments: the variants listed under `claims` in
# config/config.yaml, at the long scale, reduced into paper/data/claims/<variant>/ (committed; as
# with rules/data.smk no rule has them as output, so nothing re-makes them by itself).

localrules:
    claims,
    reduce_claims,
    claims_generated,
    size_study,
    figure_size,
    figure_claims,


rule claims:
    input:
        f"results/{LONG}/claims.done",


rule reduce_claims:
    input:
        runs=[f"results/{LONG}/{v}/runs/{r}_s{s}.h5" for v, r, s in CLAIM_RUNS],
        script="figures/reduce.py",
    output:
        touch(f"results/{LONG}/claims.done"),
    log:
        f"results/{LONG}/logs/claims.log",
    params:
        py=PY,
    conda:
        CONDA
    shell:
        "(for f in {input.runs}; do v=$(basename $(dirname $(dirname $f))); "
        "mkdir -p paper/data/claims/$v && "
        "{params.py} -m figures.reduce $f paper/data/claims/$v/$(basename $f) || exit 1; done) "
        "> {log} 2>&1"


rule claims_generated:
    input:
        committed=expand("results/committed/numbers/{fig}.json", fig=["fig1", "fig4", "fig5"]),
        runs=[ancient(f"paper/data/{r}_s{s}.h5") for r, s in all_runs(LONG)],
        claims=claim_files(),
        predicted=ancient("paper/data/claims/predicted.json"),
        binary=ancient("build/bin/chute"),  # the planner resolves scenes with `chute check`
        planner=["figures/plan.py", "rules/scenes.py"],
        script="figures/claims.py",
        modules=["figures/claims_rules.py", "figures/claims_committed.py",
                 "figures/claims_table.py",
                 "figures/claims_experiments.py", "figures/order.py"],
        checks=CHECK_SCRIPTS,
        loading="figures/runs.py",
        published="figures/published.py",
        analysis=ANALYSIS,
    output:
        table="paper/generated/claims_table.tex",
        summary="paper/generated/claims_summary.tex",
    log:
        "results/committed/logs/claims.log",
    params:
        py=PY,
    conda:
        CONDA
    shell:
        "{params.py} -m figures.claims --data paper/data --committed results/committed/numbers "
        "--out paper/generated > {log} 2>&1"


rule size_study:
    input:
        runs=[ancient(f"paper/data/spheres3d_poly15_s{s}.h5") for s in seeds("spheres3d_poly15", LONG)],
        claims=claim_files(SIZE_VARIANTS),
        script="figures/size_study.py",
        checks=CHECK_SCRIPTS,
        published="figures/published.py",
        analysis=ANALYSIS,
    output:
        "results/committed/numbers/size.json",
    log:
        "results/committed/logs/size_study.log",
    params:
        py=PY,
    conda:
        CONDA
    shell:
        "{params.py} -m figures.size_study --data paper/data --out {output} > {log} 2>&1"


rule figure_size:
    input:
        study=rules.size_study.output,
        script="figures/figS3_size.py",
        style="figures/style.py",
    output:
        pdf="results/committed/figures/figS3.pdf",
        png="results/committed/figures/figS3.png",
        table="paper/generated/size_table.tex",
    log:
        "results/committed/logs/figS3.log",
    params:
        py=PY,
    conda:
        CONDA
    shell:
        "{params.py} -m figures.figS3_size --study {input.study} --out results/committed/figures/figS3 "
        "--table {output.table} > {log} 2>&1"


rule figure_claims:
    input:
        runs=[ancient(f"paper/data/{r}_s{s}.h5") for r, s in all_runs(LONG)],
        claims=claim_files(),
        scripts=["figures/figS2_claims.py", "figures/claims_experiments.py",
                 "figures/claims_rules.py", "figures/order.py"],
        style="figures/style.py",
        checks=CHECK_SCRIPTS,
        analysis=ANALYSIS,
    output:
        pdf="results/committed/figures/figS2.pdf",
        png="results/committed/figures/figS2.png",
    log:
        "results/committed/logs/figS2.log",
    params:
        py=PY,
    conda:
        CONDA
    shell:
        "{params.py} -m figures.figS2_claims --data paper/data --out results/committed/figures/figS2 "
        "> {log} 2>&1"
