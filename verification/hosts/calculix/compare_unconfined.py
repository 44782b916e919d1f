#!/usr/bin/python3
"""compare_unconfined.py CCX_HISTORY.csv ANALYTIC.csv SECTOR_DEG [--tol T] [--plot PNG]

Compares CalculiX's unconfined compression (ccx_history output of decks/unconfined_*.inp: time,
summed RF_z on the top face of the sector in uN, top displacement in um, mean pore pressure on
the axis in MPa) with analytic_biphasic's Armstrong, Lai & Mow (1984) series (time_s, strain,
force_N, stress_MPa, pressure_MPa).  The sector's force is scaled to the whole cylinder
(360 / SECTOR_DEG) and to N.  Errors: force relative to the analytic peak force, axis pressure
relative to the analytic peak pressure, each the largest over the stored times; also the force
at the end of the ramp and at the last time.  One PASS/FAIL line; exit status 1 on a miss.
"""
import sys

from ccx_csv import options, rows


def read(path):
    return rows(path)[1]


def main(argv):
    if len(argv) < 4 or "--help" in argv:
        print(__doc__)
        return 0 if "--help" in argv else 2
    opt = options(argv, "compare_unconfined.py", 0.02, plot=True)
    if opt is None:
        return 2
    tol, plot = opt
    ccx = read(argv[1])
    ana = {round(r[0], 6): r for r in read(argv[2])}
    scale = 360.0 / float(argv[3]) * 1e-6       # sector -> cylinder, uN -> N
    fpk = max(r[2] for r in ana.values())
    ppk = max(r[4] for r in ana.values())
    ef = ep = 0.0
    tf = tp = None
    table = []
    for t, rf, _, p in ccx:
        a = ana.get(round(t, 6))
        if a is None:
            print("compare_unconfined.py: no analytic row at t = %g s (run analytic_biphasic "
                  "with --dt 1)" % t, file=sys.stderr)
            return 2
        force = -rf * scale
        table.append((t, force, a[2], p, a[4]))
        if abs(force - a[2]) / fpk > ef:
            ef, tf = abs(force - a[2]) / fpk, t
        if abs(p - a[4]) / ppk > ep:
            ep, tp = abs(p - a[4]) / ppk, t
    ramp = max((r for r in table if r[0] <= 30.0 + 1e-9), key=lambda r: r[0])
    last = table[-1]
    ok = ef <= tol and ep <= tol
    print("%s unconfined compression vs Armstrong et al. (1984): force error %.2e of the peak "
          "(at t = %g s), axis pressure error %.2e of the peak (at t = %g s); force at t = %g s "
          "%.6g N (series %.6g N), at t = %g s %.6g N (series %.6g N); %d times (tol %.0e)"
          % ("PASS" if ok else "FAIL", ef, tf, ep, tp, ramp[0], ramp[1], ramp[2], last[0],
             last[1], last[2], len(table), tol))
    if plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        ts = sorted(ana)
        fig, ax = plt.subplots(1, 2, figsize=(10, 4))
        ax[0].plot(ts, [ana[t][2] for t in ts], "k-", label="Armstrong et al. 1984 (series)")
        ax[0].plot([r[0] for r in table], [r[1] for r in table], "o", ms=3,
                   label="CalculiX + libcartumat (ccx_biphasic)")
        ax[0].set_xlabel("time (s)")
        ax[0].set_ylabel("reaction force (N)")
        ax[0].legend()
        ax[1].plot(ts, [ana[t][4] for t in ts], "k-")
        ax[1].plot([r[0] for r in table], [r[3] for r in table], "o", ms=3)
        ax[1].set_xlabel("time (s)")
        ax[1].set_ylabel("pore pressure on the axis (MPa)")
        fig.tight_layout()
        fig.savefig(plot, dpi=120)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
