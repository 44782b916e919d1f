#!/usr/bin/python3
"""Central-difference check of the FEniCSx host's consistent Newton tangent.

    /usr/bin/python3 verification/fenicsx/fd_jacobian.py SCENE.ini [--set k=v]... [--tol 1e-6]

On a tiny mesh (nr 2, nz 1 unless --set), at a random state (displacement ~3 % strain,
pressure ~0.1 MPa, BDF2 coefficients of a 0.5 s step), compares the assembled Jacobian J d with
(R(w + e d) - R(w - e d)) / 2e for random directions d (no boundary conditions applied: every
row and column, including the platen's).  The material (stress, tangent, K, dK/dC) is evaluated
by libcartumat at every perturbed state.  Prints the worst relative error and PASS/FAIL.
"""
import argparse
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(REPO, "examples", "fenicsx"))

import numpy as np  # noqa: E402

import biphasic  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("scene")
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--tol", type=float, default=1e-6)
    ap.add_argument("--dirs", type=int, default=3)
    a = ap.parse_args()
    sets = ["mesh.nr=2", "mesh.nz=1"] + a.set
    ns = argparse.Namespace(scene=a.scene, set=sets)
    sc, mat = biphasic.load_inputs(ns)
    from mpi4py import MPI
    from dolfinx.fem.petsc import assemble_matrix, assemble_vector
    from petsc4py import PETSc
    comm = MPI.COMM_WORLD
    tm = {"material": 0.0, "assembly": 0.0, "solve": 0.0, "output": 0.0, "expression": 0.0,
          "material_calls": 0}
    prob = biphasic.Biphasic(comm, sc, mat, tm)
    rng = np.random.default_rng(7 + comm.rank)
    W = prob.W
    Vu, map_u = W.sub(0).collapse()
    Vp, map_p = W.sub(1).collapse()
    map_u, map_p = np.array(map_u), np.array(map_p)
    xu = np.repeat(Vu.tabulate_dof_coordinates(), 3, axis=0)   # collapsed dof i: node i // 3
    xp = Vp.tabulate_dof_coordinates()
    n = prob.w.x.array.size

    def smooth_state():
        y = np.zeros(n)
        H = prob.H
        # u: a smooth field (compression + bulge + shear), p: smooth bump, plus small noise
        comp = np.arange(map_u.size) % 3
        z = xu[:, 2] / H
        r2 = (xu[:, 0] ** 2 + xu[:, 1] ** 2)
        val = np.where(comp == 2, -0.05 * xu[:, 2] + 0.01 * r2 * z,
                       0.02 * xu[np.arange(comp.size), comp] * (1 + z) + 0.01 * xu[:, 2] * (comp == 0))
        y[map_u] = val + 1e-3 * rng.standard_normal(map_u.size)
        y[map_p] = 0.1 * (1 - (xp[:, 0] ** 2 + xp[:, 1] ** 2) / prob.R ** 2) + 0.01 * xp[:, 2]
        return y

    y0 = smooth_state()
    prob.w_n.x.array[:] = 0.7 * y0
    prob.w_nm1.x.array[:] = 0.4 * y0
    h, om = 0.5, 1.0
    prob.a0.value = (1 + 2 * om) / ((1 + om) * h)
    prob.a1.value = -(1 + om) / h
    prob.a2.value = om * om / ((1 + om) * h)

    def residual(y):
        prob.w.x.array[:] = y
        prob.update_material(tangent=True)
        b = assemble_vector(prob.R_form)
        b.ghostUpdate(addv=PETSc.InsertMode.ADD, mode=PETSc.ScatterMode.REVERSE)
        return b

    def jac(y):
        prob.w.x.array[:] = y
        prob.update_material(tangent=True)
        A = assemble_matrix(prob.a_form)
        A.assemble()
        return A

    A = jac(y0)
    worst = 0.0
    for k in range(a.dirs):
        d = np.zeros(n)
        d[map_u] = 1e-2 * rng.standard_normal(map_u.size)
        d[map_p] = 1e-1 * rng.standard_normal(map_p.size)
        if k == 1:
            d[map_p] = 0.0      # pure displacement direction
        if k == 2:
            d[map_u] = 0.0      # pure pressure direction
        dv = prob.b.duplicate()
        dv.getArray()[:] = d[: prob.n_owned]
        Ad = dv.duplicate()
        A.mult(dv, Ad)
        eps = 1e-6
        rp = residual(y0 + eps * d)
        rm = residual(y0 - eps * d)
        fd = (rp.getArray(readonly=True) - rm.getArray(readonly=True)) / (2 * eps)
        ad = Ad.getArray(readonly=True)
        num = comm.allreduce(float(np.sum((ad - fd) ** 2)))
        den = comm.allreduce(float(np.sum(ad ** 2)))
        rel = np.sqrt(num / den)
        worst = max(worst, rel)
        if comm.rank == 0:
            print("  direction %d (%s): |J d - FD| / |J d| = %.3e"
                  % (k, ("u and p", "u only", "p only")[k % 3], rel))
    ok = worst < a.tol
    if comm.rank == 0:
        print("%s: FD Jacobian check, %s, worst relative error %.2e (limit %.0e)"
              % ("PASS" if ok else "FAIL", os.path.basename(a.scene), worst, a.tol))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
