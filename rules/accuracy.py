"""The accuracy study: what each headline result's error costs in wall-clock time here.

    /usr/bin/python3 -m rules.accuracy warm NAME SEED OUT.toml    scene of a warm state
    /usr/bin/python3 -m rules.accuracy point NAME SEED OUT.toml   scene of a grid run

Each grid run starts from a warm state (`[state] file`, the final grains of a warm-up run of its
own seed) and measures for T after it, so a short run costs its T only and the grid's seeds are
independent columns. The references are the committed long runs (paper/data/), at least ten times
longer than the grid's longest run:
  disks   2D disks, 15% polydispersity, 32a x 400a: alpha in the glass, the glass packing fraction
          and the walls' share of the weight; reference disks_poly15 s1 + s2, 2 x 1500.
  sweep   3D chutes 8a x 400a x 8a at p = 0.1, 0.8, 0.995: the slope of delta v against v_y over
          these three; reference sweep16_p*_s1, 150 each.
Axes: run length T (two decades each), size (cross-section and height), seeds 1-4, and the
shortcuts (TC at three t_c, an elastic threshold, coarser sampling, constant restitution), each at
T = 50 after SHORTCUT_WARMUP against the exact run of the same seed, warm-up and window.
"""
import pathlib
import sys

from rules import scenes

SEEDS = [1, 2, 3, 4]
GRID_SEED = 1000  # grid runs draw from seed GRID_SEED + s, not the warm-up's stream again
SWEEP_P = [0.1, 0.8, 0.995]

# Warm states: base run, box (width, height), warm-up time (the references' own warm-up).
WARM = {
    "disks32x400": dict(run="disks_poly15", width=32.0, height=400.0, warmup=500.0),
    "disks16x400": dict(run="disks_poly15", width=16.0, height=400.0, warmup=500.0),
    "disks16x200": dict(run="disks_poly15", width=16.0, height=200.0, warmup=500.0),
    "disks64x400": dict(run="disks_poly15", width=64.0, height=400.0, warmup=500.0),
}
WARM.update(
    {
        f"sweep8_p{p:g}": dict(run=f"sweep16_p{p:g}", width=8.0, height=400.0, warmup=100.0)
        for p in SWEEP_P
    }
)
# Two sizes inside the measured ones, run after the cost model was fixed, to check it (held out of
# every fit: figures/analysis/cost.py HELD_OUT); two seeds each.
CHECK_SIZES = {"disks48x400": (48.0, 400.0), "disks24x300": (24.0, 300.0)}
CHECK_SEEDS = [1, 2]
WARM.update(
    {
        n: dict(run="disks_poly15", width=w, height=h, warmup=500.0)
        for n, (w, h) in CHECK_SIZES.items()
    }
)

LENGTHS_DISKS = [1.5, 5.0, 15.0, 50.0, 150.0]
LENGTHS_SWEEP = [0.15, 1.5, 15.0]
SHORTCUT_T = 50.0
SHORTCUT_WARMUP = 20.0  # shortcut runs settle into their own steady state before measuring
SAMPLING = 0.5  # the workflow's sampling interval of profiles and width
SWEEP_SAMPLING = 0.05  # the sweep's, so the shortest run has three samples

# Shortcuts: name -> (changes to [restitution], sampling interval).
SHORTCUTS = {
    "tc1e-4": ({"tc": 1e-4}, SAMPLING),
    "tc1e-3": ({"tc": 1e-3}, SAMPLING),
    "tc1e-2": ({"tc": 1e-2}, SAMPLING),
    "elastic0.01": ({"elastic_below": 0.01}, SAMPLING),
    "elastic0.1": ({"elastic_below": 0.1}, SAMPLING),
    "every2": ({}, 2.0),
    "every10": ({}, 10.0),
    "constant0.9": ({"law": "constant", "mu": 0.9}, SAMPLING),
}


def point(warm, T, shortcut=None, warmup=0.0):
    return dict(warm=warm, T=T, shortcut=shortcut, warmup=warmup)


# The grid: name -> point. "disks32x400_T50_paired" is the exact run the shortcuts are set
# against: the same seed, warm-up and window in time as each shortcut run.
POINTS = {f"disks32x400_T{T:g}": point("disks32x400", T) for T in LENGTHS_DISKS}
POINTS.update(
    {
        f"{w}_T{SHORTCUT_T:g}": point(w, SHORTCUT_T)
        for w in ("disks16x400", "disks16x200", "disks64x400")
    }
)
POINTS.update(
    {
        f"disks32x400_T{SHORTCUT_T:g}_{c}": point("disks32x400", SHORTCUT_T, c, SHORTCUT_WARMUP)
        for c in SHORTCUTS
    }
)
POINTS[f"disks32x400_T{SHORTCUT_T:g}_paired"] = point(
    "disks32x400", SHORTCUT_T, warmup=SHORTCUT_WARMUP
)
POINTS.update(
    {f"sweep8_p{p:g}_T{T:g}": point(f"sweep8_p{p:g}", T) for p in SWEEP_P for T in LENGTHS_SWEEP}
)
POINTS.update({f"{n}_T{SHORTCUT_T:g}": point(n, SHORTCUT_T) for n in CHECK_SIZES})


def seeds_of(warm):
    """Seeds of a warm state and of the grid points started from it."""
    return CHECK_SEEDS if warm in CHECK_SIZES else SEEDS


REFERENCES = {
    "disks": [f"paper/data/disks_poly15_s{s}.h5" for s in (1, 2)],
    "sweep": [f"paper/data/sweep16_p{p:g}_s1.h5" for p in SWEEP_P],
}


def warm_file(name, seed):
    return f"results/accuracy/warm/{name}_s{seed}.h5"


def run_files(where="runs"):
    """The grid's run files (`where` = "reduced": their reduced files)."""
    return [
        f"results/accuracy/{where}/{name}_s{s}.h5"
        for name, p in POINTS.items()
        for s in seeds_of(p["warm"])
    ]


def warm_files():
    return [warm_file(w, s) for w in WARM for s in seeds_of(w)]


def warm_scene(name, seed):
    w = WARM[name]
    scene = scenes.build(w["run"], "long", seed, width=w["width"], height=w["height"])
    scene["run"].update(warmup=w["warmup"], duration=0.5)
    scene.pop("observe")
    scene.pop("checkpoint", None)
    return scene


def point_scene(name, seed):
    p = POINTS[name]
    w = WARM[p["warm"]]
    scene = scenes.build(w["run"], "long", seed, width=w["width"], height=w["height"])
    del scene["grains"]
    scene["state"] = {"file": warm_file(p["warm"], seed)}
    law, every = ({}, SWEEP_SAMPLING if name.startswith("sweep") else SAMPLING)
    if p["shortcut"]:
        law, every = SHORTCUTS[p["shortcut"]]
        if law.get("law") == "constant":
            scene["restitution"] = {"law": "constant"}
        scene["restitution"].update({k: v for k, v in law.items() if k != "law"})
    for obs in ("profiles", "width"):
        if obs in scene["observe"]:
            scene["observe"][obs]["every"] = every
    scene["observe"].pop("snapshots", None)
    scene["run"].update(warmup=p["warmup"], duration=p["T"], seed=GRID_SEED + seed)
    scene.pop("checkpoint", None)
    return scene


def main(argv):
    if len(argv) != 5 or argv[1] not in ("warm", "point"):
        sys.exit("usage: accuracy.py warm|point NAME SEED OUT.toml")
    kind, name, seed, out = argv[1], argv[2], int(argv[3]), pathlib.Path(argv[4])
    scene = (warm_scene if kind == "warm" else point_scene)(name, seed)
    scenes.write(
        out, f"# accuracy study, {kind} {name}, seed {seed}: written by rules/accuracy.py", scene
    )


if __name__ == "__main__":
    main(sys.argv)
