"""The accuracy study's models and planner (figures/analysis/cost.py, figures/plan.py), on the
committed record paper/data/accuracy.json (timings and errors recorded when the grid ran, never
the clock of this test):
  - the error-model fit recovers known coefficients from synthetic errors;
  - the committed record holds every run of the design in rules/accuracy.py;
  - fitted without the held-out runs, the models predict those runs' wall-clock time within
    WALL_FACTOR and their rms error within ERROR_FACTOR of what was measured (two misses of the
    error model are strict xfails carrying the measured values);
  - the planner's command line plans, and refuses bad input with exit status 2.
"""
import json
import math
import os
import pathlib
import subprocess
import sys
import tomllib

import numpy as np
import pytest

from rules import accuracy as design
from figures.analysis import cost

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


STUDY = os.path.join(ROOT, "paper", "data", "accuracy.json")
SCENE = os.path.join(ROOT, "sim", "scenes", "paper", "disks_poly15.toml")
# Stated before the held-out runs were compared: wall-clock within a factor 1.3 (two runs share the
# two cores, so a run's time varies by ~10%); rms error within a factor 2 (an rms over four seeds
# is itself uncertain by about 1/sqrt(2 * 4) = 35%).
WALL_FACTOR = 1.3
ERROR_FACTOR = 2.0


@pytest.fixture(scope="module")
def study():
    with open(STUDY) as f:
        return json.load(f)


def test_error_fit_recovers_synthetic_coefficients():
    rng = np.random.default_rng(3)
    A, B = 0.4, 0.01
    T = np.array([1.5, 5, 15, 50, 150])
    rms = np.sqrt(A / T + B**2) * np.exp(rng.normal(0, 0.05, len(T)))
    errs = {t: (r, 0.0, 0.0, 4) for t, r in zip(T, rms)}
    a, b = cost.fit_error(errs)
    assert a == pytest.approx(A, rel=0.15)
    assert b == pytest.approx(B, rel=0.5)
    # a floor below the reference's own error is raised to it
    assert cost.fit_error({t: (math.sqrt(A / t), 0, 0, 4) for t in T}, ref_err=0.02)[1] == 0.02


def test_record_holds_the_design(study):
    have = {(r["name"], r["seed"]) for r in study["runs"]}
    want = {(n, s) for n, p in design.POINTS.items() for s in design.seeds_of(p["warm"])}
    assert have == want
    assert len(study["sweep"]) == len(design.LENGTHS_SWEEP) * len(design.SEEDS)
    # the reference is at least ten times longer than the longest grid run
    assert min(study["reference"]["duration"]) >= 10 * max(design.LENGTHS_DISKS)
    for r in study["runs"]:
        assert r["duration"] == r["T"] and r["wall_seconds"] > 0 and r["events"] > r["collisions"]


@pytest.mark.parametrize("point", cost.HELD_OUT)
def test_held_out_wall_time_is_predicted(study, point):
    cm = cost.CostModel(study, cost.fitted_runs(study))
    rs = [r for r in study["runs"] if r["name"] == point]
    measured = np.mean([r["wall_seconds"] for r in rs])
    r = rs[0]
    predicted = cm.wall(r["grains"], r["sim_time"], r["width"], r["height"])
    assert 1 / WALL_FACTOR <= predicted / measured <= WALL_FACTOR, (predicted, measured)


# Measured when the T = 150 runs were compared with the error model fitted on T <= 50 (record of
# 2026-12-17, the sieve's waiting line; the earlier record missed alpha and the wall share).
ERROR_MISSES = {
    "alpha": "predicted rms 0.56 against 0.20 measured (factor 2.8): the floor B = 0.53 comes from "
    "T = 15 and 50 having alike rms errors (0.76, 0.67), while at T = 150 the four seeds "
    "lie close to the reference",
    "phi": "predicted rms 3.2e-4 against 9.9e-4 measured (factor 0.32): the glass is still ageing; "
    "the rms error falls from 3.5e-3 at T = 15 to 4.7e-4 at T = 50 and rises again to "
    "9.9e-4 at T = 150, so it does not follow A/T + B^2 at these lengths",
}


@pytest.mark.parametrize(
    "key",
    [
        pytest.param(k, marks=pytest.mark.xfail(strict=True, reason=ERROR_MISSES[k]))
        if k in ERROR_MISSES
        else k
        for k in ("alpha", "phi", "wall")
    ],
)
def test_held_out_length_error_is_predicted(study, key):
    em = cost.ErrorModel(study, cost.fitted_runs(study))
    T = max(design.LENGTHS_DISKS)
    measured = cost.errors(study, key, study["runs"])[T][0]
    predicted = em.rms(key, T)
    assert 1 / ERROR_FACTOR <= predicted / measured <= ERROR_FACTOR, (predicted, measured)


def plan(*args):
    return subprocess.run(
        [sys.executable, "-m", "figures.plan", *args], cwd=ROOT, capture_output=True, text=True
    )


def test_planner_plans_the_paper_scene():
    r = plan(SCENE, "--target", "alpha=0.05", "--target", "wall=1e-3", "--json")
    assert r.returncode == 0, r.stderr
    p = json.loads(r.stdout)
    written = tomllib.loads(pathlib.Path(SCENE).read_text())
    assert p["scene"]["grains"] == written["grains"]["count"] and p["scene"]["D"] == 2
    for key in ("alpha", "wall"):
        assert set(p["targets"][key]["shortcuts"]) == set(design.SHORTCUTS)
    # a target above the fitted floor has a length and a cost; a tighter one needs a longer run
    wall = p["targets"]["wall"]
    assert 0 < wall["length"] < math.inf and wall["wall_seconds"] > 0
    tight = json.loads(plan(SCENE, "--target", "wall=5e-4", "--json").stdout)
    assert tight["targets"]["wall"]["length"] > wall["length"]
    # a target below the floor has none (alpha's floor is 0.15 at this size in the record)
    assert p["targets"]["alpha"]["length"] == math.inf
    text = plan(SCENE, "--target", "wall=1e-3", "--target", "alpha=0.05")
    assert text.returncode == 0 and "needs T =" in text.stdout and "floor" in text.stdout


@pytest.mark.parametrize(
    "args, message",
    [
        (["--target", "alpha"], "give RESULT=ERROR"),
        (["--target", "beta=0.1"], "give RESULT=ERROR"),
        (["--target", "alpha=-1"], "must be > 0"),
        (["--target", "alpha=x"], "is not a number"),
    ],
)
def test_planner_refuses_bad_targets(args, message):
    r = plan(SCENE, *args)
    assert r.returncode == 2 and message in r.stderr


def test_planner_refuses_a_missing_scene(tmp_path):
    r = plan(str(tmp_path / "none.toml"), "--target", "alpha=0.05")
    assert r.returncode == 2 and "none.toml" in r.stderr


def test_events_per_grain_of_other_chutes_come_from_the_committed_runs(study):
    cm = cost.CostModel(study, study["runs"])
    sc = dict(
        D=3,
        grains=10800,
        width=16.0,
        height=400.0,
        depth=16.0,
        p=0.1,
        polydispersity=0.15,
        duration=0.0,
        warmup=0.0,
    )
    long = [r["nu"] for r in study["long_nu"] if r["name"].startswith("spheres3d_poly15")]
    nu, notes = cm.nu_scene(study, sc)
    assert nu == pytest.approx(np.mean(long)) and not notes
    # between the measured widths 8a and 16a, and above them with a note
    narrow = cm.nu_scene(study, dict(sc, width=8.0))
    wider = cm.nu_scene(study, dict(sc, width=12.0))
    assert narrow[0] < wider[0] < nu
    assert any("extrapolated" in n for n in cm.nu_scene(study, dict(sc, width=32.0))[1])
    # an unmeasured polydispersity takes the nearest measured one of the geometry, with a note
    nu3, notes3 = cm.nu_scene(study, dict(sc, polydispersity=0.3))
    assert nu3 == pytest.approx(nu) and any("nearest, 0.15" in n for n in notes3)
    # a geometry with no committed run at all is refused
    with pytest.raises(ValueError):
        cm.nu_scene(dict(study, long_nu=[r for r in study["long_nu"] if r["D"] == 2]), sc)


def test_planner_gives_no_length_where_the_error_model_fails(study):
    # the packing fraction's errors do not follow A/T + B^2 (tests above): measured values instead
    p = json.loads(plan(SCENE, "--target", "phi=1e-3", "--json").stdout)
    t = p["targets"]["phi"]
    assert t["fit_worst"] > 3 and t["length"] == math.inf and t["error_at_own_duration"] is None
    assert any(n.startswith("phi: the error model") for n in p["notes"])


def test_planner_reads_the_resolved_scene(tmp_path):
    # the simulator's defaults (chute check), not the planner's: no polydispersity key is 0
    from figures import plan as planner

    if not os.path.exists(planner.CHUTE):
        pytest.skip("build/bin/chute not built")
    assert planner.scene_summary(SCENE)["polydispersity"] == 0.15
    text = pathlib.Path(SCENE).read_text()
    mono = tmp_path / "mono.toml"
    mono.write_text("\n".join(x for x in text.splitlines() if not x.startswith("polydispersity")))
    assert "polydispersity" not in tomllib.loads(mono.read_text())["grains"]
    assert planner.scene_summary(str(mono))["polydispersity"] == 0.0
