# The article: generated numbers and table, then latexmk. The table sets the committed long runs
# (paper/data/) beside the published numbers; so do Figures 1-5 (results/committed/figures/,
# included through \figfile and labelled by \figsource of generated/figures.tex, which setup.tex
# inputs); the \resFig values come from SCALE, whose figures (results/<scale>/figures/) are drawn
# too. The PDF carries the commit and `git describe --dirty` of its build (generated/pdfinfo.tex)
# and no creation date (SOURCE_DATE_EPOCH: the commit's time), so it is reproducible.


rule generated:
    input:
        fig=expand("results/{scale}/numbers/{fig}.json", scale=SCALE, fig=FIGURES),
        committed=expand("results/committed/numbers/{fig}.json", fig=FIGURES),
        capped=expand("results/committed/capped/numbers/{fig}.json", fig=FIGURES),
        seeds=["results/committed/numbers/seeds.json",
               "results/committed/capped/numbers/seeds.json"],
        script="figures/tables.py",
        published=["figures/published.py", "figures/published_rules.py"],
        config="config/config.yaml",
        timings="paper/data/timings.json",
        provenance="figures/provenance.py",
        rules_script="figures/rules_summary.py",
        rule_runs=[ancient(f"{d}/{r}_s{s}.h5") for d in COMMITTED.values()
                   for r, s in all_runs(LONG)],
    output:
        numbers="paper/generated/numbers.tex",
        rules="paper/generated/rules.tex",
        table="paper/generated/table.tex",
        setup="paper/generated/setup.tex",
        figures="paper/generated/figures.tex",
    log:
        f"results/{SCALE}/logs/generated.log",
    params:
        py=PY,
        scale=SCALE,
    conda:
        CONDA
    shell:
        "{params.py} -m figures.tables --scale {params.scale} "
        "--figure-numbers results/{params.scale}/numbers --committed results/committed/numbers "
        "--committed-capped results/committed/capped/numbers "
        "--figures ../results/{params.scale}/figures/ "
        "--timings {input.timings} --out paper/generated > {log} 2>&1 && "
        "{params.py} -m figures.provenance tex --figures ../results/committed/figures "
        "--label 'committed long runs' --setup {output.setup} --out {output.figures} >> {log} 2>&1 && "
        "{params.py} -m figures.rules_summary --tex {output.rules} >> {log} 2>&1"


rule paper:
    input:
        tex="paper/main.tex",
        bib="paper/refs.bib",
        generated=rules.generated.output,
        figures=expand("results/committed/figures/{fig}.pdf", fig=FIGURES),
        capped_figures=expand("results/committed/capped/figures/{fig}.pdf", fig=FIGURES),
        scale_figures=expand("results/{scale}/figures/{fig}.pdf", scale=SCALE, fig=FIGURES),
        provenance="figures/provenance.py",
        accuracy=rules.accuracy_generated.output,
        accuracy_figure=rules.figure_accuracy.output.pdf,
        claims=rules.claims_generated.output,
        claims_figure=rules.figure_claims.output.pdf,
        size_study=rules.figure_size.output,
        flux_figure=rules.figure_flux.output,
        length=rules.length_table.output,
        states=rules.states_table.output,
    output:
        "paper/main.pdf",
    log:
        f"results/{SCALE}/logs/paper.log",
    params:
        py=PY,
    conda:
        CONDA
    shell:
        "{params.py} -m figures.provenance pdfinfo --out paper/generated/pdfinfo.tex > {log} 2>&1 && "
        "cd paper && SOURCE_DATE_EPOCH=$(git log -1 --format=%ct 2>/dev/null || echo 0) "
        "FORCE_SOURCE_DATE=1 latexmk -pdf -interaction=nonstopmode -halt-on-error main.tex "
        ">> ../{log} 2>&1"
