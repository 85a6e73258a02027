"""The data format of chute's output (docs/output.md) as readers outside chute see it.

One small 2D chute with every observer, run once per session by build/bin/chute (or the binary
named by the environment variable CHUTE_BINARY) into a temporary directory: the layout version
`format`, the compression of large datasets, the dimension scales of histogram and profile axes
(the DIMENSION_LIST attributes that h5netcdf and xarray read), `meaning` on the collision-time
datasets, figures/reduce.py and figures/runs.py on the file, and the XDMF sidecar read by meshio.
"""

import importlib.util
import os
import pathlib
import subprocess

import h5py
import numpy as np
import pytest

from figures import reduce
from figures import runs

ROOT = pathlib.Path(__file__).resolve().parent.parent
CHUTE = pathlib.Path(os.environ.get("CHUTE_BINARY", ROOT / "build" / "bin" / "chute"))

FORMAT = 4
CT = "observers/collision_times"
SCENE = """dimension = 2
[box]
size = [12.0, 40.0]
[grains]
count = 120
radius = 1.0
polydispersity = 0.15
[gravity]
g = 1.0
[walls.x]
type = "lossy"
loss = 0.1
[walls.bottom]
type = "sieve"
p = 0.5
entry_depth = 15.0
[walls.top]
type = "reflecting"
[run]
warmup = 10.0
duration = 10.0
seed = 3
[observe.profiles]
dy = 2.0
every = 0.5
[observe.width]
heights = [5.0, 20.0]
dx = 1.0
every = 0.5
[observe.collision_times]
cutoffs = [0.5]
blocks = 2
[[observe.collision_times.region]]
name = "low"
x = [0.0, 12.0]
y = [0.0, 10.0]
[observe.snapshots]
times = [15.0, 20.0]
"""


@pytest.fixture(scope="session")
def run(tmp_path_factory):
    """Path of the run's HDF5 file (its sidecar beside it)."""
    if not CHUTE.is_file():
        pytest.skip(
            f"{CHUTE} is missing: build it with "
            "`cmake -S . -B build -DCMAKE_BUILD_TYPE=Release && cmake --build build -j2`"
        )
    d = tmp_path_factory.mktemp("format")
    (d / "scene.toml").write_text(SCENE)
    out = d / "run.h5"
    proc = subprocess.run(
        [str(CHUTE), "run", str(d / "scene.toml"), "-o", str(out), "--quiet"],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert proc.returncode == 0, f"chute run failed ({proc.returncode}): {proc.stderr}"
    return out


@pytest.fixture(scope="session")
def h5(run):
    with h5py.File(run, "r") as f:
        yield f


def scale_names(ds):
    """The paths of the dimension scales attached to each axis of ds, read through the
    DIMENSION_LIST attribute's object references (as netCDF-4 readers do)."""
    assert "DIMENSION_LIST" in ds.attrs, f"{ds.name} has no DIMENSION_LIST"
    return [[ds.file[ref].name for ref in axis] for axis in ds.attrs["DIMENSION_LIST"]]


def test_format_is_the_layout_version(h5):
    assert h5.attrs["format"] == FORMAT
    assert runs.layout_format(h5) == FORMAT


def test_files_without_format_tell_their_version_by_content(tmp_path):
    cases = {
        1: {},
        2: {"overlapping_collisions": 0},
        3: {"overlapping_collisions": 0, "sieve_waiting_max": 0},
    }
    for version, attrs in cases.items():
        with h5py.File(tmp_path / f"v{version}.h5", "w") as f:
            f.create_group("run").attrs.update(attrs)
            assert runs.layout_format(f) == version


def test_histogram_axes_point_to_their_scales(h5):
    g = f"/{CT}"
    assert scale_names(h5[f"{CT}/low/tau_log_counts"]) == [
        [f"{g}/block_centres"],
        [f"{g}/tau_log_centres"],
    ]
    assert scale_names(h5[f"{CT}/low/tau_impulse_counts"]) == [
        [f"{g}/block_centres"],
        [f"{g}/tau_log_centres"],
        [f"{g}/impulse_centres"],
    ]
    assert scale_names(h5[f"{CT}/low/cutoff_tau_counts"]) == [
        [f"{g}/cutoffs"],
        [f"{g}/block_centres"],
        [f"{g}/tau_log_centres"],
    ]
    assert scale_names(h5[f"{CT}/low/tau_lin_overflow"]) == [[f"{g}/block_centres"]]
    p = "/observers/profiles"
    assert scale_names(h5[f"{p}/velocity"]) == [[f"{p}/y"], [f"{p}/component_a"]]
    assert scale_names(h5[f"{p}/pressure"]) == [
        [f"{p}/y"],
        [f"{p}/component_a"],
        [f"{p}/component_b"],
    ]
    assert scale_names(h5["observers/width/pxy"]) == [
        ["/observers/width/heights"],
        ["/observers/width/x"],
    ]
    for name in ("tau_log_centres", "block_centres", "cutoffs", "tau_log_edges"):
        assert h5py.h5ds.is_scale(h5[f"{CT}/{name}"].id), name
        assert h5[f"{CT}/{name}"].attrs["NAME"].decode() == name
    c, e = h5[f"{CT}/tau_log_centres"][:], h5[f"{CT}/tau_log_edges"][:]
    np.testing.assert_allclose(c, np.sqrt(e[:-1] * e[1:]), rtol=1e-15)


def test_large_datasets_are_compressed(h5):
    ds = h5[f"{CT}/low/tau_impulse_counts"]
    assert (ds.compression, ds.compression_opts, ds.shuffle) == ("gzip", 4, True)
    assert h5["state/radius"].compression is None  # 120 grains: below the threshold


def test_collision_time_datasets_carry_meaning(h5):
    region = h5[f"{CT}/low"]
    missing = [k for k in region if not region[k].attrs.get("meaning")]
    assert not missing, f"no meaning on {missing}"
    shared = [
        k for k, v in h5[CT].items() if isinstance(v, h5py.Dataset) and not v.attrs.get("meaning")
    ]
    assert not shared, f"no meaning on {shared}"


def test_reduce_keeps_format_and_scales(run, tmp_path):
    out = tmp_path / "reduced_s1.h5"
    reduce.reduce(str(run), str(out))
    with h5py.File(out, "r") as f:
        assert f.attrs["format"] == FORMAT
        g = f"/{CT}"
        assert scale_names(f[f"{CT}/low/tau_log_counts"]) == [
            [f"{g}/block_centres"],
            [f"{g}/tau_log_centres"],
        ]
        # summed over the blocks: the block axis is gone
        assert scale_names(f[f"{CT}/low/tau_impulse_counts"]) == [
            [f"{g}/tau_log_centres"],
            [f"{g}/impulse_centres"],
        ]
        assert scale_names(f["observers/width/vy"])[0] == ["/observers/width/heights"]
        assert "velocity_xyz" not in f["snapshot"]
    assert runs.info(str(tmp_path), "reduced")["format"] == FORMAT


@pytest.mark.skipif(
    importlib.util.find_spec("h5netcdf") is None,
    reason="h5netcdf is not installed (Debian: python3-h5netcdf)",
)
def test_netcdf_reader_sees_labelled_axes(run):
    import h5netcdf

    with h5netcdf.File(run, "r", phony_dims="sort") as f:
        region = f.groups["observers"].groups["collision_times"].groups["low"]
        assert region.variables["tau_log_counts"].dimensions == ("block_centres", "tau_log_centres")
        width = f.groups["observers"].groups["width"]
        assert width.variables["vy"].dimensions == ("heights", "x")
        profiles = f.groups["observers"].groups["profiles"]
        assert profiles.variables["pressure"].dimensions == ("y", "component_a", "component_b")
        assert profiles.dimensions["y"].size == 20


def test_xarray_opens_labelled_axes(run):
    import xarray as xr

    with xr.open_dataset(run, engine="h5netcdf", group="observers/width", phony_dims="sort") as ds:
        assert ds["vy"].dims == ("heights", "x")
        np.testing.assert_array_equal(ds["heights"].values, ds["vy"]["heights"].values)
    with xr.open_dataset(
        run, engine="h5netcdf", group="observers/collision_times/low", phony_dims="sort"
    ) as ds:
        assert ds["tau_log_counts"].dims == ("block_centres", "tau_log_centres")
        centres = ds["tau_log_counts"]["tau_log_centres"].values  # the axis, through the counts
        assert len(centres) == ds["tau_log_counts"].shape[1] and np.all(np.diff(centres) > 0)


@pytest.mark.skipif(
    importlib.util.find_spec("meshio") is None,
    reason="meshio is not installed: the XDMF sidecar test needs python3-meshio "
    "(envs/debian-packages.txt)",
)
def test_meshio_reads_the_sidecar(run, h5):
    import meshio

    snaps = h5["observers/snapshots"]
    with meshio.xdmf.TimeSeriesReader(str(run) + ".xmf") as reader:
        points, cells = reader.read_points_cells()  # the first snapshot's grid
        np.testing.assert_array_equal(points, snaps["0/position"][:])
        assert cells[0].type == "vertex" and len(cells[0].data) == len(points)
        assert reader.num_steps == len(snaps["times"])
        for k in range(reader.num_steps):
            t, point_data, _ = reader.read_data(k)
            assert t == snaps["times"][k]
            np.testing.assert_array_equal(point_data["radius"], snaps[f"{k}/radius"][:])
            v = point_data["velocity"]
            assert v.shape == (len(points), 3)  # 2D, padded to three components
            np.testing.assert_array_equal(v[:, :2], snaps[f"{k}/velocity"][:])
            assert not v[:, 2].any()
