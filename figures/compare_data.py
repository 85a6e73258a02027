"""Every published check measured on two folders of reduced long runs (two realizations of the same
scenes: other seeds, another engine), side by side: value +- error on each, their difference in
units of the combined error, and whether the verdict is the same.

    /usr/bin/python3 -m figures.compare_data paper/data OTHER_DIR

OTHER_DIR holds reduced runs of the same names, e.g. the paper/data/ that
`/usr/bin/snakemake --cores 2 data` writes.
"""
import json
import math
import sys

from figures import measure
from figures.published import CHECKS


def readings(folder):
    """{check: {value, err, pass}} of every figure's checks on the runs in folder."""
    out = {}
    for f in measure.FIGURES.values():
        n = measure.Numbers("long")
        f(folder, n)
        out.update(json.loads(json.dumps(measure.clean(n.out)))["checks"])
    return out


def cell(c):
    v, e = c.get("value"), c.get("err")
    if v is None:
        return "-"
    return f"{v:.4g}" + (f" +- {e:.2g}" if e is not None else "")


def main(a_dir, b_dir):
    a, b = readings(a_dir), readings(b_dir)
    print(f"# A = {a_dir}, B = {b_dir}")
    print(f"{'check':32s} {'A':>20s} {'B':>20s} {'(B-A)/err':>9s}  verdict A -> B")
    flips = 0
    for key in CHECKS:
        ca, cb = a.get(key, {}), b.get(key, {})
        z = ""
        if None not in (ca.get("value"), cb.get("value")) and ca.get("err") and cb.get("err"):
            z = f"{(cb['value'] - ca['value']) / math.hypot(ca['err'], cb['err']):+.2f}"
        same = ca.get("pass") == cb.get("pass")
        flips += not same
        print(
            f"{key:32s} {cell(ca):>20s} {cell(cb):>20s} {z:>9s}  "
            f"{ca.get('pass')} -> {cb.get('pass')}{'' if same else '  CHANGED'}"
        )
    print(f"# {flips} of {len(CHECKS)} verdicts differ")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
