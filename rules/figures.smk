# Measurements and figures of one scale: each figure reads only the runs it shows. Beside each
# figure's numbers a provenance record (provenance_figN.json, figures/provenance.py): the commit
# and `git describe --dirty`, the scale, the run files read with their sizes and git_commit.
# Figures 1-5 of the committed long runs (paper/data/, through ancient() like the table) are drawn
# into results/committed/figures/; each figure names its source in a footer.

ANALYSIS = sorted(str(p.relative_to(workflow.basedir))
                  for p in Path(workflow.basedir).glob("figures/analysis/*.py"))
CHECK_SCRIPTS = ["figures/checks_profiles.py", "figures/checks_collisions.py"]


rule measure:
    input:
        runs=lambda w: run_files(w.scale, w.fig),
        script="figures/measure.py",
        checks=CHECK_SCRIPTS,
        loading="figures/runs.py",
        published="figures/published.py",
        analysis=ANALYSIS,
    output:
        "results/{scale}/numbers/{fig}.json",
    log:
        "results/{scale}/logs/measure_{fig}.log",
    params:
        py=PY,
    conda:
        CONDA
    shell:
        "{params.py} -m figures.measure --figure {wildcards.fig} --runs results/{wildcards.scale}/reduced "
        "--scale {wildcards.scale} --out {output} > {log} 2>&1"


rule provenance:
    input:
        runs=lambda w: run_files(w.scale, w.fig),
        numbers="results/{scale}/numbers/{fig}.json",
        script="figures/provenance.py",
    output:
        "results/{scale}/numbers/provenance_{fig}.json",
    log:
        "results/{scale}/logs/provenance_{fig}.log",
    params:
        py=PY,
    conda:
        CONDA
    shell:
        "{params.py} -m figures.provenance record --figure {wildcards.fig} --scale {wildcards.scale} "
        "--label 'scale: {wildcards.scale}' --out {output} {input.runs} > {log} 2>&1"


rule figure:
    input:
        runs=lambda w: run_files(w.scale, w.fig),
        numbers="results/{scale}/numbers/{fig}.json",
        script=figure_script,
        provenance="results/{scale}/numbers/provenance_{fig}.json",
        style="figures/style.py",
        loading="figures/runs.py",
    output:
        pdf="results/{scale}/figures/{fig}.pdf",
        png="results/{scale}/figures/{fig}.png",
    log:
        "results/{scale}/logs/{fig}.log",
    params:
        py=PY,
        module=figure_module,
    conda:
        CONDA
    shell:
        "{params.py} -m {params.module} --runs results/{wildcards.scale}/reduced --numbers {input.numbers} "
        "--out results/{wildcards.scale}/figures/{wildcards.fig} > {log} 2>&1"


rule provenance_committed:
    input:
        runs=committed_runs,
        numbers="results/{committed}/numbers/{fig}.json",
        script="figures/provenance.py",
    output:
        "results/{committed}/numbers/provenance_{fig}.json",
    log:
        "results/{committed}/logs/provenance_{fig}.log",
    params:
        py=PY,
        long=LONG,
        label=lambda w: "committed long runs" + (", capped re-entry"
                                                  if w.committed.endswith("capped") else ""),
    conda:
        CONDA
    shell:
        "{params.py} -m figures.provenance record --figure {wildcards.fig} --scale {params.long} "
        "--label '{params.label}' --out {output} {input.runs} > {log} 2>&1"


rule figure_committed:
    input:
        runs=committed_runs,
        numbers="results/{committed}/numbers/{fig}.json",
        provenance="results/{committed}/numbers/provenance_{fig}.json",
        script=figure_script,
        style="figures/style.py",
        loading="figures/runs.py",
    output:
        pdf="results/{committed}/figures/{fig}.pdf",
        png="results/{committed}/figures/{fig}.png",
    log:
        "results/{committed}/logs/{fig}.log",
    params:
        py=PY,
        module=figure_module,
        data=committed_dir,
    conda:
        CONDA
    shell:
        "{params.py} -m {params.module} --runs {params.data} --numbers {input.numbers} "
        "--out results/{wildcards.committed}/figures/{wildcards.fig} > {log} 2>&1"
