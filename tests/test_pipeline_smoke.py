"""The smoke-scale workflow checks the code, not the physics: after
`snakemake --cores 2 --config scale=smoke paper` (a stage of envs/test.sh) every run finished
without overlaps, every stage wrote its output, and every measured number is finite and physical.
Skipped when results/smoke/ has not been made.
"""
import glob
import json
import math
import os

import h5py
import numpy as np
import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SMOKE = os.path.join(ROOT, "results", "smoke")
FIGS = ["fig1", "fig2", "fig3", "fig4", "fig5"]

pytestmark = pytest.mark.skipif(
    not os.path.isdir(os.path.join(SMOKE, "numbers")),
    reason="results/smoke/ not made: run the smoke workflow first",
)


def reduced():
    files = sorted(glob.glob(os.path.join(SMOKE, "reduced", "*.h5")))
    assert files, "no reduced runs"
    return files


def test_every_figure_and_the_paper_were_written():
    for fig in FIGS:
        for ext in ("pdf", "png"):
            path = os.path.join(SMOKE, "figures", f"{fig}.{ext}")
            assert os.path.getsize(path) > 1000, path
    for rule in ("committed", os.path.join("committed", "capped")):  # both re-entry rules
        for fig in FIGS:
            path = os.path.join(ROOT, "results", rule, "figures", f"{fig}.pdf")
            assert os.path.getsize(path) > 1000, path
    with open(os.path.join(ROOT, "paper", "main.pdf"), "rb") as f:
        assert f.read(5) == b"%PDF-"


def test_runs_ended_without_overlap_and_with_the_asked_time():
    for path in reduced():
        with h5py.File(path, "r") as f:
            a = f["run"].attrs
            assert a["max_overlap"] < 1e-9, (path, a["max_overlap"])
            assert a["sim_time"] == pytest.approx(a["warmup"] + a["duration"]), path
            assert a["events"] > 0, path
            # collide-now rule: only pair collisions can find a round-off overlap
            assert 0 <= a["overlapping_collisions"] <= a["collisions"], path


def test_profiles_are_physical():
    for path in reduced():
        with h5py.File(path, "r") as f:
            p = f["observers/profiles"]
            phi, fl = p["phi"][()], p["fluctuation"][()]
            densest = 0.9069 if int(f.attrs["dimension"]) == 2 else 0.7405  # hexagonal, fcc
            assert np.all((phi >= 0) & (phi <= densest)), (path, phi.max())
            assert np.all(np.isfinite(p["velocity"][()][p["samples"][()] > 0])), path
            assert np.all(fl[np.isfinite(fl)] >= 0), path


def test_measured_numbers_are_finite_and_physical():
    seen = {}
    for fig in FIGS:
        with open(os.path.join(SMOKE, "numbers", f"{fig}.json")) as f:
            seen.update(json.load(f)["checks"])
    for key, c in seen.items():
        if c["value"] is not None:
            assert math.isfinite(c["value"]), key
        if key.startswith("phi_") and c["value"] is not None:
            assert 0 < c["value"] <= 0.7405, (key, c["value"])
        if key == "wall_weight" and c["value"] is not None:
            assert 0 <= c["value"] <= 1, c["value"]
        if key.startswith("alpha_") and c["value"] is not None:
            assert c["value"] > 0 and c["err"] is not None and c["err"] >= 0, (key, c)
    assert "alpha_glass_spheres3d" in seen and "wall_weight" in seen
