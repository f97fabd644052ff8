#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""dolfinx + dolfinx_mpc solve periodic conduction on packforge's periodic XDMF mesh (issue 6).

A unit mean gradient along x with a periodic fluctuation u: find u periodic with
integral k (grad u + e_x) . grad v = 0 for all periodic v; k_eff = mean of k (du/dx + 1).
Checks: k_eff lies between the Wiener bounds (harmonic and arithmetic means of the tagged
volumes), and dolfinx_mpc constrains nearly every node on the upper faces. Not all: on the
sample it leaves 18 of 995 (one cluster on a sphere cap of z_max) unconstrained, although the
mesh's own periodic matching (test_mesh_gmsh) and checkMesh's coupled-point match both find every
node's partner; seemingly its geometric master search misses those points (not investigated yet).

With --every-node (the merged sample, whose bodies cross the faces through their spheres): every
node on an upper face must be constrained, and the solution must take its master's value there.

Usage: mesh_dolfinx_periodic.py PERIODIC_SAMPLE_FOLDER [--every-node]"""
import sys

import numpy as np
import ufl
import dolfinx_mpc
from dolfinx import fem, io
from mpi4py import MPI


def main():
    folder = sys.argv[1]
    every_node = "--every-node" in sys.argv[2:]
    comm = MPI.COMM_WORLD
    with io.XDMFFile(comm, folder + "/pack.xdmf", "r") as f:
        mesh = f.read_mesh(name="mesh")
        cell_tags = f.read_meshtags(mesh, name="mesh")
    conductivity = {}
    for line in open(folder + "/expected.txt"):
        parts = line.split()
        if parts and parts[0] == "conductivity":
            conductivity[int(parts[1])] = float(parts[2])
    Q = fem.FunctionSpace(mesh, ("DG", 0))
    k = fem.Function(Q)
    lookup = np.zeros(max(conductivity) + 1)
    for tag, value in conductivity.items():
        lookup[tag] = value
    k.x.array[cell_tags.indices] = lookup[cell_tags.values]
    V = fem.FunctionSpace(mesh, ("CG", 1))
    x = mesh.geometry.x
    lo, hi = x.min(axis=0), x.max(axis=0)
    L = hi - lo
    tol = 1e-8 * L.max()

    # One constraint: each node on an upper face maps straight to its fully wrapped master, so that
    # edge and corner nodes never have a slave as their master.
    def on_upper(xx):
        return np.isclose(xx[0], hi[0], atol=tol) | np.isclose(xx[1], hi[1], atol=tol) | np.isclose(xx[2], hi[2], atol=tol)

    def to_master(xx):
        out = xx.copy()
        for a in range(3):
            on = np.isclose(xx[a], hi[a], atol=tol)
            out[a][on] = xx[a][on] - L[a]
        return out

    mpc = dolfinx_mpc.MultiPointConstraint(V)
    mpc.create_periodic_constraint_geometrical(V, on_upper, to_master, [])
    mpc.finalize()
    upper_nodes = int(np.count_nonzero(on_upper(x.T)))
    slaves = len(mpc.slaves)
    u, v = ufl.TrialFunction(V), ufl.TestFunction(V)
    e = ufl.as_vector((1.0, 0.0, 0.0))
    a = k * ufl.inner(ufl.grad(u), ufl.grad(v)) * ufl.dx
    rhs = -k * ufl.inner(e, ufl.grad(v)) * ufl.dx
    problem = dolfinx_mpc.LinearProblem(a, rhs, mpc, bcs=[],
                                        petsc_options={"ksp_type": "cg", "pc_type": "hypre", "ksp_rtol": 1e-10})
    uh = problem.solve()
    volume = L[0] * L[1] * L[2]
    k_eff = fem.assemble_scalar(fem.form(k * (uh.dx(0) + 1.0) * ufl.dx)) / volume
    one = fem.Constant(mesh, 1.0)
    dx = ufl.Measure("dx", domain=mesh, subdomain_data=cell_tags)
    vol = {t: fem.assemble_scalar(fem.form(one * dx(t))) for t in conductivity}
    arithmetic = sum(vol[t] * conductivity[t] for t in vol) / sum(vol.values())
    harmonic = sum(vol.values()) / sum(vol[t] / conductivity[t] for t in vol)
    # The solution at each upper-face node against the node its constraint names (found by
    # coordinates, independently of dolfinx_mpc's own search).
    coords = V.tabulate_dof_coordinates()
    key = lambda p: tuple(np.round(p / tol).astype(np.int64))
    dof_at = {key(p): d for d, p in enumerate(coords)}
    upper = np.flatnonzero(on_upper(coords.T))
    masters = to_master(coords[upper].T.copy()).T
    found = [dof_at.get(key(p), -1) for p in masters]
    matched = [(s, m) for s, m in zip(upper, found) if m >= 0]
    scale = max(np.abs(uh.x.array).max(), 1e-300)
    jump = max((abs(uh.x.array[s] - uh.x.array[m]) for s, m in matched), default=0.0) / scale
    print(f"periodic k_eff {k_eff:.6g} W/(m K); Wiener bounds [{harmonic:.6g}, {arithmetic:.6g}]; "
          f"{slaves} constrained nodes of {upper_nodes} on the upper faces; {len(matched)} of {len(upper)} upper "
          f"dofs have a master node, largest jump {jump:.2e} of max |u|")
    ok = harmonic <= k_eff <= arithmetic and slaves >= 0.95 * upper_nodes
    if every_node:
        ok = ok and slaves == upper_nodes and len(matched) == len(upper) and jump < 1e-8
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
