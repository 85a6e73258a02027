"""The observed small 3D chute (sim/scenes/tests/chute_observed_3d.toml), run once per session.

The tests read the HDF5 file only: the physics of the chute (free fall above the column, the
weight carried by the faces, the packing of the column) and the output contract of the
observers (units, collision-time regions, the XDMF sidecar).
"""

import pathlib
import subprocess
import tomllib
import xml.etree.ElementTree as ET

import h5py
import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parent.parent
CHUTE = ROOT / "build" / "bin" / "chute"
SCENE = ROOT / "sim" / "scenes" / "tests" / "chute_observed_3d.toml"


@pytest.fixture(scope="session")
def run(tmp_path_factory):
    """Path of the HDF5 file of one run of the scene."""
    if not CHUTE.is_file():
        pytest.skip(
            f"{CHUTE} is missing: build it with "
            "`cmake -S . -B build -DCMAKE_BUILD_TYPE=Release && cmake --build build -j2`"
        )
    out = tmp_path_factory.mktemp("observed") / "chute_observed.h5"
    proc = subprocess.run(
        [str(CHUTE), "run", str(SCENE), "-o", str(out), "--quiet"],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert proc.returncode == 0, f"chute run failed ({proc.returncode}): {proc.stderr}"
    return out


@pytest.fixture(scope="session")
def h5(run):
    with h5py.File(run, "r") as f:
        yield f


@pytest.fixture(scope="session")
def scene(h5):
    text = h5.attrs["scene"]
    return tomllib.loads(text.decode() if isinstance(text, bytes) else text)


def free_fall_slabs(h5):
    """Slabs of the falling grains, chosen from the data.

    Bottom: 4 a above the slab of fastest descent (the grains hit the column just below it).
    Top: 5 a below the lowest of the sieve's re-entry layers (the lid minus r_max, then up to
    three more layers 2 r_max lower). Only slabs of small packing fraction (phi < 0.25) count:
    the falling grains are not dilute in this chute (phi 0.10 to 0.20; nowhere below 0.05).
    """
    p = h5["/observers/profiles"]
    y, phi, vy = p["y"][:], p["phi"][:], p["velocity"][:, 1]
    Ly = float(y[-1] + 0.5 * p.attrs["dy"])
    r_max = float(h5["/state/radius"][:].max())
    y_fast = y[np.nanargmin(vy)]
    y_reentry = Ly - r_max - 3 * 2.0 * r_max
    sel = (y >= y_fast + 4.0) & (y <= y_reentry - 5.0) & (phi < 0.25)
    return sel, y_fast, y_reentry


@pytest.mark.xfail(
    strict=True,
    reason=(
        "physics of the scene, not free fall: the lossy side walls (loss = 0.1 of v_y per hit) "
        "brake the falling grains. Measured (sieve p = 0.7) mean acceleration_y = -0.863 g (fit "
        "of u_y^2/2: -0.873 g) over y = 45..105 a (31 slabs, phi 0.10..0.20); the same run with "
        "reflecting side "
        "walls gives -1.038 g"
    ),
)
def test_free_fall_acceleration_near_minus_g(h5, scene):
    p = h5["/observers/profiles"]
    y, acc, vy = p["y"][:], p["acceleration_y"][:], p["velocity"][:, 1]
    sel, y_fast, y_reentry = free_fall_slabs(h5)
    assert sel.sum() >= 5, f"too few free-fall slabs: fastest descent at y = {y_fast}"
    a_mean = float(np.mean(acc[sel]))
    # the same from a straight-line fit of u_y^2 / 2 against y (its slope is u_y du_y/dy)
    a_fit = float(np.polyfit(y[sel], 0.5 * vy[sel] ** 2, 1)[0])
    g = scene["gravity"]["g"]
    assert abs(a_mean / g + 1.0) <= 0.05, (
        f"free-fall acceleration {a_mean:.4f} g (fit of u^2/2: {a_fit:.4f} g) over "
        f"y = {y[sel].min():.0f}..{y[sel].max():.0f} a ({sel.sum()} slabs, phi "
        f"{p['phi'][:][sel].min():.3f}..{p['phi'][:][sel].max():.3f}), expected -1 +- 0.05"
    )


def face_momenta_y(h5):
    return {name: float(grp["momentum"][1]) for name, grp in h5["/faces"].items()}


def test_faces_carry_the_weight(h5, scene):
    """Faces take g (M T - int M_waiting dt) - feed: the weight of the grains in the box and the
    momentum the sieve's drop fed in (negative, downward)."""
    g = scene["gravity"]["g"]
    run = h5["/run"].attrs
    T = float(run["duration"])
    in_box = float(h5["/state/mass"][:].sum()) * T - float(run["sieve_waiting_mass_time"])
    load = g * in_box - float(run["sieve_feed_momentum"])
    ratio = sum(face_momenta_y(h5).values()) / load
    assert (
        abs(ratio + 1.0) <= 0.03
    ), f"faces took {ratio:.4f} of the weight in the box plus the feed (expected -1 within 3%)"


def test_side_walls_carry_most_of_the_weight(h5):
    m = face_momenta_y(h5)
    side = m["x_low"] + m["x_high"]
    fraction = side / sum(m.values())
    print(f"side walls carry {fraction:.3f} of the weight on the faces")
    assert 0.3 <= fraction <= 1.0, f"side-wall fraction {fraction:.3f}"


def test_dense_column_packing_fraction(h5):
    """Mean phi over the column's core: slabs within 4 a of the densest slab of the lower half."""
    p = h5["/observers/profiles"]
    y, phi = p["y"][:], p["phi"][:]
    lower = y < 0.5 * (y[-1] + 0.5 * p.attrs["dy"])
    y_max = y[lower][np.argmax(phi[lower])]
    core = np.abs(y - y_max) <= 4.0 + 1e-9
    phi_core = float(phi[core].mean())
    assert 0.5 <= phi_core <= 0.7, (
        f"phi in the column core (y = {y[core].min():.0f}..{y[core].max():.0f} a) "
        f"= {phi_core:.4f}, expected in [0.5, 0.7]"
    )


def test_every_observer_dataset_has_units(h5):
    missing, seen = [], []

    def visit(name, obj):
        if isinstance(obj, h5py.Dataset):
            seen.append(name)
            u = obj.attrs.get("units")
            if u is None or len(u) == 0:
                missing.append(name)

    h5["/observers"].visititems(visit)
    for group in ("profiles", "width", "collision_times", "snapshots"):
        assert any(n.startswith(group + "/") for n in seen), f"no datasets under /observers/{group}"
    assert not missing, f"datasets without units: {missing}"


def test_collision_time_regions(h5):
    ct = h5["/observers/collision_times"]
    col = ct["column"]
    total = sum(
        int(col[k][:].sum()) for k in ("tau_log_counts", "tau_log_underflow", "tau_log_overflow")
    )
    assert total > 0, "no collision intervals counted in the column region"
    # the logarithmic and the linear tau histograms count the same intervals
    lin = int(col["tau_lin_counts"][:].sum()) + int(col["tau_lin_overflow"][:].sum())
    assert lin == total, f"tau_log counts {total} intervals, tau_lin {lin}"
    empty = ct["empty"]
    nonzero = {k: int(v[:].sum()) for k, v in empty.items() if int(v[:].sum()) != 0}
    assert not nonzero, f"the empty region counted events: {nonzero}"


def test_xdmf_sidecar_names_the_file(run, h5):
    xmf = pathlib.Path(str(run) + ".xmf")
    assert xmf.is_file(), f"no XDMF sidecar {xmf}"
    text = xmf.read_text()
    assert f"{run.name}:/observers/snapshots/" in text, f"{xmf.name} does not name {run.name}"
    grids = [g for g in ET.fromstring(text).iter("Grid") if g.get("GridType") == "Uniform"]
    times = h5["/observers/snapshots/times"][:]
    assert len(grids) == len(times) == 2
    for item in ET.fromstring(text).iter("DataItem"):
        file, path = item.text.strip().split(":", 1)
        assert file == run.name
        assert path in h5, f"XDMF points at {path}, absent from the file"
        dims = tuple(int(d) for d in item.get("Dimensions").split())
        assert h5[path].shape == dims, f"{path}: shape {h5[path].shape}, XDMF says {dims}"
