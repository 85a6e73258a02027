"""Bond-orientational order of a run's final state (/snapshot of a reduced file, figures/reduce.py):
which grains sit in a crystal-like neighbourhood, and how ordered each collision-time region is.

    /usr/bin/python3 -m figures.order RUN.h5 [RUN.h5 ...]   prints the ordered fraction per region

Neighbours of grain i: grains j with |r_ij| < NEIGHBOUR (R_i + R_j) (minimum image along periodic
axes is not needed: the chutes' x and z faces are walls). Grains in the sieve's waiting line are
left out.
- 2D (disks, and spheres in 2D projected on x-y): psi_6(i) = |(1/n_i) sum_j exp(6 i theta_ij)|,
  theta_ij the angle of r_ij; ordered if psi_6 > PSI6 (a hexagonal neighbourhood gives 1).
- 3D: q_6m(i) = (1/n_i) sum_j Y_6m(r_ij); a bond i-j is solid if the normalised product
  Re sum_m q_6m(i) q_6m(j)* / (|q_6(i)| |q_6(j)|) > BOND; a grain is ordered with at least
  SOLID_BONDS solid bonds (ten Wolde, Ruiz-Montero and Frenkel's criterion; FCC and HCP grains
  have about 12, a dense liquid's about 2-4).
The thresholds are claims.ORDER, fixed before any run was measured.
"""
import math
import sys

import numpy as np
from scipy.spatial import cKDTree
from scipy.special import sph_harm

from figures import runs

L = 6


def snapshot(path):
    """(positions n x D, radii, D) of a reduced file's /snapshot, waiting grains left out; None
    without a snapshot."""
    s = runs.datasets(path, "snapshot")
    if s is None:
        return None
    r, R = s["position"], s["radius"]
    keep = s["waiting"] == 0 if "waiting" in s else np.ones(len(R), bool)
    sc = runs.scene(path)
    dim = sc.D
    thin = dim == 3 and sc.box[2] < 3.0  # spheres between close front/back walls
    return r[keep], R[keep], 2 if thin else dim


def pairs(r, R, neighbour):
    """Index arrays (i, j), i != j both ways, of the neighbour pairs."""
    tree = cKDTree(r)
    cand = tree.query_pairs(neighbour * 2.0 * R.max(), output_type="ndarray")
    d = np.linalg.norm(r[cand[:, 0]] - r[cand[:, 1]], axis=1)
    cand = cand[d < neighbour * (R[cand[:, 0]] + R[cand[:, 1]])]
    return np.concatenate([cand[:, 0], cand[:, 1]]), np.concatenate([cand[:, 1], cand[:, 0]])


def psi6(r, R, neighbour):
    """psi_6 of every grain (2D positions); NaN for a grain without neighbours."""
    i, j = pairs(r, R, neighbour)
    dx = r[j] - r[i]
    z = np.exp(6j * np.arctan2(dx[:, 1], dx[:, 0]))
    s = np.zeros(len(r), complex)
    n = np.zeros(len(r))
    np.add.at(s, i, z)
    np.add.at(n, i, 1.0)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.abs(s / n)


def solid_bonds(r, R, neighbour, bond):
    """Number of solid bonds of every grain (3D)."""
    i, j = pairs(r, R, neighbour)
    dx = r[j] - r[i]
    polar = np.arccos(np.clip(dx[:, 2] / np.linalg.norm(dx, axis=1), -1.0, 1.0))
    azim = np.arctan2(dx[:, 1], dx[:, 0])
    q = np.zeros((len(r), 2 * L + 1), complex)
    for k, m in enumerate(range(-L, L + 1)):
        np.add.at(q[:, k], i, sph_harm(m, L, azim, polar))
    norm = np.linalg.norm(q, axis=1)
    with np.errstate(invalid="ignore", divide="ignore"):
        qn = q / norm[:, None]
    d6 = np.real(np.sum(qn[i] * np.conj(qn[j]), axis=1))
    count = np.zeros(len(r))
    np.add.at(count, i, (d6 > bond).astype(float))
    return count


def ordered(path, order):
    """(positions, ordered mask) of a reduced file's final state; None without a snapshot."""
    snap = snapshot(path)
    if snap is None:
        return None
    r, R, dim = snap
    if dim == 2:
        return r, psi6(r[:, :2], R, order["neighbour"]) > order["psi6"]
    return r, solid_bonds(r, R, order["neighbour"], order["bond"]) >= order["solid_bonds"]


def region_centres(path):
    """{region: centre (x, y[, z at the box's middle])} of a file's collision-time regions."""
    sc = runs.scene(path)
    dim = sc.D
    out = {}
    for k, a in runs.subgroups(path, runs.CT).items():
        if "x" in a:
            c = [float(np.mean(a["x"])), float(np.mean(a["y"]))]
            if dim == 3 and sc.box[2] >= 3.0:
                c.append(0.5 * sc.box[2])
            out[k] = np.array(c)
    return out


def fraction_near(r, mask, centre, half):
    """Ordered fraction of the grains whose centre lies within `half` of `centre` along each
    axis of `centre` (x, y; and z in a 3D chute: the cube about it), with their number."""
    sel = np.all(np.abs(r[:, : len(centre)] - centre) <= half, axis=1)
    n = int(sel.sum())
    return (float(mask[sel].mean()) if n else math.nan), n


def main(paths):
    from figures.claims_rules import ORDER, ORDER_HALF

    for p in paths:
        got = ordered(p, ORDER)
        if got is None:
            print(f"{p}: no snapshot")
            continue
        r, mask = got
        print(f"{p}: {mask.mean():.3f} of {len(mask)} grains ordered")
        for name, centre in region_centres(p).items():
            frac, n = fraction_near(r, mask, centre, ORDER_HALF)
            print(f"  {name}: {frac:.3f} of {n}")


if __name__ == "__main__":
    main(sys.argv[1:])
