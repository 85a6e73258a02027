"""The state of a run in progress, read from its checkpoint: per slab of height DY, the packing
fraction (centre counts weighted by grain volume, a coarse estimate beside the observers' exact
slab cuts), the mean v_y, and the sieve's counters so far. For watching a long run form or lose
its column between sessions.

    /usr/bin/python3 -m figures.checkpoint_profile OUT.h5.ckpt [DY]
"""
import math
import sys

import numpy as np

from figures import runs

# The sieve's counters shown, by their names in checkpoints of format 1 (the committed ones of
# paper/data/checkpoints/) and, from format 2 on, as /run names them.
COUNTERS = {"entry_blocked": "sieve_blocked", "reentries": "sieve_reentries",
            "waiting_max": "sieve_waiting_max"}


def profile(path, dy=25.0):
    """(time, rows of (y0, phi, v_y), sieve counters) of a checkpoint."""
    scene = runs.scene(path)
    e = runs.datasets(path, "engine", ("r", "v", "R"))
    r, v, radius = e["r"], e["v"], e["R"]
    t = float(runs.attributes(path, "engine")["origin"])
    c = runs.attributes(path, "engine/counters")
    counters = {k: int(c[new] if new in c else c[k]) for k, new in COUNTERS.items()}
    box, dim = scene.box, scene.D
    vol = (4.0 / 3.0 * math.pi * radius ** 3) if dim == 3 else math.pi * radius ** 2
    area = box[0] * (box[2] if dim == 3 else 1.0)
    edges = np.arange(0.0, box[1] + dy / 2, dy)
    w, _ = np.histogram(r[:, 1], edges, weights=vol)
    n, _ = np.histogram(r[:, 1], edges)
    vy, _ = np.histogram(r[:, 1], edges, weights=v[:, 1])
    rows = [(edges[i], w[i] / (area * dy), vy[i] / max(n[i], 1)) for i in range(len(n))]
    return t, rows, counters


def main(argv):
    if len(argv) not in (2, 3):
        sys.exit(__doc__)
    t, rows, counters = profile(argv[1], float(argv[2]) if len(argv) == 3 else 25.0)
    print(f"# {argv[1]}: t = {t:g}; " + ", ".join(f"{k} {v}" for k, v in counters.items()))
    print(f"{'y0':>6s} {'phi':>6s} {'v_y':>7s}")
    for y0, phi, vy in rows:
        print(f"{y0:6.0f} {phi:6.3f} {vy:7.2f}")


if __name__ == "__main__":
    main(sys.argv)
