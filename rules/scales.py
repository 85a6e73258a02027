"""The workflow's scales and runs: which scenes each figure needs, and how big and long they are.

A run is a scene of sim/scenes/paper/ resized to a scale: the widths (x, and z in 3D chutes) and
the height are set, the grain count follows the volume (so the column fills the same fraction of
the height), and warm-up, duration and seeds are set. rules/scenes.py writes the
scene of one (run, scale, seed) with the observers the figures read.
"""

# Monodisperse spheres in 2D sit in a gap of 0.002a between the front and back walls, so they hit
# those walls about a thousand times more often than the polydisperse ones: a 2,400-grain run
# costs about 4 core-seconds per time unit here, two core-hours at the long scale. Left out of the
# quick and long scales (`skip`); the smoke and paper scales keep it.
SLOW = ["spheres2d_mono"]

# Each scale: widths (x, and z in 3D) of the 3D chutes, the 2D chutes and the Fig. 3 sweep, in a;
# the height in a; warm-up and measured time of the 2D, 3D and sweep runs; seeds (the sweep uses
# seed 1); the p values of the sweep; `checkpoint`, the simulated time between checkpoints (a
# killed run is resumed by the next `snakemake` call); and `runs`, settings of single runs that
# differ. The paper's widths are 32a (16a for one sweep) and its height 400a.
SCALES = {
    # Seconds per run: checks that every stage runs, not the physics.
    "smoke": dict(width3d=8.0, width2d=8.0, width_sweep=8.0, height=100.0,
                  warmup3d=4.0, duration3d=4.0, warmup2d=4.0, duration2d=4.0,
                  warmup_sweep=4.0, duration_sweep=4.0, seeds=[1], seeds3d=[1],
                  sweep=[0.1, 0.9]),
    # The default: the whole figure set in well under an hour on two cores.
    "quick": dict(width3d=8.0, width2d=32.0, width_sweep=8.0, height=400.0,
                  warmup3d=80.0, duration3d=100.0, warmup2d=150.0, duration2d=300.0,
                  warmup_sweep=80.0, duration_sweep=60.0, seeds=[1], seeds3d=[1],
                  sweep=[0.01, 0.1, 0.6, 0.995], skip=SLOW),
    # The committed runs of paper/data/ (about four core-hours here).
    "long": dict(width3d=16.0, width2d=32.0, width_sweep=8.0, height=400.0,
                 warmup3d=120.0, duration3d=180.0, warmup2d=500.0, duration2d=1500.0,
                 warmup_sweep=100.0, duration_sweep=150.0, seeds=[1, 2], seeds3d=[1, 2],
                 sweep=[0.01, 0.1, 0.4, 0.6, 0.8, 0.9, 0.95, 0.99, 0.995], checkpoint=100.0,
                 runs={"disks_mono": dict(seeds=[1]),
                       "spheres3d_poly01": dict(width3d=8.0, seeds3d=[1]),
                       "spheres3d_mono": dict(width3d=8.0, seeds3d=[1])},
                 skip=SLOW),
    # The published sizes and run lengths: for a cluster.
    "paper": dict(width3d=32.0, width2d=32.0, width_sweep=16.0, height=400.0,
                  warmup3d=1000.0, duration3d=10000.0, warmup2d=1000.0, duration2d=10000.0,
                  warmup_sweep=1000.0, duration_sweep=10000.0, seeds=[1], seeds3d=[1],
                  sweep=[0.01, 0.05, 0.1, 0.2, 0.4, 0.6, 0.8, 0.9, 0.95, 0.99, 0.995],
                  checkpoint=500.0),
}

# Runs other than the sweep, by the figures that read them. A run named here is a scene of
# sim/scenes/paper/ with the same name.
RUNS = ["spheres3d_poly15", "spheres3d_poly01", "spheres3d_mono", "disks_poly15", "disks_mono",
        "spheres2d_poly15", "spheres2d_mono"]



def is_3d_chute(run):
    return run.startswith("spheres3d") or run.startswith("sweep")


def param(run, scale, key):
    """A setting of the scale, or the run's own value where the scale's `runs` gives one."""
    s = SCALES[scale]
    return s.get("runs", {}).get(run, {}).get(key, s[key])


def seeds(run, scale):
    if run.startswith("sweep"):
        return [1]
    return param(run, scale, "seeds3d" if is_3d_chute(run) else "seeds")


def sweep_runs(scale):
    """The Fig. 3 sweep: the 16a x 16a scenes of the paper shrunk to the scale."""
    return [f"sweep16_p{p:g}" for p in SCALES[scale]["sweep"]]


def present(scale, names):
    """The runs of `names` that a scale makes (its `skip` left out)."""
    return [r for r in names if r not in SCALES[scale].get("skip", [])]


def all_runs(scale):
    """(run, seed) pairs of a scale."""
    names = present(scale, RUNS + sweep_runs(scale))
    return [(r, s) for r in names for s in seeds(r, scale)]


# The runs each figure shows (its DAG: a figure depends on these runs only).
FIGURE_RUNS = {
    "fig1": lambda scale: ["spheres3d_poly15", "spheres3d_poly01"],
    "fig2": lambda scale: ["spheres3d_poly15"],
    "fig3": sweep_runs,
    "fig4": lambda scale: ["spheres3d_poly15", "disks_poly15", "spheres2d_poly15",
                           "spheres3d_mono", "disks_mono", "spheres2d_mono"],
    "fig5": lambda scale: ["spheres2d_poly15"],
}


def run_files(scale, fig, where="reduced"):
    """The (reduced) files of the runs a figure shows, every seed."""
    return [f"results/{scale}/{where}/{r}_s{s}.h5"
            for r in present(scale, FIGURE_RUNS[fig](scale)) for s in seeds(r, scale)]
