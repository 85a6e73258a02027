"""The stored scene as the analysis reads it (figures/analysis/scene.py, figures/runs.py): every
parameter comes from the resolved scene in the file, none from the run's name; the largest
radius follows the radius form; the planner's summary of a scene."""
import math
import os

import pytest

from figures import runs
from figures.analysis.scene import Scene, largest_radius, summary

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DATA = os.path.join(ROOT, "paper", "data")
SCENE = """dimension = 2
[box]
size = [16.0, 200.0]
[grains]
count = 500
radius = 0.5
polydispersity = 0.1
form = "{form}"
[restitution]
law = "constant"
mu = 0.7
[walls.bottom]
type = "sieve"
p = 0.25
reentry = "capped"
[run]
warmup = 10.0
duration = 40.0
"""


@pytest.mark.parametrize("form,r_max", [("uniform", 0.55), ("one-sided", 0.5), ("gaussian", 0.65)])
def test_largest_radius_follows_the_form(form, r_max):
    assert largest_radius(dict(radius=0.5, polydispersity=0.1, form=form)) == pytest.approx(r_max)
    assert Scene.from_toml(SCENE.format(form=form)).r_max == pytest.approx(r_max)


def test_unknown_form_is_refused():
    with pytest.raises(ValueError, match="form"):
        largest_radius(dict(form="lognormal"))


def test_parameters_of_a_scene():
    s = Scene.from_toml(SCENE.format(form="uniform"))
    assert (s.D, s.box, s.grains, s.radius, s.polydispersity) == (2, (16.0, 200.0), 500, 0.5, 0.1)
    assert (s.p, s.reentry, s.sieve, s.restitution, s.mu) == (0.25, "capped", True, "constant", 0.7)
    assert (s.g, s.warmup, s.duration) == (1.0, 10.0, 40.0)
    assert summary(s.table) == dict(
        D=2,
        grains=500,
        width=16.0,
        height=200.0,
        depth=0.0,
        p=0.25,
        polydispersity=0.1,
        duration=40.0,
        warmup=10.0,
    )


def test_grains_given_one_by_one():
    text = SCENE.split("[grains]")[0] + "".join(
        f"[[grain]]\nposition = [{x}.0, 5.0]\nradius = {r}\n" for x, r in ((2, 0.9), (5, 1.1))
    )
    s = Scene.from_toml(text)
    assert (s.form, s.grains, s.r_max, s.polydispersity) == ("given", 2, 1.1, 0.1)
    assert math.isnan(s.p) and not s.sieve  # no [walls.bottom] left: no sieve
    with pytest.raises(ValueError):
        summary({k: v for k, v in s.table.items() if k != "grain"} | {"state": {"file": "x"}})


def committed(name):
    path = os.path.join(DATA, name)
    if not os.path.exists(path):
        pytest.skip(f"{path} is not in this checkout")
    return path


def test_a_committed_run_reads_its_scene():
    s = runs.scene(committed("sweep16_p0.01_s1.h5"))
    assert (s.D, s.box, s.p, s.reentry, s.form) == (3, (8.0, 400.0, 8.0), 0.01, "line", "uniform")
    assert s.r_max == pytest.approx(1.15) and s.restitution == "velocity-dependent"
    assert runs.scene(committed("capped/sweep16_p0.1_s1.h5")).reentry == "capped"


def test_the_sweep_takes_p_from_the_scene_not_the_name(tmp_path):
    # a file of p = 0.1 under the name of p = 0.5: the sweep reads 0.1, keyed by its name
    os.symlink(committed("sweep16_p0.1_s1.h5"), tmp_path / "sweep16_p0.5_s1.h5")
    assert runs.sweep(str(tmp_path)) == [(0.1, "sweep16_p0.5")]
