"""The helper of the side-by-side benchmark (sim/bench/side_by_side.py), without the peer code:
  - both parsers read saved printouts (chute_bench cube; the peer's driver) and refuse others;
  - the table pairs run k of both codes and gives median [min-max] of rates and ratios;
  - the start-state scene has the asked packing fraction and chute_bench cube's growth;
  - the .sph conversion halves lengths (the peer's unit is the diameter) and keeps the order.
"""
import importlib.util
import math
import os
import tomllib

import h5py
import numpy as np
import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# sim/bench/side_by_side.py is a script of the benchmark, not a package: loaded from its path.
_spec = importlib.util.spec_from_file_location(
    "side_by_side", os.path.join(ROOT, "sim", "bench", "side_by_side.py")
)
sbs = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(sbs)

OURS = """# (a) elastic monodisperse spheres, periodic cube, N = 4000, single thread, neighbour \
cube half-width 0.40 a
   phi    prepare_s   collisions/s   events/s   stale/ev
  0.50          0.6      4.688e+05  5.236e+05      0.334
"""
# The peer's own start-up lines, then the driver's line.
PEER = """Seed: 1
Placing particles
Packing fraction: 0.500000
Starting configuration read from init_0.5.sph
number of event lists: 4000
Event tree initialized.
Cells: 10, 10, 10
Done adding collisions
Simtime: 0.000000, Collisions: 0, Press: 0.000000, T: 1.000000, Listsizes: (0.000000, 0), \
Neigh: 4 - 16
peer: collisions 889750 events 1314816 wall 1.001784 simtime 10.876797
"""


def test_parsers_read_saved_printouts():
    assert sbs.ours_rate(OURS) == 4.688e5
    assert sbs.peer_rate(PEER) == pytest.approx(889750 / 1.001784)


def test_parsers_refuse_a_printout_without_its_row():
    with pytest.raises(ValueError):
        sbs.ours_rate(OURS.splitlines()[0])
    with pytest.raises(ValueError):
        sbs.peer_rate(PEER.replace("peer:", "done:"))


def test_table_pairs_runs_and_takes_medians(tmp_path):
    ours = {1: 2.0e5, 2: 3.0e5, 3: 2.5e5}
    peer = {1: 4.0e5, 2: 5.0e5, 3: 6.0e5}  # paired ratios 0.5, 0.6, 0.4167
    for k in ours:
        (tmp_path / f"ours_0.5_{k}.txt").write_text(OURS.replace("4.688e+05", f"{ours[k]:.4g}"))
        (tmp_path / f"peer_0.5_{k}.txt").write_text(
            PEER.replace("collisions 889750", f"collisions {int(peer[k])}").replace(
                "wall 1.001784", "wall 1.0"
            )
        )
    (tmp_path / "ours_0.3_1.txt").write_text(OURS)  # no peer run: no row
    rows = sbs.table(str(tmp_path)).splitlines()
    assert len(rows) == 2
    assert rows[1].split() == [
        "0.50",
        "2.5e+05",
        "[2e+05-3e+05]",
        "5e+05",
        "[4e+05-6e+05]",
        "0.5",
        "[0.417-0.6]",
        "3",
    ]


def test_scene_has_the_packing_fraction_and_the_benchmark_growth():
    s = tomllib.loads(sbs.scene(0.58, 32000))
    L = s["box"]["size"]
    assert L[0] == L[1] == L[2]
    assert 32000 * 4 / 3 * math.pi / L[0] ** 3 == pytest.approx(0.58, rel=1e-14)
    assert s["grains"] == {"count": 32000, "radius": 1.0, "placement": "grow", "growth_rate": 0.02}
    assert all(s["walls"][a]["type"] == "periodic" for a in "xyz")
    assert s["run"]["warmup"] == s["run"]["duration"] == 0.0


def test_sph_halves_lengths_in_grain_order(tmp_path):
    r = np.array([[1.0, 2.0, 3.0], [5.5, 0.25, 9.75]])
    h5 = tmp_path / "state.h5"
    with h5py.File(h5, "w") as f:
        f.attrs["scene"] = "dimension = 3\n[box]\nsize = [10.0, 10.0, 12.0]\n"
        f["/state/position"] = r
        f["/state/radius"] = np.ones(2)
    out = tmp_path / "init.sph"
    sbs.write_sph(str(h5), str(out))
    lines = out.read_text().splitlines()
    assert lines[0] == "2"
    assert [float(x) for x in lines[1].split()] == [5.0, 5.0, 6.0]
    for line, row in zip(lines[2:], r):
        w = line.split()
        assert w[0] == "a" and float(w[4]) == 0.5
        assert [float(x) for x in w[1:4]] == list(row / 2)
