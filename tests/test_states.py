"""The state rules of figures/states.py on profiles whose answer is known by construction, and on
a small 2D chute run with time blocks (build/bin/chute or $CHUTE_BINARY; skipped without it)."""

import math
import os
import pathlib
import subprocess

import numpy as np
import pytest

from figures import states
from figures.analysis.scene import Scene

ROOT = pathlib.Path(__file__).resolve().parent.parent
CHUTE = pathlib.Path(os.environ.get("CHUTE_BINARY", ROOT / "build" / "bin" / "chute"))

H, DY = 400.0, 2.0
Y = np.arange(DY / 2, H, DY)
RCP = states.RCP["spheres3d"]


def profile(top, glass=0.6, stream=0.2, floor=0.25):
    """A column of phi `glass` from the floor to `top` under a stream; the first slab thin."""
    phi = np.where(Y < top, glass, stream)
    phi[0] = floor
    vy = np.where(Y < top, -2.0, -8.0)
    return phi, vy


def test_a_column_and_its_readings():
    phi, vy = profile(200.0)
    s = states.profile_state(Y, phi, vy, H, DY, RCP)
    assert s["state"] == "column"
    assert s["column_top"] == pytest.approx(200.0)
    assert s["plug_vy"] == pytest.approx(-2.0)
    assert s["stream_phi"] == pytest.approx(0.2)
    assert s["stream_vy"] == pytest.approx(-8.0)


def test_a_low_dense_layer_is_a_stream():
    """A dense layer below COLUMN_MIN is not a column; the stream is then read from the floor."""
    phi, vy = profile(states.COLUMN_MIN - 10.0)
    s = states.profile_state(Y, phi, vy, H, DY, RCP)
    assert s["state"] == "stream" and s["column_top"] == 0.0
    assert math.isnan(s["plug_vy"])
    assert s["stream_phi"] < 0.3


def test_threshold_is_relative_to_close_packing():
    """phi 0.5 is a column of spheres in 3D (0.7 x 0.64 = 0.448) but a stream of disks."""
    phi, vy = profile(300.0, glass=0.5)
    assert states.profile_state(Y, phi, vy, H, DY, RCP)["state"] == "column"
    assert states.profile_state(Y, phi, vy, H, DY, states.RCP["disks"])["state"] == "stream"


def test_an_empty_slab_ends_the_column():
    phi, vy = profile(300.0)
    phi[(Y > 120.0) & (Y < 124.0)] = np.nan
    assert states.profile_state(Y, phi, vy, H, DY, RCP)["column_top"] == pytest.approx(120.0)


def test_steadiness_rule():
    a = dict(state="column", column_top=200.0, plug_vy=-2.0)
    assert states.steady(a, dict(a, column_top=200.0 + states.STEADY_TOP - 1.0))
    assert not states.steady(a, dict(a, column_top=200.0 + states.STEADY_TOP + 1.0))
    assert not states.steady(a, dict(a, plug_vy=-2.0 * (1.0 + 2 * states.STEADY_VY)))
    assert not states.steady(a, dict(a, state="stream"))


def test_halves_weigh_blocks():
    """phi weighted by samples, v_y by mass: known means of a two-by-two and a one-block half."""
    blocks = dict(
        phi=np.array([[0.2, 0.4], [0.6, 0.0], [0.3, 0.3]]),
        vy=np.array([[-1.0, -2.0], [-3.0, np.nan], [-1.0, -1.0]]),
        mass=np.array([[1.0, 1.0], [3.0, 0.0], [2.0, 2.0]]),
        n_samples=np.array([1, 3, 2]),
    )
    (p1, v1), (p2, v2) = states.halves(blocks)  # blocks [0] and [1, 2]
    np.testing.assert_allclose(p1, [0.2, 0.4])
    np.testing.assert_allclose(v1, [-1.0, -2.0])
    np.testing.assert_allclose(p2, [(0.6 * 3 + 0.3 * 2) / 5, (0.0 * 3 + 0.3 * 2) / 5])
    np.testing.assert_allclose(v2, [(-3.0 * 3 - 1.0 * 2) / 5, -1.0])


def test_geometry_from_the_scene():
    def scene(D, box):
        return Scene.from_table(
            {"dimension": D, "box": {"size": box}, "grains": {"count": 10, "radius": 1.0}}
        )

    assert states.geometry(scene(2, [32, 400])) == "disks"
    assert states.geometry(scene(3, [32, 400, 2.002])) == "spheres2d"
    assert states.geometry(scene(3, [16, 400, 16])) == "spheres3d"


def test_a_small_chute_with_blocks(tmp_path):
    """A run read whole: its sieve readings and a steadiness verdict from its time blocks."""
    if not CHUTE.is_file():
        pytest.skip(f"no binary at {CHUTE}")
    out = tmp_path / "run.h5"
    sets = [
        "run.warmup=2",
        "run.duration=8",
        "observe.profiles.every=0.25",
        "observe.profiles.block=2",
    ]
    cmd = [
        str(CHUTE),
        "run",
        str(ROOT / "sim" / "scenes" / "tests" / "chute_small_2d.toml"),
        "-o",
        str(out),
        "--quiet",
    ] + [a for s in sets for a in ("--set", s)]
    subprocess.run(cmd, check=True, capture_output=True)
    r = states.read(str(out))
    assert r["geometry"] == "disks" and r["state"] in ("column", "stream")
    assert r["steady"] in (True, False) and len(r["halves"]) == 2
    assert 0.0 <= r["reflected"] <= 1.0 and 0.0 <= r["blocked"] <= r["reflected"]
    assert r["line_max"] >= 0
