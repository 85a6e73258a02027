# The simulator and its runs: build the binary, write each run's scene, run it, reduce it.
# A run lives in a tree of results/: results/<scale>/ (the baseline) or results/<scale>/<variant>/
# (its `set` overrides, config/config.yaml: variants).

SIM_SOURCES = sorted(str(p.relative_to(workflow.basedir))
                     for p in Path(workflow.basedir).glob("sim/**/*") if p.is_file()
                     and p.suffix in (".cpp", ".hpp") and "fuzz" not in p.parts
                     and "tests" not in p.parts and "bench" not in p.parts)


# -march=native unless config cluster.native is false (the SLURM profiles: config/slurm.yaml).
rule binary:
    input:
        "CMakeLists.txt",
        SIM_SOURCES,
    output:
        "build/bin/chute",
    log:
        "build/logs/binary.log",
    params:
        native="ON" if config["cluster"]["native"] else "OFF",
    threads: workflow.cores
    conda:
        CONDA
    shell:
        "(cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DCHUTE_NATIVE={params.native} && "
        "cmake --build build -j{threads} --target chute && touch {output}) > {log} 2>&1"


rule scene:
    input:
        "rules/scenes.py",
        lambda w: scales.scene_source(w.run)[0],
    output:
        "results/{tree}/scenes/{run}_s{seed}.toml",
    wildcard_constraints:
        tree=TREE,
    log:
        "results/{tree}/logs/scene_{run}_s{seed}.log",
    params:
        py=PY,
        scale=lambda w: tree_parts(w.tree)[0],
        # the run's values of config/config.yaml: a change re-runs only the runs that read it
        settings=lambda w: settings_json(w.tree, w.run, w.seed),
    conda:
        CONDA
    shell:
        "{params.py} -m rules.scenes {wildcards.run} {params.scale} {wildcards.seed} {output} "
        "{params.settings:q} > {log} 2>&1"


# A run asks the cluster for cluster.runtime() minutes (the planner's prediction, rules/cluster.py)
# times the attempt; killed by SIGTERM or SIGUSR1 (a time limit) it writes a checkpoint and exits
# with status 4, and the retry (or the next snakemake call) continues it there (--resume).
# The paper scale's run files are protected (read-only; rule run_paper), the others' are not.
for _name, _tree, _protect in [("run", f"(?!paper(/|$)){TREE}", False),
                               ("run_paper", f"(?=paper(/|$)){TREE}", True)]:

    rule:
        name:
            _name
        input:
            scene="results/{tree}/scenes/{run}_s{seed}.toml",
            binary="build/bin/chute",
        output:
            protected("results/{tree}/runs/{run}_s{seed}.h5")
            if _protect
            else "results/{tree}/runs/{run}_s{seed}.h5",
        wildcard_constraints:
            tree=_tree,
        log:
            "results/{tree}/logs/run_{run}_s{seed}.log",
        benchmark:
            "results/{tree}/benchmarks/run_{run}_s{seed}.tsv"
        resources:
            runtime=lambda w, attempt: cluster.runtime(config, w.run, w.tree, w.seed, attempt),
            mem_mb=config["cluster"]["mem_mb"],
        conda:
            CONDA
        shell:
            "{input.binary} run {input.scene} -o {output} --resume > {log} 2>&1"


rule reduce:
    input:
        run="results/{tree}/runs/{run}_s{seed}.h5",
        script="figures/reduce.py",
    output:
        "results/{tree}/reduced/{run}_s{seed}.h5",
    wildcard_constraints:
        tree=TREE,
    log:
        "results/{tree}/logs/reduce_{run}_s{seed}.log",
    params:
        py=PY,
    conda:
        CONDA
    shell:
        "{params.py} -m figures.reduce {input.run} {output} > {log} 2>&1"


# snakemake --cores 2 variant --config scale=smoke variant=NAME
rule variant:
    input:
        lambda w: variant_files(SCALE, VARIANT),
