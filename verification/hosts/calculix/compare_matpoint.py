#!/usr/bin/python3
"""compare_matpoint.py CCX_CSV MATPOINT_CSV [TOL]: the axial nominal stress of a CalculiX
uniaxial run (column "P_axial_ccx (MPa)" of ccx_compare --csv: summed axial reaction / A0)
against the material-point driver (column P_load_MPa of `matpoint --path uniaxial`) at the same
axial stretch.  Prints one line; exit status 1 if the largest relative difference exceeds TOL
(default 1e-8) or if a CalculiX increment has no matpoint row at its stretch."""
import csv
import sys


def main():
    if len(sys.argv) not in (3, 4) or sys.argv[1] in ("-h", "--help"):
        print(__doc__)
        return 2
    tol = float(sys.argv[3]) if len(sys.argv) == 4 else 1e-8
    with open(sys.argv[1]) as f:
        ccx = list(csv.DictReader(f))
    with open(sys.argv[2]) as f:
        mp = list(csv.DictReader(f))
    axis = None
    for a in ("F11", "F22", "F33"):
        if any(abs(float(r[a]) - 1.0) > 1e-9 for r in mp):
            axis = a
    worst, n = 0.0, 0
    for r in ccx:
        lam = float(r[axis + " (-)"])
        P = float(r["P_axial_ccx (MPa)"])
        match = [m for m in mp if abs(float(m[axis]) - lam) <= 1e-9 * lam]
        if not match:
            print("FAIL matpoint: no matpoint row at stretch %.12g" % lam)
            return 1
        Pm = float(match[0]["P_load_MPa"])
        worst = max(worst, abs(P - Pm) / abs(Pm))
        n += 1
    ok = n > 0 and worst <= tol
    print("%s matpoint: uniaxial nominal stress, %d stretches, max rel. difference %.2e (tol %.0e)"
          % ("PASS" if ok else "FAIL", n, worst, tol))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
