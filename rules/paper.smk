# The article: generated numbers and table, then latexmk. The table sets the committed long runs
# (paper/data/) beside the published numbers; the figures and \resFig values come from SCALE.


rule generated:
    input:
        fig=expand("results/{scale}/numbers/{fig}.json", scale=SCALE, fig=FIGURES),
        committed=expand("results/committed/numbers/{fig}.json", fig=FIGURES),
        script="figures/tables.py",
        published="figures/published.py",
        config="config/config.yaml",
        timings="paper/data/timings.json",
    output:
        numbers="paper/generated/numbers.tex",
        table="paper/generated/table.tex",
        setup="paper/generated/setup.tex",
    log:
        f"results/{SCALE}/logs/generated.log",
    params:
        py=PY,
        scale=SCALE,
    conda:
        CONDA
    shell:
        "{params.py} {input.script} --scale {params.scale} "
        "--figure-numbers results/{params.scale}/numbers --committed results/committed/numbers "
        "--figures ../results/{params.scale}/figures/ "
        "--timings {input.timings} --out paper/generated > {log} 2>&1"


rule paper:
    input:
        tex="paper/main.tex",
        bib="paper/refs.bib",
        generated=rules.generated.output,
        figures=expand("results/{scale}/figures/{fig}.pdf", scale=SCALE, fig=FIGURES),
        accuracy=rules.accuracy_generated.output,
        accuracy_figure=rules.figure_accuracy.output.pdf,
    output:
        "paper/main.pdf",
    log:
        f"results/{SCALE}/logs/paper.log",
    conda:
        CONDA
    shell:
        "cd paper && latexmk -pdf -interaction=nonstopmode -halt-on-error main.tex "
        "> ../{log} 2>&1"
