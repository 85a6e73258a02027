# The accuracy study (rules/accuracy.py): warm states -> grid runs -> paper/data/accuracy.json -> Fig. S1.
#   snakemake --cores 2 accuracy      re-runs the grid and rewrites paper/data/accuracy.json
# The paper and the planner read the committed paper/data/accuracy.json through ancient().
import os
from rules.accuracy import POINTS, REFERENCES as ACCURACY_REFERENCES
from rules.accuracy import run_files as accuracy_runs, warm_files as accuracy_warm

ACC = "results/accuracy"


rule accuracy:
    input:
        f"{ACC}/study.done",


rule accuracy_scene:
    input:
        "rules/accuracy.py",
        "rules/scenes.py",
    output:
        f"{ACC}/scenes/{{kind}}_{{name}}_s{{seed}}.toml",
    wildcard_constraints:
        kind="warm|point",
    log:
        f"{ACC}/logs/scene_{{kind}}_{{name}}_s{{seed}}.log",
    params:
        py=PY,
    conda:
        CONDA
    shell:
        "{params.py} -m rules.accuracy {wildcards.kind} {wildcards.name} {wildcards.seed} {output} "
        "> {log} 2>&1"


# A warm state is an initial condition: neither a newer binary nor an edit of rules/accuracy.py
# makes it again (ancient); delete results/accuracy/warm/ to make the states anew.
rule accuracy_warm:
    input:
        scene=ancient(f"{ACC}/scenes/warm_{{name}}_s{{seed}}.toml"),
        binary=ancient("build/bin/chute"),
    output:
        f"{ACC}/warm/{{name}}_s{{seed}}.h5",
    log:
        f"{ACC}/logs/warm_{{name}}_s{{seed}}.log",
    conda:
        CONDA
    shell:
        "{input.binary} run {input.scene} -o {output} --quiet > {log} 2>&1"


rule accuracy_run:
    input:
        scene=f"{ACC}/scenes/point_{{name}}_s{{seed}}.toml",
        warm=lambda w: f"{ACC}/warm/{POINTS[w.name]['warm']}_s{w.seed}.h5",
        binary="build/bin/chute",
    output:
        temp(f"{ACC}/runs/{{name}}_s{{seed}}.h5"),
    log:
        f"{ACC}/logs/run_{{name}}_s{{seed}}.log",
    conda:
        CONDA
    shell:
        "{input.binary} run {input.scene} -o {output} --quiet > {log} 2>&1"


rule accuracy_reduce:
    input:
        run=f"{ACC}/runs/{{name}}_s{{seed}}.h5",
        script="figures/reduce.py",
    output:
        f"{ACC}/reduced/{{name}}_s{{seed}}.h5",
    log:
        f"{ACC}/logs/reduce_{{name}}_s{{seed}}.log",
    params:
        py=PY,
    conda:
        CONDA
    shell:
        "{params.py} -m figures.reduce {input.run} {output} > {log} 2>&1"


# Writes paper/data/accuracy.json (committed; no rule has it as output, so nothing re-runs the
# grid by itself) and the stamp.
rule accuracy_collect:
    input:
        runs=accuracy_runs("reduced"),
        warm=accuracy_warm(),
        references=[ancient(f) for fs in ACCURACY_REFERENCES.values() for f in fs],
        script="figures/collect_accuracy.py",
        checks=CHECK_SCRIPTS,
        loading="figures/runs.py",
        analysis=ANALYSIS,
    output:
        touch(f"{ACC}/study.done"),
    log:
        f"{ACC}/logs/collect.log",
    params:
        py=PY,
        reduced=lambda w, input: os.path.dirname(input.runs[0]),
    conda:
        CONDA
    shell:
        "{params.py} -m figures.collect_accuracy --runs {params.reduced} --out paper/data/accuracy.json "
        "> {log} 2>&1"


rule figure_accuracy:
    input:
        study=ancient("paper/data/accuracy.json"),
        script="figures/figS1_accuracy.py",
        style="figures/style.py",
        analysis=ANALYSIS,
    output:
        pdf="results/committed/figures/figS1.pdf",
        png="results/committed/figures/figS1.png",
    log:
        "results/committed/logs/figS1.log",
    params:
        py=PY,
    conda:
        CONDA
    shell:
        "{params.py} -m figures.figS1_accuracy --study {input.study} --out results/committed/figures/figS1 "
        "> {log} 2>&1"


rule accuracy_generated:
    input:
        study=ancient("paper/data/accuracy.json"),
        script="figures/accuracy_tables.py",
        binary=ancient("build/bin/chute"),  # the planner resolves scenes with `chute check`
        analysis=ANALYSIS,
    output:
        numbers="paper/generated/accuracy.tex",
        table="paper/generated/accuracy_table.tex",
    log:
        "results/committed/logs/accuracy_tables.log",
    params:
        py=PY,
    conda:
        CONDA
    shell:
        "{params.py} -m figures.accuracy_tables --study {input.study} --out paper/generated > {log} 2>&1"
