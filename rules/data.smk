# The committed long runs: paper/data/ holds their reduced files (see paper/data/README.md).
# No rule has them as output, so nothing re-makes them by itself; `snakemake --cores 2 data`
# runs the long scale and writes them again, with the stamp results/long/data.done.


rule data:
    input:
        f"results/{LONG}/data.done",


rule reduce_data:
    input:
        runs=[f"results/{LONG}/runs/{r}_s{s}.h5" for r, s in all_runs(LONG)],
        script="figures/reduce.py",
    output:
        touch(f"results/{LONG}/data.done"),
    log:
        f"results/{LONG}/logs/data.log",
    params:
        py=PY,
    conda:
        CONDA
    shell:
        "(for f in {input.runs}; do {params.py} -m figures.reduce $f paper/data/$(basename $f) "
        "|| exit 1; done) > {log} 2>&1"


rule measure_committed:
    input:
        runs=committed_runs,
        script="figures/measure.py",
        checks=CHECK_SCRIPTS,
        loading="figures/runs.py",
        published="figures/published.py",
        analysis=ANALYSIS,
    output:
        "results/{committed}/numbers/{fig}.json",
    log:
        "results/{committed}/logs/measure_{fig}.log",
    params:
        py=PY,
        long=LONG,
        data=committed_dir,
    conda:
        CONDA
    shell:
        "{params.py} -m figures.measure --figure {wildcards.fig} --runs {params.data} "
        "--scale {params.long} --out {output} > {log} 2>&1"


# The same runs under the capped re-entry (the variant `capped` of config/config.yaml), reduced
# into paper/data/capped/: `snakemake --cores 2 data_capped`.
rule data_capped:
    input:
        f"results/{LONG}/capped.done",


rule reduce_data_capped:
    input:
        runs=[f"results/{LONG}/capped/runs/{r}_s{s}.h5"
              for r in variant_runs("capped", LONG) for s in seeds(r, LONG, "capped")],
        script="figures/reduce.py",
    output:
        touch(f"results/{LONG}/capped.done"),
    log:
        f"results/{LONG}/logs/data_capped.log",
    params:
        py=PY,
    conda:
        CONDA
    shell:
        "(mkdir -p paper/data/capped && for f in {input.runs}; do {params.py} -m figures.reduce $f "
        "paper/data/capped/$(basename $f) || exit 1; done) > {log} 2>&1"


# The 2D runs at the letter's length against the committed ones (figures/length.py).
rule length_table:
    input:
        runs=ancient(sorted(glob.glob("paper/data/length/*/*.h5"))),
        script="figures/length.py",
        measure="figures/measure.py",
        checks=CHECK_SCRIPTS,
    output:
        "paper/generated/length_table.tex",
    log:
        "results/committed/logs/length_table.log",
    params:
        py=PY,
    conda:
        CONDA
    shell:
        "{params.py} -m figures.length --tex {output} > {log} 2>&1"


# The states of committed 3D chutes (figures/states.py; docs/model.md, "States of the chute"):
# the size study's widths and the 16a chute under each rule, named for the article's macros; and
# the state of the letter's chute at its committed checkpoint (figures/checkpoint_profile.py).
STATE_RUNS = {
    "widtheight": "paper/data/claims/claim_width08/spheres3d_poly15_s1.h5",
    "widthtwentyfour": "paper/data/claims/claim_width24/spheres3d_poly15_s1.h5",
    "widththirtytwo": "paper/data/claims/claim_width32/spheres3d_poly15_s1.h5",
    "line": "paper/data/spheres3d_poly15_s1.h5",
    "capped": "paper/data/capped/spheres3d_poly15_s1.h5",
}


rule states_table:
    input:
        runs=[ancient(p) for p in STATE_RUNS.values()],
        checkpoint=ancient("paper/data/checkpoints/letter32_capped/spheres3d_poly15_s1.h5.ckpt"),
        script="figures/states.py",
        reader="figures/checkpoint_profile.py",
    output:
        states="paper/generated/states.tex",
        checkpoint="paper/generated/checkpoint.tex",
    log:
        "results/committed/logs/states_table.log",
    params:
        py=PY,
        names=" ".join(STATE_RUNS),
    conda:
        CONDA
    shell:
        "({params.py} -m figures.states {input.runs} --tex {output.states} "
        "--names {params.names} && {params.py} -m figures.checkpoint_profile "
        "{input.checkpoint} --tex {output.checkpoint} lettercapped) > {log} 2>&1"
