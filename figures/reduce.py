"""Reduces a run's HDF5 file to what the figures and checks read, small enough to commit.

    /usr/bin/python3 -m figures.reduce RUN.h5 OUT.h5

Kept: the root attributes (the layout version `format` included, when the run has it), /run
(attributes, the resolved scene included), /faces, /observers/profiles (with its time blocks,
/observers/profiles/blocks, when the run has them), /observers/width,
/observers/collision_times with every dataset except that the (tau, |J|) table is summed over
the time blocks (attribute `summed_over_blocks` = 1), and the last snapshot of
/observers/snapshots as /snapshot (without the XDMF sidecar's velocity_xyz); a run without
snapshots gets the final state's positions, radii, velocities and waiting flags as /snapshot
(attribute `source` = "state"; the bond order of figures/order.py reads it). Dropped: the rest of
/state.
Dimension scales are made again in the output, attached to the same axes (the summed table
loses its block axis). Datasets are gzip-compressed. The output is written to OUT.h5.tmp and
renamed, so a killed reduction leaves nothing behind.
"""
import os
import sys

import h5py
import numpy as np


# The dimension-scale bookkeeping of HDF5 (H5DS): it refers to objects of its own file, so it is
# made again in the output (copy_scales) instead of copied.
SCALE_ATTRS = {"CLASS", "NAME", "DIMENSION_LIST", "REFERENCE_LIST"}


def copy_attrs(src, dst):
    for k in src.attrs:
        if k not in SCALE_ATTRS:
            dst.attrs[k] = src.attrs[k]


def copy_dataset(dst_group, name, data, attrs):
    data = np.asarray(data)
    opts = dict(compression="gzip", compression_opts=6, shuffle=True) if data.size > 64 else {}
    d = dst_group.create_dataset(name, data=data, **opts)
    for k, v in attrs.items():
        d.attrs[k] = v
    return d


def copy_group(src, dst, transform=None, skip=()):
    """Copies src into dst recursively, but for the datasets named in `skip`; transform(name,
    dataset) may return (data, extra attrs)."""
    copy_attrs(src, dst)
    for name, obj in src.items():
        if isinstance(obj, h5py.Group):
            copy_group(obj, dst.create_group(name), transform, skip)
            continue
        if name in skip:
            continue
        data, extra = (obj[()], {}) if transform is None else transform(name, obj)
        attrs = {k: obj.attrs[k] for k in obj.attrs if k not in SCALE_ATTRS}
        copy_dataset(dst, name, data, {**attrs, **extra})


def sum_tau_impulse(name, ds):
    if name == "tau_impulse_counts":
        return ds[()].sum(axis=0), {"summed_over_blocks": 1}
    return ds[()], {}


def datasets(group):
    """Every dataset under group, recursively."""
    found = []
    group.visititems(lambda _, obj: found.append(obj) if isinstance(obj, h5py.Dataset) else None)
    return found


def copy_scales(src, out):
    """Makes the datasets of `out` that are dimension scales in `src` (same paths) scales again,
    then attaches them to the axes they are attached to in src; a dataset summed over the
    blocks (summed_over_blocks) has lost its axis 0, so its axis k is src's axis k + 1."""
    kept = [d for d in datasets(src) if d.name in out]
    for d in kept:
        if h5py.h5ds.is_scale(d.id):
            name = d.attrs["NAME"]
            out[d.name].make_scale(name.decode() if isinstance(name, bytes) else str(name))
    for d in kept:
        shift = int(out[d.name].attrs.get("summed_over_blocks", 0))
        for axis, dim in enumerate(d.dims):
            for scale in dim.values() if axis >= shift else ():
                if scale.name in out:
                    out[d.name].dims[axis - shift].attach_scale(out[scale.name])


def reduce(src_path, out_path):
    tmp = out_path + ".tmp"
    with h5py.File(src_path, "r") as src, h5py.File(tmp, "w", track_order=True) as out:
        copy_attrs(src, out)
        copy_group(src["run"], out.create_group("run"))
        if "faces" in src:
            copy_group(src["faces"], out.create_group("faces"))
        obs = src.get("observers", {})
        for name in ("profiles", "width"):
            if name in obs:
                copy_group(obs[name], out.create_group(f"observers/{name}"))
        if "collision_times" in obs:
            copy_group(
                obs["collision_times"],
                out.create_group("observers/collision_times"),
                sum_tau_impulse,
            )
        if "snapshots" in obs and len(obs["snapshots"]):
            last = max((k for k in obs["snapshots"] if k.isdigit()), key=int)
            copy_group(obs["snapshots"][last], out.create_group("snapshot"), skip={"velocity_xyz"})
            out["snapshot"].attrs["time"] = obs["snapshots/times"][int(last)]
        elif "state" in src:
            snap = out.create_group("snapshot")
            for name in ("position", "radius", "velocity", "waiting"):
                if name in src["state"]:
                    copy_dataset(snap, name, src["state"][name][()], src["state"][name].attrs)
            snap.attrs["time"] = float(src["run"].attrs.get("sim_time", float("nan")))
            snap.attrs["source"] = "state"
        copy_scales(src, out)
        out["run"].attrs["reduced_from"] = os.path.basename(src_path)
    os.replace(tmp, out_path)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: reduce.py RUN.h5 OUT.h5")
    reduce(sys.argv[1], sys.argv[2])
