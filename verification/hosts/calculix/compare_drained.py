#!/usr/bin/python3
"""compare_drained.py CCX_HISTORY.csv REFERENCE_SERIES.csv SECTOR_DEG [--tol T]

The drained thesis cylinder in CalculiX (ccx_history --zones 0,500,900,1000 of
decks/thesis_drained_sector_c3d20.inp: time, summed RF_z on the sector's top face in uN, top
displacement in um, -, deep / middle / superficial axial strains on the axis) against
reference_fe's drained run of the same scene (series.csv: time_s, platen_mm, force_N, ...,
strain_deep, strain_middle, strain_superficial).  Compared at the end of the ramp (ccx: the
last increment; reference: the first row at the final platen displacement): the force (sector
scaled by 360 / SECTOR_DEG, uN -> N) and the three zonal strains, relative differences.  Also
at every ccx increment whose platen displacement the reference stored.  One PASS/FAIL line;
exit status 1 when a difference exceeds --tol (default 5e-3, issue 6's 0.5 %).
"""
import sys

from ccx_csv import options, rows


def main(argv):
    if len(argv) < 4 or "--help" in argv:
        print(__doc__)
        return 0 if "--help" in argv else 2
    opt = options(argv, "compare_drained.py", 5e-3)
    if opt is None:
        return 2
    tol = opt[0]
    _, ccx = rows(argv[1])
    head, ref = rows(argv[2])
    col = {name: i for i, name in enumerate(head)}
    for key in ("platen_mm", "force_N", "strain_deep_mm_per_mm", "strain_middle_mm_per_mm",
                "strain_superficial_mm_per_mm"):
        if key not in col:
            print("compare_drained.py: %s: no column %s" % (argv[2], key), file=sys.stderr)
            return 2
    scale = 360.0 / float(argv[3]) * 1e-6
    by_u = {}
    for r in ref:
        by_u.setdefault(round(r[col["platen_mm"]], 9), r)
    worst = 0.0
    matched = 0
    for c in ccx:
        u_mm = round(c[2] * 1e-3, 9)          # um -> mm
        r = by_u.get(u_mm)
        if r is None:
            continue
        matched += 1
        worst = max(worst, abs(-c[1] * scale - r[col["force_N"]]) / abs(r[col["force_N"]]))
    c, r = ccx[-1], by_u.get(round(ccx[-1][2] * 1e-3, 9))
    if r is None:
        print("compare_drained.py: the reference has no row at platen %g mm" % (c[2] * 1e-3),
              file=sys.stderr)
        return 2
    force = -c[1] * scale
    pairs = [("force", force, r[col["force_N"]]),
             ("deep", c[4], r[col["strain_deep_mm_per_mm"]]),
             ("middle", c[5], r[col["strain_middle_mm_per_mm"]]),
             ("superficial", c[6], r[col["strain_superficial_mm_per_mm"]])]
    diffs = [(n, a, b, abs(a - b) / abs(b)) for n, a, b in pairs]
    ok = all(d[3] <= tol for d in diffs) and worst <= tol
    print("%s drained thesis cylinder at platen %g mm vs reference_fe: %s; force over %d "
          "common load steps %.1e (tol %.0e)"
          % ("PASS" if ok else "FAIL", c[2] * 1e-3,
             ", ".join("%s %.10g vs %.10g (%.1e)" % d for d in diffs), matched, worst, tol))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
