# The readings along the flux: every committed run of each rule read alone against its plug speed
# (figures/flux.py), drawn as Fig. S4 (figures/figS4_flux.py); and the headline readings seed by
# seed (figures/seeds.py).

localrules:
    flux_committed,
    figure_flux,
    seeds_committed,
    length_table,


rule flux_committed:
    input:
        runs=lambda w: [ancient(f"{committed_dir(w)}/{r}_s{s}.h5")
                        for r in present(LONG, list(HEADLINE_RUNS) + scales.sweep_runs(LONG))
                        for s in seeds(r, LONG)]
        + [ancient(p) for d in flux_dirs(w)[1:] for p in sorted(glob.glob(f"{d}/*.h5"))],
        script="figures/flux.py",
        summary="figures/rules_summary.py",
        measure="figures/measure.py",
        checks=CHECK_SCRIPTS,
        analysis=ANALYSIS,
    output:
        "results/{committed}/numbers/flux.json",
    log:
        "results/{committed}/logs/flux.log",
    params:
        py=PY,
        dirs=lambda w: " ".join(flux_dirs(w)),
    conda:
        CONDA
    shell:
        "{params.py} {input.script} --runs {params.dirs} --out {output} > {log} 2>&1"


rule figure_flux:
    input:
        line="results/committed/numbers/flux.json",
        capped="results/committed/capped/numbers/flux.json",
        script="figures/figS4_flux.py",
        style="figures/style.py",
    output:
        pdf="results/committed/figures/figS4.pdf",
        png="results/committed/figures/figS4.png",
        tex="paper/generated/flux.tex",
    log:
        "results/committed/logs/figS4.log",
    params:
        py=PY,
    conda:
        CONDA
    shell:
        "{params.py} {input.script} --line {input.line} --capped {input.capped} "
        "--out results/committed/figures/figS4 --tex {output.tex} > {log} 2>&1"


# The headline readings seed by seed, with Student-t intervals.
rule seeds_committed:
    input:
        runs=lambda w: [ancient(f"{committed_dir(w)}/{r}_s{s}.h5")
                        for r in list(HEADLINE_RUNS) + scales.sweep_runs(LONG)
                        for s in seeds(r, LONG)],
        script="figures/seeds.py",
        measure="figures/measure.py",
        checks=CHECK_SCRIPTS,
        published="figures/published.py",
        analysis=ANALYSIS,
    output:
        "results/{committed}/numbers/seeds.json",
    log:
        "results/{committed}/logs/seeds.log",
    params:
        py=PY,
        data=committed_dir,
    conda:
        CONDA
    shell:
        "{params.py} {input.script} --runs {params.data} --out {output} > {log} 2>&1"
