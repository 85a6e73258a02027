"""figures/checkpoint_profile.py on a checkpoint-shaped file of known grains: the packing
fraction per slab is the grains' volume over the slab's, v_y their mean, in 2D and 3D."""
import math

import h5py
import numpy as np
import pytest

from figures import checkpoint_profile


@pytest.mark.parametrize("dim", [2, 3])
def test_slab_packing_fraction_and_velocity(tmp_path, dim):
    box = [10.0, 20.0] + ([10.0] if dim == 3 else [])
    r = np.array(
        [
            [5.0, 2.0] + [5.0] * (dim - 2),
            [5.0, 7.0] + [5.0] * (dim - 2),
            [2.0, 12.0] + [5.0] * (dim - 2),
        ]
    )
    v = np.zeros_like(r)
    v[:, 1] = [-1.0, -3.0, 2.0]
    radius = np.array([1.0, 0.5, 1.0])
    path = tmp_path / "run.h5.ckpt"
    with h5py.File(path, "w") as f:
        size = ", ".join(f"{x}" for x in box)
        f.attrs["scene"] = f"dimension = {dim}\n[box]\nsize = [{size}]\n"
        e = f.create_group("engine")
        e["r"], e["v"], e["R"] = r, v, radius
        e.attrs["origin"] = 40.0
        c = e.create_group("counters")
        for k, n in (("entry_blocked", 5), ("reentries", 7), ("waiting_max", 0)):
            c.attrs[k] = n
    t, rows, counters = checkpoint_profile.profile(str(path), 10.0)
    assert t == 40.0 and counters == {"entry_blocked": 5, "reentries": 7, "waiting_max": 0}
    vol = (lambda a: 4 / 3 * math.pi * a**3) if dim == 3 else (lambda a: math.pi * a**2)
    slab = 10.0 * 10.0 * (10.0 if dim == 3 else 1.0)
    assert [y0 for y0, _, _ in rows] == [0.0, 10.0]
    assert rows[0][1] == pytest.approx((vol(1.0) + vol(0.5)) / slab)
    assert rows[1][1] == pytest.approx(vol(1.0) / slab)
    assert rows[0][2] == pytest.approx(-2.0) and rows[1][2] == pytest.approx(2.0)


def test_state_macros_of_a_column(tmp_path):
    """A 3D checkpoint whose grains fill the lower 100a of a 400a box at phi 0.6 reads as a
    column with its top at 100a, its plug at the grains' v_y and a stream of phi 0 above it."""
    dy = 25.0
    n = int(round(0.6 * 10.0 * 100.0 * 10.0 / (4 / 3 * math.pi)))  # phi 0.6 of unit spheres
    rng = np.random.default_rng(1)
    r = np.column_stack([rng.uniform(0, 10, n), np.linspace(0.5, 99.5, n), rng.uniform(0, 10, n)])
    v = np.zeros_like(r)
    v[:, 1] = -2.0
    path = tmp_path / "run.h5.ckpt"
    with h5py.File(path, "w") as f:
        f.attrs["scene"] = (
            "dimension = 3\n[box]\nsize = [10.0, 400.0, 10.0]\n"
            "[grains]\ncount = %d\nradius = 1.0\n" % n
        )
        e = f.create_group("engine")
        e["r"], e["v"], e["R"] = r, v, np.ones(n)
        e.attrs["origin"] = 1200.0
        c = e.create_group("counters")
        for k in ("sieve_blocked", "sieve_reentries", "sieve_waiting_max"):
            c.attrs[k] = 1234
    text = checkpoint_profile.tex(str(path), "test", dy)
    macros = dict(
        line.split("info@ckpt_test_")[1].split("\\endcsname") for line in text.splitlines()[1:]
    )
    assert macros == {
        "t": "{1{,}200}",
        "state": "{column}",
        "column_top": "{100}",
        "plug_vy": "{-2.0}",
        "stream_phi": "{0.00}",
        "blocked": "{1{,}234}",
    }
