"""Helper of sim/bench/side_by_side.sh (the side-by-side cube benchmark against the peer code).

  scene PHI N          print the chute scene of the start state: N spheres of radius a = 1 in a
                       periodic cube of edge L = cbrt(N (4/3) pi / PHI), grown as chute_bench
                       cube grows its own (Lubachevsky-Stillinger from random addition, rate 0.02,
                       seed 1)
  sph STATE.h5 OUT     write the grains of a `chute run` output (/state) in the peer's .sph format,
                       in its unit of length, the diameter 2a: x_peer = x / 2, radius 0.5
  table DIR            read DIR/ours_<phi>_<k>.txt and DIR/peer_<phi>_<k>.txt and print, per phi,
                       the median [min-max] over k of both rates and of the paired ratio
                       ours_k / peer_k (runs k of both codes ran back to back)
"""
import glob
import math
import os
import re
import statistics
import sys

# chute_bench cube prints, per phi: phi, prepare_s, collisions/s, events/s, stale/ev.
OURS_ROW = re.compile(r"^\s*(\d+\.\d+)\s+[\d.]+\s+([\d.eE+-]+)\s+([\d.eE+-]+)\s+[\d.]+\s*$")
# The peer's driver (written by side_by_side.sh) prints one line "peer: key value ...".
PEER_ROW = re.compile(r"^peer:((?:\s+\w+\s+\S+)+)\s*$")


def scene(phi, n):
    """TOML text of the start state's scene; L as grown_cube computes it (same operations)."""
    L = math.cbrt(n * (4.0 / 3.0 * math.pi * 1.0 * 1.0 * 1.0) / phi)
    walls = "".join(f'[walls.{a}]\ntype = "periodic"\n\n' for a in "xyz")
    return (
        f"# side_by_side.sh: start state of the cube at phi = {phi}, N = {n}\n"
        f"dimension = 3\n\n[box]\nsize = [{L!r}, {L!r}, {L!r}]\n\n"
        f'[grains]\ncount = {n}\nradius = 1.0\nplacement = "grow"\ngrowth_rate = 0.02\n\n'
        f"{walls}[run]\nwarmup = 0.0\nduration = 0.0\nseed = 1\n"
    )


def write_sph(h5_path, out_path):
    """The peer's snapshot format: N, then Lx Ly Lz, then 'a x y z radius' per grain."""
    import h5py
    import tomllib

    with h5py.File(h5_path, "r") as f:
        r = f["/state/position"][:]
        rad = f["/state/radius"][:]
        box = tomllib.loads(f.attrs["scene"])["box"]["size"]
    if not (rad == rad[0]).all():
        raise SystemExit("side_by_side.py: the start state is not monodisperse")
    s = 0.5 / rad[0]  # lengths in units of the diameter
    with open(out_path, "w") as out:
        out.write(f"{len(r)}\n{box[0] * s!r} {box[1] * s!r} {box[2] * s!r}\n")
        for x, y, z in r * s:
            out.write(f"a {x!r} {y!r} {z!r} 0.5\n")


def ours_rate(text):
    """Collisions per wall-second of one `chute_bench cube PHI ...` printout (its one row)."""
    rows = [OURS_ROW.match(line) for line in text.splitlines()]
    rows = [m for m in rows if m]
    if len(rows) != 1:
        raise ValueError(f"expected one chute_bench cube row, found {len(rows)}")
    return float(rows[0].group(2))


def peer_rate(text):
    """Collisions per wall-second of one peer run: the driver's 'peer:' line."""
    rows = [PEER_ROW.match(line) for line in text.splitlines()]
    rows = [m for m in rows if m]
    if len(rows) != 1:
        raise ValueError(f"expected one 'peer:' line, found {len(rows)}")
    words = rows[0].group(1).split()
    fields = dict(zip(words[::2], words[1::2]))
    return int(fields["collisions"]) / float(fields["wall"])


def spread(xs):
    return f"{statistics.median(xs):.3g} [{min(xs):.3g}-{max(xs):.3g}]"


def table(folder):
    """Rows per phi: median [min-max] of ours, of the peer's and of the paired ratios."""
    runs = {}
    for path in glob.glob(os.path.join(folder, "*_*_*.txt")):
        who, phi, k = os.path.basename(path)[:-4].split("_")
        with open(path) as f:
            text = f.read()
        rate = ours_rate(text) if who == "ours" else peer_rate(text)
        runs.setdefault(float(phi), {}).setdefault(int(k), {})[who] = rate
    lines = [
        f"{'phi':>5}  {'ours (coll/s)':>24}  {'peer (coll/s)':>24}  "
        f"{'ratio ours/peer':>20}  repeats"
    ]
    for phi in sorted(runs):
        pairs = [v for _, v in sorted(runs[phi].items()) if "ours" in v and "peer" in v]
        if not pairs:
            continue
        ours = [v["ours"] for v in pairs]
        peer = [v["peer"] for v in pairs]
        ratio = [v["ours"] / v["peer"] for v in pairs]
        lines.append(
            f"{phi:5.2f}  {spread(ours):>24}  {spread(peer):>24}  "
            f"{spread(ratio):>20}  {len(pairs)}"
        )
    return "\n".join(lines)


def main(argv):
    if len(argv) == 3 and argv[0] == "scene":
        sys.stdout.write(scene(float(argv[1]), int(argv[2])))
    elif len(argv) == 3 and argv[0] == "sph":
        write_sph(argv[1], argv[2])
    elif len(argv) == 2 and argv[0] == "table":
        print(table(argv[1]))
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main(sys.argv[1:])
