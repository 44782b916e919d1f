#!/usr/bin/python3
"""make_decks.py: writes the CalculiX decks of examples/calculix/decks/ (phase 1: homogeneous
single-element and meshed-block cases).  Run from anywhere; the decks are committed, so a user
only needs this script to change a case.

Every deck uses the same 21 PROPS (thesis defaults, umat/MODEL.md 2) except b; fibre axis K = 0 0 0
(= the depth axis, z).  Units: um, uN, MPa (1 MPa = 1 uN/um^2): the samples are 1 mm cubes,
written as 1000 um.  Why not mm and N: CalculiX 2.20 treats any residual force below 1e-6 (in
deck units, nonlingeo.c: "if(ram[0]<1.e-6) ram[0]=0.") as zero, which for a 1 mm cube in N is
1e-4 of a nodal force; in uN it is 1e-10, and the tight *CONTROLS below then take over.  The
UMAT sees only stresses (MPa) and lengths relative to the thickness, so it is unchanged.  Output: *NODE FILE, DOUBLE (binary .frd in double
precision, read by ccx_compare) with U and RF, *EL FILE with S (Cauchy) and SDV.
"""
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "..", "..", "..", "examples", "calculix", "decks")

# PROPS 1..21 (layout: umat/README.md, umat/params.c); b (PROPS 12) is set per case
PHI0 = 0.065 - 0.062 / 3.0
PHI1 = 0.135 + 0.062 / 3.0
SIZE = 1000.0   # um: edge of the cube
PROPS = [0.5, 0.1, 1.0, 10.0, 0.3, 0.0, 0.6, 2.0, 0.5, PHI0, PHI1, None,
         0.0, 0.0, 0.0, 3.0, 0.0, SIZE, 2.0, 1.0, 1e-6]


def material(name, b, thermal=None):
    """The cartilage *MATERIAL; thermal = the 6 UMATHT constants (then *DEPVAR 23, the
    deformation hand-over from umat_ to umatht_)."""
    p = list(PROPS)
    p[11] = b
    vals = [repr(float(v)) for v in p]
    lines = [", ".join(vals[i:i + 8]) for i in range(0, 21, 8)]
    txt = "*MATERIAL, NAME=%s\n*USER MATERIAL, CONSTANTS=21\n%s\n" % (name, "\n".join(lines))
    if thermal is not None:
        txt += ("*USER MATERIAL, TYPE=THERMAL, CONSTANTS=6\n%s\n"
                % ", ".join(repr(float(v)) for v in thermal))
    return txt + "*DEPVAR\n%d\n" % (16 if thermal is None else 23)


def matname(mode, b):
    """CalculiX prefix + our mode prefix: ABAQUS + CART_TL..., ABAQUSNL + CART_NL...; mode ABQ
    is the Abaqus convention (Cauchy + Jaumann) put, wrongly, into an ABAQUSNL material: the
    control case that the comparison must reject; ABQTL the same in an ABAQUS material (the
    Darcy control: umatht_ then returns the spatial -k grad p of Abaqus)."""
    tag = ("P%d" % b) if b >= 0 else ("M%d" % -b)
    pre = {"TL": "ABAQUSCART_TL_B", "NL": "ABAQUSNLCART_NL_B", "ABQ": "ABAQUSNLABQ_B",
           "ABQTL": "ABAQUSABQ_B"}[mode]
    return pre + tag


def block(n, etype, more_sets=(), dims=None, size=None):
    """Box [0,Lx]x[0,Ly]x[0,Lz] split into nx x ny x nz hexahedra: C3D8, C3D20 or C3D20R
    (CalculiX node order); by default the cube of edge SIZE split into n^3.  Node sets NX0,
    NY0, NZ0, NZ1, and those of more_sets (e.g. "NX1")."""
    quad = etype.startswith("C3D20")
    dims = dims or (n, n, n)
    size = size or (SIZE, SIZE, SIZE)
    s = 2 if quad else 1
    m = [s * d for d in dims]          # lattice intervals per edge
    nid = {}
    nodes = []

    def node(i, j, k):
        key = (i, j, k)
        if key not in nid:
            nid[key] = len(nodes) + 1
            nodes.append((nid[key], size[0] * i / m[0], size[1] * j / m[1], size[2] * k / m[2]))
        return nid[key]

    elems = []
    for ek in range(dims[2]):
        for ej in range(dims[1]):
            for ei in range(dims[0]):
                i, j, k = s * ei, s * ej, s * ek
                c = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0),
                     (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]
                conn = [node(i + s * a, j + s * b, k + s * cc) for a, b, cc in c]
                if quad:
                    mids = [(1, 0, 0), (2, 1, 0), (1, 2, 0), (0, 1, 0),
                            (1, 0, 2), (2, 1, 2), (1, 2, 2), (0, 1, 2),
                            (0, 0, 1), (2, 0, 1), (2, 2, 1), (0, 2, 1)]
                    conn += [node(i + a, j + b, k + cc) for a, b, cc in mids]
                elems.append(conn)
    lines = ["*NODE, NSET=NALL"]
    lines += ["%d, %r, %r, %r" % t for t in sorted(nodes)]
    lines.append("*ELEMENT, TYPE=%s, ELSET=EALL" % etype)
    for e, conn in enumerate(elems, 1):
        rows = [conn[i:i + 15] for i in range(0, len(conn), 15)]
        txt = "%d, " % e + ",\n".join(", ".join(str(c) for c in r) for r in rows)
        lines.append(txt)
    sets = {"NX0": lambda x, y, z: x == 0, "NY0": lambda x, y, z: y == 0,
            "NZ0": lambda x, y, z: z == 0, "NZ1": lambda x, y, z: z == size[2]}
    for name in more_sets:
        axis = "XYZ".index(name[1])
        side = float(name[2]) * size[axis]
        sets[name] = lambda x, y, z, a=axis, v=side: (x, y, z)[a] == v
    for name, f in sets.items():
        ids = [t[0] for t in sorted(nodes) if f(*t[1:])]
        lines.append("*NSET, NSET=%s" % name)
        lines += [", ".join(str(i) for i in ids[r:r + 16]) for r in range(0, len(ids), 16)]
    return "\n".join(lines) + "\n", nodes


def header(title):
    return ("** %s\n** written by verification/hosts/calculix/make_decks.py; units um, uN, MPa "
            "(see make_decks.py for why)\n" % title)


# Tight Newton tolerances (ccx 2.20 controlss.f / checkconvergence.c): force residual 1e-10 of
# the average force (default 5e-3), correction 1e-8 (default 1e-2), "zero force" threshold
# 1e-12 (default 1e-5), residual-only exit 1e-13 (default 1e-8).  With a consistent tangent
# this costs one or two extra iterations per increment; without it, ccx stops at
# lateral-stress/axial ~ 1e-5 and the equilibrium comparison measures ccx's tolerance.
CONTROLS = "*CONTROLS, PARAMETERS=FIELD\n1e-10, 1e-8, 0., 0., 0.02, 1e-12, 1e-8, 1e-13\n"

OUTPUT = ("*NODE FILE, DOUBLE\nU, RF\n*EL FILE, DOUBLE\nS, SDV\n")


def uniaxial(case, n, etype, mode, b, stretch, title):
    """Uniaxial load along z (= K): symmetry planes x=0, y=0, z=0; top displaced; lateral free."""
    mesh, _ = block(n, etype)
    name = matname(mode, b)
    txt = header(title) + mesh + material(name, b)
    txt += "*SOLID SECTION, ELSET=EALL, MATERIAL=%s\n" % name
    txt += "*BOUNDARY\nNX0, 1, 1\nNY0, 2, 2\nNZ0, 3, 3\n"
    txt += "*STEP, NLGEOM, INC=1000\n*STATIC\n0.1, 1.0, 1e-5, 0.1\n" + CONTROLS
    txt += "*BOUNDARY\nNZ1, 3, 3, %r\n" % round(SIZE * (stretch - 1.0), 9)
    txt += OUTPUT + "*END STEP\n"
    write(case, txt)


def rotation(axis, angle):
    a = [v / math.sqrt(sum(w * w for w in axis)) for v in axis]
    c, s = math.cos(angle), math.sin(angle)
    K = [[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]]
    R = [[(1 if i == j else 0) * c + s * K[i][j] + (1 - c) * a[i] * a[j] for j in range(3)]
         for i in range(3)]
    return R


def matmul(A, B):
    return [[sum(A[i][k] * B[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


# rigid rotation (40 deg about (1,2,3)) times a general stretch not aligned with K = z
F_ROT = matmul(rotation((1.0, 2.0, 3.0), math.radians(40.0)),
               [[0.85, 0.04, 0.02], [0.04, 1.10, -0.03], [0.02, -0.03, 0.92]])


def rotated(case, mode, b, title):
    """Single C3D8, every node prescribed: u = (F - I) X, ramped linearly in 10 increments."""
    mesh, nodes = block(1, "C3D8")
    name = matname(mode, b)
    txt = header(title) + mesh + material(name, b)
    txt += "*SOLID SECTION, ELSET=EALL, MATERIAL=%s\n" % name
    txt += "*STEP, NLGEOM, INC=1000\n*STATIC\n0.1, 1.0, 1e-5, 0.1\n" + CONTROLS + "*BOUNDARY\n"
    for nid, x, y, z in nodes:
        X = (x, y, z)
        for i in range(3):
            u = sum(F_ROT[i][j] * X[j] for j in range(3)) - X[i]
            txt += "%d, %d, %d, %r\n" % (nid, i + 1, i + 1, u)
    txt += OUTPUT + "*END STEP\n"
    write(case, txt)


# UMATHT constants (umat/umatht.c): perm_model (1 Holmes-Mow, 2 fibre-directed), k0R, M, kappa
# (Holmes 1986, umat/MODEL.md 4), depth_k = 0, z_tol.  k0R = 1e-3 mm^4/(N s) = 1e3 um^4/(uN s).
K0R_DECK = 1e-3 * 1e6
def thermal_props(model):
    return [{"hm": 1, "fibre": 2}[model], K0R_DECK, 4.638, 0.0848, 0, 1e-10]


P_IN = 0.1      # MPa: pore pressure on the inflow face (0 on the outflow face)
DARCY_OUT = ("*NODE FILE, DOUBLE\nNT, RFL\n*EL FILE, DOUBLE\nHFL, SDV\n")


def darcy(case, n, etype, model, b, flow, title):
    """Step 1: unconfined compression along z (= K) to stretch 0.8, as the compression decks.
    Step 2: steady Darcy flow (*HEAT TRANSFER, p = temperature) with p = P_IN on the face
    flow = 0 and 0 on the face flow = SIZE (flow 2 = z: along K, 0 = x: across K); the other
    faces are impermeable.  In this homogeneous state the steady p is linear and the flux is
    -K Grad p exactly."""
    ax = "XYZ"[flow]
    mesh, _ = block(n, etype, ("N%s1" % ax,) if ax != "Z" else ())
    name = matname("TL", b)
    txt = header(title) + mesh + material(name, b, thermal_props(model))
    txt += "*SOLID SECTION, ELSET=EALL, MATERIAL=%s\n" % name
    txt += "*INITIAL CONDITIONS, TYPE=TEMPERATURE\nNALL, 0.0\n"
    txt += "*BOUNDARY\nNX0, 1, 1\nNY0, 2, 2\nNZ0, 3, 3\n"
    txt += "*STEP, NLGEOM, INC=1000\n*STATIC\n0.1, 1.0, 1e-5, 0.1\n" + CONTROLS
    txt += "*BOUNDARY\nNZ1, 3, 3, %r\n" % round(SIZE * (0.8 - 1.0), 9)
    txt += OUTPUT + "*END STEP\n"
    txt += "*STEP\n*HEAT TRANSFER, STEADY STATE\n1.0, 1.0\n"
    txt += "*BOUNDARY\nN%s0, 11, 11, %r\nN%s1, 11, 11, 0.0\n" % (ax, P_IN, ax)
    txt += DARCY_OUT + "*END STEP\n"
    write(case, txt)


# pressure gradient of the rotated Darcy case, MPa/um: general, not along any axis
G_ROT = (0.3e-4, -0.5e-4, 1.0e-4)


def darcy_rotated(case, model, b, title, mode="TL"):
    """Step 1: the rotated deck's motion (every node prescribed, F = R U).  Step 2: p = G.X
    prescribed at every node: a full permeability tensor on a general gradient; the reactions
    of the three faces X_a = max give all three flux components."""
    mesh, nodes = block(1, "C3D8")
    name = matname(mode, b)
    txt = header(title) + mesh + material(name, b, thermal_props(model))
    txt += "*SOLID SECTION, ELSET=EALL, MATERIAL=%s\n" % name
    txt += "*INITIAL CONDITIONS, TYPE=TEMPERATURE\nNALL, 0.0\n"
    txt += "*STEP, NLGEOM, INC=1000\n*STATIC\n0.1, 1.0, 1e-5, 0.1\n" + CONTROLS + "*BOUNDARY\n"
    for nid, x, y, z in nodes:
        X = (x, y, z)
        for i in range(3):
            u = sum(F_ROT[i][j] * X[j] for j in range(3)) - X[i]
            txt += "%d, %d, %d, %r\n" % (nid, i + 1, i + 1, u)
    txt += OUTPUT + "*END STEP\n"
    txt += "*STEP\n*HEAT TRANSFER, STEADY STATE\n1.0, 1.0\n*BOUNDARY\n"
    for nid, x, y, z in nodes:
        txt += "%d, 11, 11, %r\n" % (nid, sum(g * c for g, c in zip(G_ROT, (x, y, z))))
    txt += DARCY_OUT + "*END STEP\n"
    write(case, txt)


# ------------------------------------------------------------------ transient biphasic
# Terzaghi consolidation column for ccx_biphasic (biphasic.c): laterally confined, base fixed
# and impermeable, top drained (p = 0) and loaded at t = 0 by a step pressure SIGMA0.
# drained confined modulus of the deck material at the reference state, compression side
# (printed by ccx_terzaghi from cart_point); the fixed-stress storage is BETA_H / H: the
# modal analysis of ccx's staggered iteration in README gives a contraction of 0.69 per
# iteration for every mode at BETA_H = 6 (it diverges below BETA_H = 1.62).  ALPHA=-0.3 (HHT
# damping) in the transient steps: the mechanics are dynamic there, and with a tiny density
# the undamped trapezoidal rule's velocity predictor overshoots (a 15 % strain case diverged
# at t = 850 s with ALPHA=0 and ran to 1200 s with -0.3; the 0.5 % results agree to 6 digits).
# Not for the Terzaghi step load: CalculiX's HHT residual (1 + alpha) R_n+1 - alpha R_n then
# leaves alpha / (1 + alpha) of the load unbalanced in increment 1 (measured: 9.6e-2 error).
H_CONF, UNC_HA, BETA_H = 2.25564, 0.5, 6.0
COL_L, COL_W = 1000.0, 1000.0    # um: height, width of the section (wide: see README, floors)
SIGMA0 = 2e-4                    # MPa: small, so that the material stays linear (strain 1e-4)
NPT = {"C3D8": 8, "C3D20R": 8, "C3D20": 27}


def sdv_init(nelem, etype, beta):
    """beta as SDV 3 of the initial state of every point (biphasic.c moves it to SDV 25
    before umat_ overwrites SDV 3 with J).  CalculiX 2.20 reads only the first line (6
    SDVs) of *INITIAL CONDITIONS, TYPE=SOLUTION reliably: after the first value of a
    continuation line it returns from the card (initialconditionss.f, a return outside its
    if), so each point gets its own card with 6 values."""
    out = []
    for e in range(1, nelem + 1):
        for ip in range(1, NPT[etype] + 1):
            out.append("*INITIAL CONDITIONS, TYPE=SOLUTION\n%d, %d, 0.0, 0.0, %r, 0.0, 0.0, 0.0"
                       % (e, ip, float(beta)))
    return "\n".join(out) + "\n"


def terzaghi(case, n, etype, dt, period, steady, beta=0.0, title="", outdir=None, b=5,
             iters=16):
    """A column of n elements.  steady: *COUPLED TEMPERATURE-DISPLACEMENT, STEADY STATE (static
    mechanics, no capacity; the time increment still drives the body flux -dJ/dt); else the
    transient procedure with a tiny density (its mechanics are dynamic) and the capacity
    beta = density x specific heat (the fixed-stress storage, cancelled in dflux_)."""
    mesh, _ = block(1, etype, ("NX1", "NY1"), dims=(1, 1, n), size=(COL_W, COL_W, COL_L))
    name = matname("TL", b)
    perm = [0, K0R_DECK, 4.638, 0.0848, 0, 1e-10]     # constant k: Terzaghi's linear problem
    txt = header(title) + mesh
    txt += "*ELSET, ELSET=ETOP\n%d\n" % n
    txt += material(name, b, perm).replace("*DEPVAR\n23\n", "*DEPVAR\n25\n")
    rho = 1e-15                                        # uN s^2/um^4 (water: 1e-15)
    if not steady:
        txt += "*DENSITY\n%r\n*SPECIFIC HEAT\n%r\n" % (rho, max(beta, 1e-30) / rho)
    txt += "*SOLID SECTION, ELSET=EALL, MATERIAL=%s\n" % name
    txt += "*INITIAL CONDITIONS, TYPE=TEMPERATURE\nNALL, 0.0\n" + sdv_init(n, etype, beta)
    txt += "*AMPLITUDE, NAME=STEPLOAD\n0.0, 1.0, 1e9, 1.0\n"
    txt += "*BOUNDARY\nNX0, 1, 1\nNX1, 1, 1\nNY0, 2, 2\nNY1, 2, 2\nNZ0, 3, 3\nNZ1, 11, 11, 0.0\n"
    txt += "*STEP, NLGEOM, INC=100000\n*COUPLED TEMPERATURE-DISPLACEMENT%s, DIRECT\n%r, %r\n" % (
        ", STEADY STATE" if steady else ", ALPHA=0", dt, period)
    txt += "*CONTROLS, PARAMETERS=TIME INCREMENTATION\n%d, %d, 9, 200, 10, 4, 12, 5\n" % (
        iters, iters + 4)
    txt += CONTROLS
    txt += "*DLOAD, AMPLITUDE=STEPLOAD\nETOP, P2, %r\n" % SIGMA0
    txt += "*DFLUX\nEALL, BFNU, 1.0\n"
    txt += "*NODE FILE, DOUBLE\nU, NT\n*EL FILE, DOUBLE\nSDV\n"
    txt += "*END STEP\n"
    path = os.path.join(outdir or OUT, case + ".inp")
    with open(path, "w") as f:
        f.write(txt)


def sector_mesh(nr, a, h, dtheta, grade=1.0, nz=1, ratio=None, etype="C3D20R", linear_p=False):
    """C3D20R (or C3D20) mesh of the cylinder sector 0 <= r <= a, 0 <= theta <= dtheta
    (degrees), 0 <= z <= h: nr elements in r, one in theta, nz in z.  Radial sizes shrink
    toward r = a (the drained edge) geometrically, by grade per element, or with ratio given
    so that size(first) / size(last) = ratio, as reference_fe's grade_r (mesh.c).  The
    elements at the axis are collapsed bricks (their r = 0 face is one line).  Node sets
    NAXIS (r = 0), NEDGE (r = a), NBOT, NTOP, NTH0 / NTH1 (the planes theta = 0, dtheta
    without the axis).  linear_p: *EQUATION cards that tie the pressure (dof 11) of every
    mid-side node to the mean of its edge's corners, except on the drained edge r = a: a
    trilinear pressure on the quadratic displacement, the Taylor-Hood pair of reference_fe
    (equal-order pressure is not inf-sup stable)."""
    if ratio is not None:
        grade = (1.0 / ratio) ** (1.0 / (nr - 1)) if nr > 1 else 1.0
    w = [grade ** i for i in range(nr)]
    rs = [0.0]
    for wi in w:
        rs.append(rs[-1] + a * wi / sum(w))
    rs[-1] = a
    rl = []
    for i in range(nr):
        rl += [rs[i], 0.5 * (rs[i] + rs[i + 1])]
    rl.append(a)
    th = [math.radians(dtheta) * j / 2 for j in range(3)]
    zl = [h * k / (2 * nz) for k in range(2 * nz + 1)]
    nid, nodes, where = {}, [], {}
    for k in range(len(zl)):
        for j in range(3):
            for i in range(len(rl)):
                if (i % 2) + (j % 2) + (k % 2) > 1:
                    continue                      # not a node of a 20-node brick
                key = (0, 0, k) if i == 0 else (i, j, k)
                if key not in nid:
                    nid[key] = len(nodes) + 1
                    x, y = rl[i] * math.cos(th[j]), rl[i] * math.sin(th[j])
                    nodes.append((nid[key], x, y, zl[k]))
                    where[nid[key]] = (i, j, k)
                nid[(i, j, k)] = nid[key]
    lines = ["*NODE, NSET=NALL"] + ["%d, %r, %r, %r" % t for t in nodes]
    lines.append("*ELEMENT, TYPE=%s, ELSET=EALL" % etype)
    corner = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]
    mids = [(1, 0, 0), (2, 1, 0), (1, 2, 0), (0, 1, 0), (1, 0, 2), (2, 1, 2), (1, 2, 2), (0, 1, 2),
            (0, 0, 1), (2, 0, 1), (2, 2, 1), (0, 2, 1)]
    e = 0
    top = []
    for ez in range(nz):
        for er in range(nr):
            conn = [nid[(2 * er + 2 * u, 2 * v, 2 * ez + 2 * q)] for u, v, q in corner]
            conn += [nid[(2 * er + u, v, 2 * ez + q)] for u, v, q in mids]
            e += 1
            rows = [conn[r:r + 15] for r in range(0, 20, 15)]
            lines.append("%d, " % e + ",\n".join(", ".join(str(c) for c in r) for r in rows))
            if ez == nz - 1:
                top.append(e)
    last = len(zl) - 1
    sets = {"NAXIS": lambda i, j, k: i == 0, "NEDGE": lambda i, j, k: i == len(rl) - 1,
            "NBOT": lambda i, j, k: k == 0, "NTOP": lambda i, j, k: k == last,
            "NTH0": lambda i, j, k: j == 0 and i > 0, "NTH1": lambda i, j, k: j == 2 and i > 0}
    for name, f in sets.items():
        ids = [n for n in sorted(where) if f(*where[n])]
        lines.append("*NSET, NSET=%s" % name)
        lines += [", ".join(str(i) for i in ids[r:r + 16]) for r in range(0, len(ids), 16)]
    if linear_p:
        for n in sorted(where):
            i, j, k = where[n]
            odd = [d for d, v in enumerate((i, j, k)) if v % 2]
            if len(odd) != 1 or i == len(rl) - 1:
                continue                      # a corner, or on the drained edge (p = 0)
            lo_, hi_ = [list((i, j, k)) for _ in range(2)]
            lo_[odd[0]] -= 1
            hi_[odd[0]] += 1
            a_, b_ = nid[tuple(lo_)], nid[tuple(hi_)]
            lines.append("*EQUATION\n3\n%d, 11, 1.0, %d, 11, -0.5, %d, 11, -0.5" % (n, a_, b_))
    return "\n".join(lines) + "\n", e


# Armstrong, Lai & Mow (1984) frictionless unconfined compression, as analytic_biphasic's
# defaults: radius 1.5 mm, height 1 mm, 0.5 % strain in a 30 s ramp, held to 1200 s; the
# material is the thesis matrix without fibres (PROPS(19) = 0): at small strain a linear
# isotropic solid with H_A = 0.5 MPa, nu = 0.1 (measured with cart_point, README).
UNC_A, UNC_H, UNC_STRAIN, UNC_RAMP = 1500.0, 1000.0, 0.005, 30.0
UNC_STEPS = ((30.0, 1.0), (100.0, 5.0), (400.0, 20.0), (1200.0, 50.0))   # (end s, dt s)


UNC_SECTOR = 10.0     # degrees: the sector modelled (axisymmetric CAX8 fails, see README)


def unconfined(case, nr, beta, title, grade=0.9, steps=UNC_STEPS, outdir=None):
    """A 10 degree sector of the cylinder in C3D20R, displacements in cylindrical axes
    (*TRANSFORM): no hoop displacement on the two cut planes, base and top frictionless (u_z
    given, u_r free), top impermeable and displaced by -strain h in a linear ramp, then held;
    lateral surface free draining (p = 0) and traction free.  The transient coupled procedure
    with the capacity beta (fixed-stress storage, cancelled in dflux_), in DIRECT steps."""
    mesh, ne = sector_mesh(nr, UNC_A, UNC_H, UNC_SECTOR, grade)
    b = 0
    name = "ABAQUSCART_TL_ISO"
    perm = [0, K0R_DECK, 4.638, 0.0848, 0, 1e-10]
    p = list(PROPS)
    p[11], p[18] = 0.0, 0.0                            # b = 0, fibres off: isotropic matrix
    vals = [repr(float(v)) for v in p]
    rows = [", ".join(vals[i:i + 8]) for i in range(0, 21, 8)]
    txt = header(title) + mesh
    txt += "*MATERIAL, NAME=%s\n*USER MATERIAL, CONSTANTS=21\n%s\n" % (name, "\n".join(rows))
    txt += "*USER MATERIAL, TYPE=THERMAL, CONSTANTS=6\n%s\n" % ", ".join(repr(float(v)) for v in perm)
    txt += "*DEPVAR\n25\n"
    rho = 1e-15
    txt += "*DENSITY\n%r\n*SPECIFIC HEAT\n%r\n" % (rho, beta / rho)
    txt += "*SOLID SECTION, ELSET=EALL, MATERIAL=%s\n" % name
    txt += "*INITIAL CONDITIONS, TYPE=TEMPERATURE\nNALL, 0.0\n" + sdv_init(ne, "C3D20R", beta)
    txt += "*AMPLITUDE, NAME=RAMPHOLD, TIME=TOTAL TIME\n0.0, 0.0, %r, 1.0, 1e9, 1.0\n" % UNC_RAMP
    txt += "*NSET, NSET=NCUT\nNTH0, NTH1\n*TRANSFORM, NSET=NCUT, TYPE=C\n0., 0., 0., 0., 0., 1.\n"
    txt += "*BOUNDARY\nNAXIS, 1, 2\nNCUT, 2, 2\nNBOT, 3, 3\nNEDGE, 11, 11, 0.0\n"
    t0 = 0.0
    for k, (t1, dt) in enumerate(steps):
        txt += "*STEP, NLGEOM, INC=100000\n*COUPLED TEMPERATURE-DISPLACEMENT, ALPHA=-0.3, DIRECT\n"
        txt += "%r, %r\n" % (dt, t1 - t0)
        txt += "*CONTROLS, PARAMETERS=TIME INCREMENTATION\n100, 104, 9, 200, 10, 4, 12, 5\n"
        txt += CONTROLS
        txt += "*BOUNDARY, AMPLITUDE=RAMPHOLD\nNTOP, 3, 3, %r\n" % (-UNC_STRAIN * UNC_H)
        if k == 0:
            txt += "*DFLUX\nEALL, BFNU, 1.0\n"
        txt += "*NODE FILE, DOUBLE\nU, RF, NT\n*EL FILE, DOUBLE\nSDV\n*END STEP\n"
        t0 = t1
    path = os.path.join(outdir or OUT, case + ".inp")
    with open(path, "w") as f:
        f.write(txt)


# Issue 6 part 2: the drained thesis cylinder (examples/thesis_unconfined.ini with the fluid
# off) against reference_fe on the same mesh density: its 12 x 8 elements (grade_r = 3) as a
# 5 degree sector of C3D20 (3 x 3 Gauss points in the r-z plane, as reference_fe's Q8).  The
# block = build/bin/ccx_props examples/thesis_unconfined.ini --depth-axis 3 --length-scale 1000
# --thickness 1 (checked by compare_drained.py).
THESIS_PROPS = [0.5, 0.1, 1.0, 10.0, 0.3, 0.0, 0.6, 2.0,
                0.5, 0.044333333333333336, 0.15566666666666668, 8.0, 0.0, 0.0, 0.0, 3.0,
                0.0, 1000.0, 2.0, 7.0, 1e-06]
DRAINED_SECTOR = 5.0


def drained_thesis(case, nr, nz, ratio, etype, title, strain=0.15, incs=10):
    """Base bonded (u = 0), platen frictionless (u_z = -strain h), lateral free; *STATIC with
    NLGEOM in incs increments (drained: no fluid, no UMATHT)."""
    mesh, ne = sector_mesh(nr, UNC_A, UNC_H, DRAINED_SECTOR, nz=nz, ratio=ratio, etype=etype)
    name = "ABAQUSCART_TL_THESIS"
    vals = [repr(float(v)) for v in THESIS_PROPS]
    rows = [", ".join(vals[i:i + 8]) for i in range(0, 21, 8)]
    txt = header(title) + mesh
    txt += "*MATERIAL, NAME=%s\n*USER MATERIAL, CONSTANTS=21\n%s\n*DEPVAR\n16\n" % (
        name, "\n".join(rows))
    txt += "*SOLID SECTION, ELSET=EALL, MATERIAL=%s\n" % name
    txt += "*NSET, NSET=NCUT\nNTH0, NTH1\n*TRANSFORM, NSET=NCUT, TYPE=C\n0., 0., 0., 0., 0., 1.\n"
    txt += "*BOUNDARY\nNAXIS, 1, 2\nNCUT, 2, 2\nNBOT, 1, 3\n"
    txt += "*STEP, NLGEOM, INC=1000\n*STATIC\n%r, 1.0, 1e-5, %r\n" % (1.0 / incs, 1.0 / incs)
    txt += CONTROLS
    txt += "*BOUNDARY\nNTOP, 3, 3, %r\n" % (-strain * UNC_H)
    txt += "*NODE FILE, DOUBLE\nU, RF\n*END STEP\n"
    write(case, txt)


def thesis_transient(case, nr, nz, ratio, etype, title, steps=UNC_STEPS, outdir=None,
                     linear_p=True, beta_h=BETA_H):
    """The thesis scene (examples/thesis_unconfined.ini) in ccx_biphasic: the drained deck's
    sector, mesh and supports, base impermeable, lateral surface drained, platen frictionless
    and impermeable, 15 % in a 30 s ramp then held; the full material with the fibre-directed,
    depth-dependent permeability (UMATHT constants of ccx_props)."""
    mesh, ne = sector_mesh(nr, UNC_A, UNC_H, DRAINED_SECTOR, nz=nz, ratio=ratio, etype=etype,
                           linear_p=linear_p)
    name = "ABAQUSCART_TL_THESIS"
    vals = [repr(float(v)) for v in THESIS_PROPS]
    rows = [", ".join(vals[i:i + 8]) for i in range(0, 21, 8)]
    perm = [2, K0R_DECK, 4.638, 0.0848, 1, 1e-6]
    beta = beta_h / H_CONF
    rho = 1e-15
    txt = header(title) + mesh
    txt += "*MATERIAL, NAME=%s\n*USER MATERIAL, CONSTANTS=21\n%s\n" % (name, "\n".join(rows))
    txt += "*USER MATERIAL, TYPE=THERMAL, CONSTANTS=6\n%s\n*DEPVAR\n25\n" % ", ".join(
        repr(float(v)) for v in perm)
    txt += "*DENSITY\n%r\n*SPECIFIC HEAT\n%r\n" % (rho, beta / rho)
    txt += "*SOLID SECTION, ELSET=EALL, MATERIAL=%s\n" % name
    txt += "*INITIAL CONDITIONS, TYPE=TEMPERATURE\nNALL, 0.0\n" + sdv_init(ne, etype, beta)
    txt += "*AMPLITUDE, NAME=RAMPHOLD, TIME=TOTAL TIME\n0.0, 0.0, %r, 1.0, 1e9, 1.0\n" % UNC_RAMP
    txt += "*NSET, NSET=NCUT\nNTH0, NTH1\n*TRANSFORM, NSET=NCUT, TYPE=C\n0., 0., 0., 0., 0., 1.\n"
    txt += "*BOUNDARY\nNAXIS, 1, 2\nNCUT, 2, 2\nNBOT, 1, 3\nNEDGE, 11, 11, 0.0\n"
    t0 = 0.0
    for k, (t1, dt) in enumerate(steps):
        txt += "*STEP, NLGEOM, INC=100000\n*COUPLED TEMPERATURE-DISPLACEMENT, ALPHA=-0.3, DIRECT\n"
        txt += "%r, %r\n" % (dt, t1 - t0)
        txt += "*CONTROLS, PARAMETERS=TIME INCREMENTATION\n100, 104, 9, 200, 10, 4, 12, 5\n"
        txt += CONTROLS
        txt += "*BOUNDARY, AMPLITUDE=RAMPHOLD\nNTOP, 3, 3, %r\n" % (-0.15 * UNC_H)
        if k == 0:
            txt += "*DFLUX\nEALL, BFNU, 1.0\n"
        txt += "*NODE FILE, DOUBLE\nU, RF, NT\n*END STEP\n"
        t0 = t1
    path = os.path.join(outdir or OUT, case + ".inp")
    with open(path, "w") as f:
        f.write(txt)


def write(case, txt):
    os.makedirs(OUT, exist_ok=True)
    with open(os.path.join(OUT, case + ".inp"), "w") as f:
        f.write(txt)


def main():
    for mode in ("TL", "NL"):
        m = mode.lower()
        uniaxial("tension_b5_c3d8_" + m, 1, "C3D8", mode, 5, 1.2,
                 "uniaxial tension to stretch 1.2 along K, b = 5, single C3D8, mode CART_" + mode)
        uniaxial("compression_bm5_c3d8_" + m, 1, "C3D8", mode, -5, 0.8,
                 "unconfined drained compression to stretch 0.8 along K, b = -5, single C3D8, "
                 "mode CART_" + mode)
        rotated("rotated_b5_c3d8_" + m, mode, 5,
                "rigid rotation 40 deg about (1,2,3) times a general stretch, b = 5, single C3D8, "
                "all nodes prescribed, mode CART_" + mode)
    rotated("rotated_b5_c3d8_abq_in_nl", "ABQ", 5,
            "CONTROL (must fail): the Abaqus convention (Cauchy + Jaumann) in an ABAQUSNL "
            "material, rotated case")
    uniaxial("tension_b5_block_c3d20_tl", 2, "C3D20", "TL", 5, 1.2,
             "uniaxial tension to stretch 1.2, b = 5, block of 2x2x2 C3D20, mode CART_TL")
    uniaxial("compression_bm5_block_c3d8_nl", 4, "C3D8", "NL", -5, 0.8,
             "unconfined drained compression to stretch 0.8, b = -5, block of 4x4x4 C3D8, "
             "mode CART_NL")
    # phase 2: Darcy flow through the pre-compressed sample (UMATHT permeability)
    for model, n, etype in (("hm", 3, "C3D8"), ("fibre", 2, "C3D20")):
        for b in (5, -5):
            for flow, where in ((2, "along"), (0, "across")):
                tag = ("b%d" % b) if b > 0 else ("bm%d" % -b)
                darcy("darcy_%s_%s_%s_%s" % (model, tag, where, etype.lower()), n, etype, model,
                      b, flow, "Darcy flow %s K (fibre axis z) after unconfined compression to "
                      "stretch 0.8, %s permeability, b = %d, %dx%dx%d %s, mode CART_TL"
                      % (where, {"hm": "Holmes-Mow", "fibre": "fibre-directed"}[model], b, n, n,
                         n, etype))
    darcy_rotated("darcy_fibre_b5_rotated_c3d8", "fibre", 5,
                  "Darcy flow, general gradient, after a rigid rotation times a general stretch, "
                  "fibre-directed permeability, b = 5, single C3D8, mode CART_TL")
    # phase 3: the transient biphasic problem through ccx_biphasic (README, "The transient
    # biphasic problem"): the Terzaghi column with the stabilised coupling, the same without
    # it (must fail), and the Armstrong unconfined compression study
    tc = COL_L ** 2 / (H_CONF * K0R_DECK)
    terzaghi("terzaghi_c3d20r", 10, "C3D20R", 0.05 * tc, 0.3 * tc, False, BETA_H / H_CONF,
             "Terzaghi consolidation, 10 C3D20R, transient coupled procedure, fixed-stress "
             "storage beta = %g / H cancelled in dflux_, dt = 0.05 T_c" % BETA_H, iters=100)
    terzaghi("terzaghi_c3d20r_plain", 10, "C3D20R", 0.05 * tc, 0.3 * tc, True, 0.0,
             "CONTROL (must fail): Terzaghi as terzaghi_c3d20r with CalculiX's plain staggered "
             "coupling (steady-state procedure, no storage)", iters=16)
    unconfined("unconfined_sector_c3d20r", 12, BETA_H / UNC_HA,
               "Armstrong et al. (1984) unconfined compression, 10 degree sector, 12 C3D20R, "
               "beta = %g / H_A" % BETA_H)
    drained_thesis("thesis_drained_sector_c3d20", 12, 8, 3.0, "C3D20",
                   "drained thesis cylinder (issue 6 part 2): base bonded, 15 %, 12 x 8 C3D20 "
                   "in a 5 degree sector (reference_fe's 12 x 8 Q8 mesh, grade_r = 3)")
    darcy_rotated("darcy_fibre_b5_rotated_c3d8_abq", "fibre", 5,
                  "CONTROL (must fail): as darcy_fibre_b5_rotated_c3d8 with the Abaqus convention "
                  "(material name without CART_TL): umatht_ returns -k grad p", mode="ABQTL")


if __name__ == "__main__":
    main()
