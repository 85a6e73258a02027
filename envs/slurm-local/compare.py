"""Compares chute output files bit for bit: every dataset and attribute (type, shape, bytes) but the
wall-clock attributes of /run, as sim/tests/test_checkpoint.cpp does.

    /usr/bin/python3 envs/slurm-local/compare.py A.h5 B.h5       one pair
    /usr/bin/python3 envs/slurm-local/compare.py DIR_A DIR_B     every *.h5 of DIR_A against DIR_B

Prints one line per pair (events and collisions of each, the number of datasets and attributes
compared, and the verdict, naming the first objects that differ) and exits 1 on any difference or
missing file.
"""
import pathlib
import sys

import h5py
import numpy as np

WALL_CLOCK = {"/run@wall_seconds", "/run@measured_seconds", "/run@prepare_seconds"}


def contents(path):
    """{"/group/dataset": ..., "/group@attribute": ...} of a file: arrays as dtype, shape and raw
    bytes; object references (alone or in records: DIMENSION_LIST, REFERENCE_LIST) as the path
    they point to, not their bytes in memory; strings as text."""
    out, names = {}, {}
    with h5py.File(path, "r") as f:

        def ref_name(ref):  # H5Iget_name is slow: once per object
            if not ref:
                return None
            oid = f[ref].id
            if oid not in names:
                names[oid] = h5py.h5i.get_name(oid).decode()
            return names[oid]

        def plain(value):
            if isinstance(value, h5py.Reference):
                return ("ref", ref_name(value))
            if isinstance(value, (bytes, str)):
                return ("text", value.decode() if isinstance(value, bytes) else value)
            a = np.asarray(value)
            if a.dtype == object:
                return ("objects", a.shape, tuple(plain(v) for v in a.ravel()))
            if a.dtype.hasobject:  # records holding references
                return (
                    "records",
                    a.dtype.names,
                    a.shape,
                    tuple(tuple(plain(r[n]) for n in a.dtype.names) for r in a.ravel()),
                )
            return ("array", a.dtype.str, a.shape, a.tobytes())

        def add(name, obj):
            key = "/" + name
            for a, v in obj.attrs.items():
                out[f"{key}@{a}"] = plain(v)
            if isinstance(obj, h5py.Dataset):
                out[key] = plain(obj[()])

        add("", f)
        f.visititems(add)
    return out


def counts(c):
    def get(name):
        v = c.get(f"/run@{name}")
        return int(np.frombuffer(v[3], dtype=v[1])[0]) if v and v[0] == "array" else None

    return get("events"), get("collisions")


def compare(a, b):
    """True when the files are equal but for the wall-clock attributes; prints one line."""
    ca, cb = contents(a), contents(b)
    keys = sorted((set(ca) | set(cb)) - WALL_CLOCK)
    differ = [k for k in keys if ca.get(k) != cb.get(k)]
    datasets = sum(1 for k in keys if "@" not in k)
    (ea, na), (eb, nb) = counts(ca), counts(cb)
    verdict = "equal" if not differ else f"DIFFER in {len(differ)}: {', '.join(differ[:5])}"
    print(
        f"{pathlib.Path(a).name}: events {ea} / {eb}, collisions {na} / {nb}; {datasets} "
        f"datasets and {len(keys) - datasets} attributes compared (wall-clock ones left out): "
        f"{verdict}"
    )
    return not differ


def main(argv):
    if len(argv) != 3:
        sys.exit(__doc__)
    a, b = pathlib.Path(argv[1]), pathlib.Path(argv[2])
    if a.is_dir():
        pairs = [(f, b / f.name) for f in sorted(a.glob("*.h5"))]
        if not pairs:
            print(f"compare.py: no *.h5 in {a}")
            return 1
    else:
        pairs = [(a, b)]
    ok = True
    for x, y in pairs:
        if not (x.exists() and y.exists()):
            print(f"{x.name}: MISSING {x if not x.exists() else y}")
            ok = False
            continue
        ok = compare(x, y) and ok
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
