"""Profiles in time blocks as readers see them: a small 2D chute with `[observe.profiles] block`,
run once per module by build/bin/chute (or $CHUTE_BINARY; skipped without it), read by
figures/runs.py, reduced by figures/reduce.py and drawn by figures/spacetime.py.
"""

import os
import pathlib
import subprocess

import h5py
import numpy as np
import pytest

from figures import reduce
from figures import runs
from figures import spacetime

ROOT = pathlib.Path(__file__).resolve().parent.parent
CHUTE = pathlib.Path(os.environ.get("CHUTE_BINARY", ROOT / "build" / "bin" / "chute"))
SCENE = ROOT / "sim" / "scenes" / "tests" / "chute_small_2d.toml"

# 8 time units sampled every 0.25 in blocks of 1.5: five blocks of 6 samples and a last of 2.
SETS = ["run.warmup=2", "run.duration=8", "observe.profiles.every=0.25"]
BLOCK = "observe.profiles.block=1.5"


def chute(tmp_path, sets, name):
    if not CHUTE.is_file():
        pytest.skip(
            f"{CHUTE} is missing: build it with "
            "`cmake -S . -B build -DCMAKE_BUILD_TYPE=Release && cmake --build build -j2`"
        )
    out = tmp_path / name
    args = [str(CHUTE), "run", str(SCENE), "-o", str(out), "--quiet"]
    for s in sets:
        args += ["--set", s]
    proc = subprocess.run(args, capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, f"chute run failed ({proc.returncode}): {proc.stderr}"
    return out


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    return chute(tmp_path_factory.mktemp("spacetime"), SETS + [BLOCK], "blocks.h5")


def test_blocks_read_and_average_to_the_whole_window(run):
    b = runs.profile_blocks(run)
    assert b["block"] == 1.5 and b["t0"] == 2.0
    assert list(b["n_samples"]) == [6, 6, 6, 6, 6, 2]
    assert np.allclose(b["t"], 2.0 + 1.5 * np.arange(6))
    assert b["phi"].shape == b["vy"].shape == b["mass"].shape == (6, len(b["y"]))
    with h5py.File(run, "r") as f:
        phi = f["observers/profiles/phi"][()]
    n = b["n_samples"][:, None]
    np.testing.assert_allclose((n * b["phi"]).sum(axis=0) / n.sum(), phi, rtol=1e-12, atol=0)
    assert np.isnan(b["vy"][b["mass"] == 0]).all()
    assert np.isfinite(b["vy"][b["mass"] > 0]).all()


def test_reduce_keeps_the_blocks_and_their_scales(run, tmp_path):
    out = tmp_path / "reduced.h5"
    reduce.reduce(str(run), str(out))
    with h5py.File(run, "r") as a, h5py.File(out, "r") as b:
        for name in ("t", "phi", "vy", "mass", "samples", "n_samples"):
            d = f"observers/profiles/blocks/{name}"
            np.testing.assert_array_equal(a[d][()], b[d][()])
        phi = b["observers/profiles/blocks/phi"]
        assert [[s.name for s in dim.values()] for dim in phi.dims] == [
            ["/observers/profiles/blocks/t"],
            ["/observers/profiles/y"],
        ]
        assert b["observers/profiles"].attrs["block"] == 1.5
    assert runs.profile_blocks(out)["phi"].shape == runs.profile_blocks(run)["phi"].shape


def test_spacetime_draws_both_pictures(run, tmp_path):
    prefix = tmp_path / "fig" / "spacetime"
    spacetime.main([str(run), "--out", str(prefix)])
    for ext in ("pdf", "png"):
        assert (prefix.parent / f"spacetime.{ext}").stat().st_size > 1000


def test_without_block_there_are_no_blocks(tmp_path):
    plain = chute(tmp_path, SETS, "plain.h5")
    assert runs.profile_blocks(plain) is None
    with h5py.File(plain, "r") as f:
        assert "blocks" not in f["observers/profiles"]
        assert "block" not in f["observers/profiles"].attrs
    with pytest.raises(SystemExit, match="no /observers/profiles/blocks"):
        spacetime.main([str(plain), "--out", str(tmp_path / "none")])
