"""The accuracy study's scenes (rules/accuracy.py) are valid for the simulator: each warm-up scene,
and each grid scene started from a stand-in warm state of its warm-up's box (a run of that scene
with no warm-up), which also shows the grid changes only what its point names."""
import os
import subprocess
import tomllib

import pytest

from rules import accuracy as design
from rules import scenes

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


CHUTE = os.path.join(ROOT, "build", "bin", "chute")
pytestmark = pytest.mark.skipif(not os.path.exists(CHUTE), reason="build/bin/chute not built")


def check(path):
    return subprocess.run([CHUTE, "check", str(path)], capture_output=True, text=True)


@pytest.fixture(scope="module")
def stand_ins(tmp_path_factory):
    """{warm name: a state file of its box}: the warm-up scene run for 0.01 without warm-up."""
    d = tmp_path_factory.mktemp("warm")
    out = {}
    for name in design.WARM:
        scene = d / f"{name}.toml"
        scenes.write(scene, "# stand-in", design.warm_scene(name, 1))
        h5 = d / f"{name}.h5"
        done = subprocess.run(
            [
                CHUTE,
                "run",
                str(scene),
                "-o",
                str(h5),
                "--quiet",
                "--set",
                "run.warmup=0",
                "--set",
                "run.duration=0.01",
            ],
            capture_output=True,
            text=True,
        )
        assert done.returncode == 0, done.stderr
        out[name] = str(h5)
    return out


@pytest.mark.parametrize("name", sorted(design.WARM))
def test_warm_scene_is_valid(tmp_path, name):
    path = tmp_path / "warm.toml"
    design.main(["accuracy.py", "warm", name, "1", str(path)])
    assert check(path).returncode == 0, check(path).stderr


@pytest.mark.parametrize("name", sorted(design.POINTS))
def test_point_scene_is_valid_and_changes_only_its_point(tmp_path, stand_ins, name):
    pt = design.POINTS[name]
    scene = design.point_scene(name, 2)
    assert scene["state"]["file"] == design.warm_file(pt["warm"], 2)
    assert scene["run"]["duration"] == pt["T"] and scene["run"]["seed"] == design.GRID_SEED + 2
    law = scene["restitution"]
    if pt["shortcut"] is None or not design.SHORTCUTS[pt["shortcut"]][0]:
        assert law == {"law": "velocity-dependent", "mu0": 0.9, "v0": pytest.approx(2**0.5)}
    else:
        assert all(law[k] == v for k, v in design.SHORTCUTS[pt["shortcut"]][0].items())
    scene["state"]["file"] = stand_ins[pt["warm"]]
    path = tmp_path / "point.toml"
    scenes.write(path, "# test", scene)
    done = check(path)
    assert done.returncode == 0, done.stderr
    assert tomllib.loads(path.read_text())["state"]["file"] == stand_ins[pt["warm"]]


def test_accuracy_target_plans_the_whole_grid(tmp_path):
    """`snakemake -n accuracy` in a checkout without results (links to the workflow's files)
    plans every grid run, its warm state and the collection."""
    for name in ("Snakefile", "CMakeLists.txt", "rules", "figures", "sim", "paper"):
        (tmp_path / name).symlink_to(os.path.join(ROOT, name))
    done = subprocess.run(
        ["/usr/bin/snakemake", "-n", "--cores", "1", "accuracy"],
        cwd=tmp_path,
        capture_output=True,
        text=True,
    )
    assert done.returncode == 0, done.stderr + done.stdout
    counts = {}
    for line in done.stdout.splitlines():
        parts = line.split()
        if len(parts) >= 2 and parts[0].startswith("accuracy") and parts[1].isdigit():
            counts[parts[0]] = int(parts[1])
    assert counts["accuracy_run"] == len(design.run_files())
    assert counts["accuracy_warm"] == len(design.warm_files())
    assert counts["accuracy_collect"] == 1
