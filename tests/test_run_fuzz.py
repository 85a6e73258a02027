"""The run-fuzzer (sim/fuzz/run_fuzz.py): its verdicts on hand-made outcomes, and a 15-second
seeded smoke on the built binary (build/bin/chute, or $CHUTE) that must find nothing."""
import importlib.util
import os
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parent.parent
spec = importlib.util.spec_from_file_location("run_fuzz", ROOT / "sim/fuzz/run_fuzz.py")
run_fuzz = importlib.util.module_from_spec(spec)
spec.loader.exec_module(run_fuzz)
CHUTE = pathlib.Path(os.environ.get("CHUTE", ROOT / "build/bin/chute"))


def test_verdicts():
    collapse = (
        "chute: broken invariant: simulated time is not advancing at t = 0.000000 (more "
        "than 1e7 events per grain per time unit: inelastic collapse)"
    )
    assert run_fuzz.finding(None, "", 10).startswith("hang")
    assert run_fuzz.finding(-11, "", 10) == "crash (signal 11)"
    assert run_fuzz.finding(1, "chute: neighbour list", 10) == "status 1"
    assert run_fuzz.finding(3, collapse, 10).startswith("wrong diagnosis")
    assert run_fuzz.finding(3, collapse.replace("0.000000", "41.250000"), 10) is None
    for status in (0, 2, 3):
        assert run_fuzz.finding(status, "", 10) is None


def test_mutations_are_seeded_numbers():
    a, b = run_fuzz.random.Random(5), run_fuzz.random.Random(5)
    values = [run_fuzz.mutate(a, v) for v in (1.0, 7, [32.0, 400.0])]
    assert values == [run_fuzz.mutate(b, v) for v in (1.0, 7, [32.0, 400.0])]
    assert isinstance(values[1], int) and len(values[2]) == 2


@pytest.mark.skipif(not CHUTE.is_file(), reason=f"no chute binary at {CHUTE}")
def test_smoke_finds_nothing(capsys):
    status = run_fuzz.main(["--chute", str(CHUTE), "--seed", "1", "--time", "15"])
    out = capsys.readouterr().out
    assert status == 0, out
    assert "0 findings" in out
