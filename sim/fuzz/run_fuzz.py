#!/usr/bin/python3
"""Run-fuzzer: accepted scenes with seeded random --set mutations, each run briefly.

Each case takes a scene of the corpus (sim/scenes/tests/*.toml and sim/scenes/paper/*.toml),
shrinks it to a short run (no warm-up, `--duration` measured time, at most `--max-grains`
grains), mutates one to three of its numeric keys (scaled by a random power of ten, or set to
an edge such as 0, 1e-300 or 1e300), and asks `chute check`. A refused case (exit 2) is fine.
An accepted one is run under a wall-clock limit, and once more under the longer `--confirm`
limit (past the stall detector's window) if it exceeds it; a finding is
  hang     the longer limit was exceeded too (a slow run that ends is printed as slow),
  crash    the run died of a signal,
  status   an exit status other than 0, 2 and 3,
  wrong    exit 3 for inelastic collapse (time not advancing) at t = 0.
Every finding is printed with the scene and its --set arguments, so that it can be rerun.
Exit status: 0 when nothing was found, 1 otherwise, 2 for bad arguments.
"""
import argparse
import math
import pathlib
import random
import re
import subprocess
import sys
import tempfile
import time
import tomllib

ROOT = pathlib.Path(__file__).resolve().parents[2]
SCENES = sorted((ROOT / "sim/scenes/tests").glob("*.toml")) + sorted(
    (ROOT / "sim/scenes/paper").glob("*.toml"))
EDGES = [0, 1e-300, 1e-12, 1e-6, 0.5, 1, 2, 1e6, 1e12, 1e300]
# Keys left alone: they are wall-clock settings or change what is run rather than how.
SKIP = re.compile(r"^(run\.(warmup|duration|progress_every|stall_window)|observe\.snapshots\.)")


def numeric_keys(table, prefix=""):
    """(dotted key, value) of every number and array of numbers in a resolved scene."""
    out = []
    for key, value in table.items():
        path = f"{prefix}{key}"
        if isinstance(value, dict):
            out += numeric_keys(value, path + ".")
        elif isinstance(value, bool):
            continue
        elif isinstance(value, (int, float)):
            out.append((path, value))
        elif isinstance(value, list) and value and all(
                isinstance(v, (int, float)) and not isinstance(v, bool) for v in value):
            out.append((path, value))
    return out


def toml_number(x, integer):
    if integer:
        return str(int(x))
    if math.isinf(x) or math.isnan(x):
        return "1e308"
    return repr(float(x))


def mutate(rng, value):
    """A new value for one number (or array of numbers): a power of ten times it, or an edge."""
    if isinstance(value, list):
        k = rng.randrange(len(value))
        new = list(value)
        new[k] = mutate(rng, value[k])
        return new
    integer = isinstance(value, int)
    if rng.random() < 0.4:
        x = rng.choice(EDGES)
    else:
        x = value * 10 ** rng.uniform(-12, 12) if value else 10 ** rng.uniform(-12, 12)
    if integer:
        return max(0, min(int(x), 2**62))
    return x


def text(value):
    if isinstance(value, list):
        return "[" + ", ".join(toml_number(v, isinstance(v, int)) for v in value) + "]"
    return toml_number(value, isinstance(value, int))


def chute(binary, args, limit):
    """(status or None on timeout, stderr) of one chute call; a signal gives a negative status."""
    try:
        p = subprocess.run([binary, *args], capture_output=True, text=True, timeout=limit)
        return p.returncode, p.stderr
    except subprocess.TimeoutExpired as e:
        err = e.stderr.decode(errors="replace") if isinstance(e.stderr, bytes) else e.stderr or ""
        return None, err


def base_sets(scene, duration, max_grains):
    """--set arguments making a scene a short run: no warm-up, a short measured time, few grains."""
    sets = ["run.warmup=0", f"run.duration={duration}"]
    grains = scene.get("grains")
    if grains and grains.get("count", 0) > max_grains:
        sets.append(f"grains.count={max_grains}")
    if "snapshots" in scene.get("observe", {}):
        sets.append(f"observe.snapshots.times=[{duration}]")
    return sets


def finding(status, err, limit):
    """The kind of finding of one run, or None."""
    if status is None:
        return f"hang (over {limit} s)"
    if status < 0:
        return f"crash (signal {-status})"
    if status not in (0, 2, 3):
        return f"status {status}"
    if status == 3 and "inelastic collapse" in err and re.search(r"at t = 0(\.0*)? ", err):
        return "wrong diagnosis (inelastic collapse at t = 0)"
    return None


_BASE = {}


def base_of(binary, scene_path, args):
    """(base --set arguments, numeric keys of the resolved scene), or None if it is refused."""
    if scene_path not in _BASE:
        sets = base_sets(tomllib.loads(scene_path.read_text()), args.duration, args.max_grains)
        check = subprocess.run([binary, "check", str(scene_path),
                                *[a for s in sets for a in ("--set", s)]],
                               capture_output=True, text=True, cwd=scene_path.parent)
        keys = [(k, v) for k, v in numeric_keys(tomllib.loads(check.stdout)) if not SKIP.match(k)]
        _BASE[scene_path] = (sets, keys) if check.returncode == 0 else None
    return _BASE[scene_path]


def run_case(binary, scene_path, rng, args, work):
    """One case: (finding or None, its description, whether it was run)."""
    base = base_of(binary, scene_path, args)
    if base is None:
        return None, f"{scene_path.name}: refused as it is", False
    sets, keys = list(base[0]), base[1]
    for key, value in rng.sample(keys, min(len(keys), rng.randint(1, 3))):
        new = mutate(rng, value)
        if key == "grains.count":  # small grain counts: short runs
            new = max(1, min(new, args.max_grains))
        sets.append(f"{key}={text(new)}")
    setargs = [a for s in sets for a in ("--set", s)]
    described = f"{scene_path.relative_to(ROOT)} " + " ".join(f"--set '{s}'" for s in sets)
    status, err = chute(binary, ["check", str(scene_path), *setargs], args.limit)
    if status == 2:
        return None, described, False
    if status != 0:
        what = finding(status, err, args.limit) or f"check status {status}"
        return what, f"{described}\n  {err.strip()}", False
    run = ["run", str(scene_path), "-o", str(pathlib.Path(work) / "out.h5"), "--quiet", *setargs]
    status, err = chute(binary, run, args.limit)
    limit = args.limit
    if status is None and args.confirm > args.limit:  # slow or stuck? run it again, longer
        clear(work)
        status, err = chute(binary, run, args.confirm)
        limit = args.confirm
        if status is not None:
            last = err.strip().splitlines()[-1] if err.strip() else ""
            print(f"slow (over {args.limit} s, done within {args.confirm} s, status {status}): "
                  f"{described}\n  {last}", flush=True)
    clear(work)
    last = err.strip().splitlines()[-1] if err.strip() else ""
    return finding(status, err, limit), f"{described}\n  {last}", True


def clear(work):
    for f in pathlib.Path(work).iterdir():
        f.unlink()


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--chute", default=str(ROOT / "build/bin/chute"), help="the chute binary")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--time", type=float, default=300.0, help="wall-clock budget, seconds")
    ap.add_argument("--cases", type=int, default=0, help="stop after this many cases (0: none)")
    ap.add_argument("--limit", type=float, default=10.0, help="wall-clock limit of one run, s")
    ap.add_argument("--confirm", type=float, default=90.0,
                    help="a run over --limit is run again with this limit (s); still over: a hang")
    ap.add_argument("--duration", type=float, default=0.5, help="simulated time of one run")
    ap.add_argument("--max-grains", type=int, default=300)
    ap.add_argument("scenes", nargs="*", type=pathlib.Path, help="scenes (default: the corpus)")
    args = ap.parse_args(argv)
    if not pathlib.Path(args.chute).is_file():
        print(f"run_fuzz: no chute binary at {args.chute} (give --chute)", file=sys.stderr)
        return 2
    args.chute = str(pathlib.Path(args.chute).resolve())
    scenes = [p.resolve() for p in args.scenes] or SCENES
    rng = random.Random(args.seed)
    start, cases, ran, found = time.monotonic(), 0, 0, 0
    with tempfile.TemporaryDirectory(prefix="chute_run_fuzz_") as work:
        while time.monotonic() - start < args.time and (not args.cases or cases < args.cases):
            scene = rng.choice(scenes)
            what, described, was_run = run_case(args.chute, scene, rng, args, work)
            cases += 1
            ran += was_run
            if what:
                found += 1
                print(f"FOUND {what}: {described}", flush=True)
    print(f"run_fuzz: seed {args.seed}: {cases} cases, {ran} run, {found} findings in "
          f"{time.monotonic() - start:.0f} s")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
