"""mesh3d.py: structured second-order hexahedral meshes of a cylinder sector (quarter, half, full).

The disk cross-section is an O-grid ("butterfly") of three blocks per quarter: a core square
[0, c]^2 and two curved blocks between the core and the arc (each n_core elements along the arc,
n_outer radially), so that there is no degenerate element on the axis.  Along the x axis the
element sizes follow the geometric grading of reference_fe (`grade_r` = size at the axis / size
at the lateral edge over the whole radius, `nr` = n_core + n_outer elements; the core itself is
uniform, its width is the graded position of node n_core, at most half the radius), and z is graded by
`grade_z` (size at the base / size at the top), like reference_fe's mesh.c.

Cells are 27-node hexahedra (Q2 geometry): the arc nodes, mid-edge ones included, lie on the
circle, so the cross-section area error is that of a piecewise-quadratic arc (~1e-6 here),
not the polygonal one.  Half and full sectors are mirror images of the quarter (x -> -x, then
y -> -y), glued by merging coincident nodes.

build(comm, scene) -> (dolfinx mesh, symmetry factor 4 | 2 | 1); the nodes are made on rank 0
and distributed by dolfinx's partitioner.
"""
import numpy as np


def graded(n, grade):
    """n + 1 points on [0, 1], geometric sizes with size(first) / size(last) = grade."""
    if n == 1 or abs(grade - 1.0) < 1e-14:
        return np.linspace(0.0, 1.0, n + 1)
    q = (1.0 / grade) ** (1.0 / (n - 1))  # ratio of consecutive sizes
    h = q ** np.arange(n)
    return np.concatenate([[0.0], np.cumsum(h) / h.sum()])


def with_midpoints(s):
    """the 2n + 1 node parameters of a quadratic 1-D mesh on the points s"""
    out = np.empty(2 * len(s) - 1)
    out[0::2] = s
    out[1::2] = 0.5 * (s[:-1] + s[1:])
    return out


def default_n_core(nr):
    return max(1, int(round(nr / 3.0)))


def counts(nr, nz, n_core, sector):
    """number of cells of the mesh (for --check without building it)"""
    n_outer = nr - n_core
    per_quarter = n_core * n_core + 2 * n_core * n_outer
    mult = {"quarter": 1, "half": 2, "full": 4}[sector]
    return per_quarter * nz * mult


# VTK order of the 27-node hexahedron as (i, j, k) in {0, 1, 2}^3
_VTK27 = [(0, 0, 0), (2, 0, 0), (2, 2, 0), (0, 2, 0), (0, 0, 2), (2, 0, 2), (2, 2, 2), (0, 2, 2),
          (1, 0, 0), (2, 1, 0), (1, 2, 0), (0, 1, 0), (1, 0, 2), (2, 1, 2), (1, 2, 2), (0, 1, 2),
          (0, 0, 1), (2, 0, 1), (2, 2, 1), (0, 2, 1),
          (0, 1, 1), (2, 1, 1), (1, 0, 1), (1, 2, 1), (1, 1, 0), (1, 1, 2), (1, 1, 1)]


def quarter_cells(radius, height, nr, nz, grade_r, grade_z, n_core):
    """node coordinates per cell, array (ncells, 27, 3) in VTK order, for the quarter x, y >= 0"""
    if not (1 <= n_core < nr):
        raise ValueError("n_core must be in [1, nr - 1] (nr = %d, n_core = %d)" % (nr, n_core))
    n_outer = nr - n_core
    s = graded(nr, grade_r)              # along the x axis, fractions of the radius
    # core half-width / radius; capped at 0.5 so that the core corner (c, c) stays well inside
    # the circle (c sqrt 2 <= 0.71) and the diagonal elements keep a sane shape
    c = min(s[n_core], 0.5)
    # the core is uniform (n_core elements each way); its tangential spacing continues along
    # the arc of the outer blocks, which carry the radial grading
    sc = with_midpoints(np.linspace(0.0, 1.0, n_core + 1))
    # outer radial parameter 0..1: the graded sizes of nodes n_core..nr, rescaled
    so = with_midpoints((s[n_core:] - s[n_core]) / (1.0 - s[n_core]))
    st = sc
    zz = with_midpoints(graded(nz, grade_z)) * height

    def core(a, b):            # a along x, b along y, both in [0, 1]
        return np.array([c * a * radius, c * b * radius])

    def block_x(a, b):         # a radial (0 = core edge x = c), b tangential (theta 0 .. 45 deg)
        pin = np.array([c * radius, c * b * radius])
        th = 0.25 * np.pi * b
        pout = radius * np.array([np.cos(th), np.sin(th)])
        return pin + a * (pout - pin)

    def block_y(a, b):         # mirror of block_x about the diagonal: b tangential from 90 to 45 deg
        p = block_x(a, b)
        return np.array([p[1], p[0]])

    cells = []

    def add_block(fun, pa, pb, na, nb, swap):
        for ia in range(na):
            for ib in range(nb):
                for iz in range(nz):
                    nodes = np.empty((27, 3))
                    for n, (i, j, k) in enumerate(_VTK27):
                        a = pa[2 * ia + i]
                        b = pb[2 * ib + j]
                        xy = fun(a, b)
                        nodes[n] = (xy[0], xy[1], zz[2 * iz + k])
                    if swap:  # keep a right-handed (positive Jacobian) cell
                        nodes = nodes[_SWAP_IJ]
                    cells.append(nodes)

    add_block(core, sc, sc, n_core, n_core, False)
    add_block(block_x, so, st, n_outer, n_core, False)
    add_block(block_y, so, st, n_outer, n_core, True)
    return np.array(cells)


# permutation of the VTK nodes that exchanges the i and j directions (mirror cells)
_idx = {ijk: n for n, ijk in enumerate(_VTK27)}
_SWAP_IJ = np.array([_idx[(j, i, k)] for (i, j, k) in _VTK27])


def sector_cells(radius, height, nr, nz, grade_r, grade_z, n_core, sector):
    q = quarter_cells(radius, height, nr, nz, grade_r, grade_z, n_core)
    parts = [q]
    if sector in ("half", "full"):
        m = q.copy()
        m[:, :, 0] *= -1.0
        parts.append(m[:, _SWAP_IJ])
    if sector == "full":
        h = np.concatenate(parts)
        m = h.copy()
        m[:, :, 1] *= -1.0
        parts = [h, m[:, _SWAP_IJ]]
    return np.concatenate(parts)


def merge_nodes(cells, tol):
    """unique node list and connectivity from per-cell node coordinates"""
    pts = cells.reshape(-1, 3)
    key = np.round(pts / tol).astype(np.int64)
    _, first, inv = np.unique(key, axis=0, return_index=True, return_inverse=True)
    x = pts[first]
    conn = inv.reshape(cells.shape[0], 27)
    return x, conn


def build(comm, scene):
    """dolfinx mesh of the scene's sector and its symmetry factor (force of the whole cylinder =
    factor x sector force)."""
    import dolfinx
    import dolfinx.cpp
    import ufl
    g, m, fx = scene["geometry"], scene["mesh"], scene["fenicsx"]
    sector = fx["sector"]
    cell = ufl.Cell("hexahedron", geometric_dimension=3)
    domain = ufl.Mesh(ufl.VectorElement("Lagrange", cell, 2))
    if comm.rank == 0:
        cells = sector_cells(g["radius"], g["height"], m["nr"], m["nz"], m["grade_r"], m["grade_z"],
                             fx["n_core"], sector)
        x, conn = merge_nodes(cells, 1e-9 * max(g["radius"], g["height"]))
        perm = dolfinx.cpp.io.perm_vtk(dolfinx.mesh.CellType.hexahedron, 27)
        conn = conn[:, perm]
    else:
        x = np.zeros((0, 3))
        conn = np.zeros((0, 27), dtype=np.int64)
    msh = dolfinx.mesh.create_mesh(comm, conn.astype(np.int64), x, domain)
    return msh, {"quarter": 4.0, "half": 2.0, "full": 1.0}[sector]
