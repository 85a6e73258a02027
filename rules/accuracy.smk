# The accuracy study (rules/accuracy.py): warm states -> grid runs -> study.json -> Fig. S1.
#   snakemake --cores 2 accuracy      re-runs the grid and rewrites paper/data/accuracy.json
# The paper and the planner read the committed paper/data/accuracy.json through ancient().
from accuracy import POINTS, SEEDS, WARM, run_files as accuracy_runs  # noqa: E402

ACC = "results/accuracy"


rule accuracy:
    input:
        "paper/data/accuracy.json",


rule accuracy_scene:
    input:
        "rules/accuracy.py",
        "rules/scales.py",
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
        "{params.py} rules/accuracy.py {wildcards.kind} {wildcards.name} {wildcards.seed} {output} "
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
        "{params.py} {input.script} {input.run} {output} > {log} 2>&1"
