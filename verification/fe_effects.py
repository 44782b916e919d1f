#!/usr/bin/python3
"""fe_effects.py: what each effect costs and what it changes (make bench-effects).

    fe_effects.py --reference-fe build/bin/reference_fe [--repeat 2] [--out out/bench/effects.md]

The thesis scene (examples/thesis_unconfined.ini) with one effect switched off at a time: wall
time (best of --repeat runs), material CPU time (umat_ + permeability hook, summed over threads,
from the run's summary), peak force and force at 1200 s, and their change against all on.
Writes a markdown table (the README block `effects`, through verification/readme_block.py)."""
import argparse
import os
import re
import subprocess
import sys
import tempfile

SCENE = "examples/thesis_unconfined.ini"
CASES = [
    ("all on (thesis scene)", []),
    ("fibres = iso", ["material.fibres=iso"]),
    ("fibres = off", ["material.fibres=off"]),
    ("perm_model = holmes_mow", ["material.perm_model=holmes_mow"]),
    ("depth_k = off", ["material.depth_k=off"]),
    ("depth_b = off", ["material.depth_b=off"]),
    ("depth_comp = off", ["material.depth_comp=off"]),
    ("penalty = off", ["material.penalty=off"]),
    ("fluid = off (drained)", ["effects.fluid=off"]),
]


def run(exe, sets, out):
    cmd = [exe, SCENE, "--out", out, "--quiet"]
    for s in sets:
        cmd += ["--set", s]
    env = dict(os.environ, CARTUMAT_QUIET="1")
    r = subprocess.run(cmd, capture_output=True, text=True, env=env)
    if r.returncode != 0:
        sys.exit("fe_effects: %s failed (%d): %s" % (" ".join(cmd), r.returncode, r.stderr[-400:]))
    text = open(os.path.join(out, "summary.txt")).read()

    def num(pattern):
        m = re.search(pattern, text)
        if not m:
            sys.exit("fe_effects: no '%s' in %s/summary.txt" % (pattern, out))
        return float(m.group(1))

    wall = num(r"time:\s+([0-9.eE+-]+) s wall total")
    solid = num(r"solid \(umat_\) ([0-9.eE+-]+) s")
    perm = num(r"permeability ([0-9.eE+-]+) s")
    peak = num(r"peak force ([0-9.eE+-]+) N")
    final = num(r"final force ([0-9.eE+-]+) N")
    return wall, solid + perm, peak, final


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--reference-fe", default="build/bin/reference_fe")
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--out", default="out/bench/effects.md")
    a = ap.parse_args()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for name, sets in CASES:
            best = None
            for k in range(max(1, a.repeat)):
                r = run(a.reference_fe, sets, os.path.join(tmp, "r%d" % k))
                best = r if best is None or r[0] < best[0] else best
            rows.append((name, sets) + best)
            sys.stderr.write("fe_effects: %-26s wall %.3f s, material %.3f s\n" % (name, best[0], best[1]))
    load = os.getloadavg()[0]
    base = rows[0]
    L = ["_Load average %.2f at the end of the runs; wall = best of %d._" % (load, a.repeat), "",
         "| scene | wall s | material CPU s | peak force N | change | force at 1200 s N | change |",
         "|---|---|---|---|---|---|---|"]
    for name, sets, wall, mat, peak, final in rows:
        L.append("| %s | %.2f (%.2fx) | %.2f | %.4f | %+.1f %% | %.4f | %+.1f %% |" % (
            name, wall, wall / base[2], mat, peak, 100 * (peak / base[4] - 1), final,
            100 * (final / base[5] - 1)))
    os.makedirs(os.path.dirname(a.out) or ".", exist_ok=True)
    with open(a.out, "w") as f:
        f.write("\n".join(L) + "\n")
    print("\n".join(L))


if __name__ == "__main__":
    main()
