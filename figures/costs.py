"""What each published figure costs at each scale here: the wall-clock time of the runs it reads.

    /usr/bin/python3 -m figures.costs [--study paper/data/accuracy.json]

Prints a Markdown table (README.md, "What a figure costs"). Smoke and quick: the runs' own
wall-clock times from results/{smoke,quick}/reduced/ (one run per core). Long: paper/data/, whose
runs shared the two cores two at a time, so their wall-clock times are scaled by the
sharing factor of that batch (2 cores x its wall-clock time / the runs' summed wall-clock time,
paper/data/timings.json). Paper: predicted by the accuracy study's cost model
(figures/analysis/cost.py) for 2D runs; for the 3D chutes, which the model measured at 8a only,
from the soak of the 43,200-sphere chute (sim/bench/soak-2026-12-12.txt): 1.0e9 events in 107.5
time units at 4.0e5 events per second. A run read by several figures counts for each.
"""
import argparse
import glob
import json
import os

from figures import runs
from figures.analysis import cost
from rules import scales
from rules import scenes

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


SOAK = dict(events=1.000053461e9, sim_time=107.5, grains=43200, rate=4.0e5)


def wall(path):
    return float(runs.attributes(path)["wall_seconds"])


def measured(scale, fig, where):
    files = scales.run_files(scale, fig, where)
    found = [f for f in files if os.path.exists(os.path.join(ROOT, f))]
    return sum(wall(os.path.join(ROOT, f)) for f in found), len(found), len(files)


def sharing_factor():
    with open(os.path.join(ROOT, "paper", "data", "timings.json")) as f:
        t = json.load(f)["long"]
    total = sum(wall(p) for p in glob.glob(os.path.join(ROOT, "paper", "data", "*_s*.h5")))
    return 2 * 60 * t["wall_minutes"] / total


def predicted_paper(fig, cm):
    total = 0.0
    for run in scales.present("paper", scales.FIGURE_RUNS[fig]("paper")):
        for seed in scales.seeds(run, "paper"):
            sc = scenes.build(run, "paper", seed)
            n, box = sc["grains"]["count"], sc["box"]["size"]
            T = sc["run"]["warmup"] + sc["run"]["duration"]
            if sc["dimension"] == 2:
                total += cm.wall(n, T, box[0], box[1])
            else:
                nu = SOAK["events"] / (SOAK["grains"] * SOAK["sim_time"])
                total += nu * n * T / SOAK["rate"]
    return total


def human(s):
    if s < 120:
        return f"{s:.0f} s"
    if s < 2 * 3600:
        return f"{s / 60:.0f} min"
    if s < 3 * 86400:
        return f"{s / 3600:.1f} h"
    return f"{s / 86400:.0f} days"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--study", default=os.path.join(ROOT, "paper", "data", "accuracy.json"))
    a = ap.parse_args()
    with open(a.study) as f:
        study = json.load(f)
    cm = cost.CostModel(study, cost.fitted_runs(study))
    share = sharing_factor()
    print("| figure | smoke | quick | long | paper (predicted) |")
    print("|---|---|---|---|---|")
    for fig in sorted(scales.FIGURE_RUNS):
        cells = []
        for scale in ("smoke", "quick"):
            s, n, want = measured(scale, fig, "reduced")
            cells.append(human(s) + ("" if n == want else f" ({n} of {want} runs)"))
        long_files = [
            f.replace("results/long/reduced/", "paper/data/") for f in scales.run_files("long", fig)
        ]
        s = sum(wall(os.path.join(ROOT, f)) for f in long_files) * share
        cells.append(human(s))
        cells.append(human(predicted_paper(fig, cm)))
        print(f"| {fig} | " + " | ".join(cells) + " |")
    print(f"\nCore time of the runs a figure reads; long: wall-clock x {share:.2f} (sharing).")


if __name__ == "__main__":
    main()
