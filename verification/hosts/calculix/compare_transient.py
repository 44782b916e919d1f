#!/usr/bin/python3
"""compare_transient.py CCX_HISTORY.csv REFERENCE_SERIES.csv SECTOR_DEG [--tol T] [--plot PNG]

The transient thesis scene in ccx_biphasic (ccx_history --probe 500 --zones 0,500,900,1000 of
a thesis_transient deck: time, summed RF_z on the sector's top face in uN, top displacement in
um, mean axis pressure, pressure on the axis at xi = 0.5 in MPa, deep / middle / superficial
axial strains) against reference_fe's run of the same scene (series.csv, every IDA step;
linearly interpolated to the ccx times).  Reports, relative to the reference peak force and
peak probe pressure: the largest force and pressure differences over the history, the
difference at the end of the ramp (30 s) and at the last time, and the zonal strains there.
One PASS/FAIL line (force history within --tol, default 5e-3); --plot draws both histories.
"""
import bisect
import sys

from ccx_csv import options, rows


def interp(ts, vs, t):
    i = bisect.bisect_left(ts, t)
    if i < len(ts) and abs(ts[i] - t) < 1e-9:
        return vs[i]
    if i == 0 or i == len(ts):
        return None
    w = (t - ts[i - 1]) / (ts[i] - ts[i - 1])
    return vs[i - 1] + w * (vs[i] - vs[i - 1])


def main(argv):
    if len(argv) < 4 or "--help" in argv:
        print(__doc__)
        return 0 if "--help" in argv else 2
    opt = options(argv, "compare_transient.py", 5e-3, plot=True)
    if opt is None:
        return 2
    tol, plot = opt
    _, ccx = rows(argv[1])
    head, ref = rows(argv[2])
    col = {n: i for i, n in enumerate(head)}
    # reference rows in time order; at a kink IDA stores the time once
    ts = [r[col["time_s"]] for r in ref]
    keys = ["force_N", "pressure_MPa", "strain_deep_mm_per_mm", "strain_middle_mm_per_mm",
            "strain_superficial_mm_per_mm"]
    series = {k: [r[col[k]] for r in ref] for k in keys}
    scale = 360.0 / float(argv[3]) * 1e-6
    fpk = max(series["force_N"])
    ppk = max(series["pressure_MPa"])
    table = []
    for c in ccx:
        t = c[0]
        ref_at = {k: interp(ts, series[k], t) for k in keys}
        if ref_at["force_N"] is None:
            continue
        table.append((t, -c[1] * scale, c[4], c[5], c[6], c[7], ref_at))
    if not table:
        print("compare_transient.py: no common times", file=sys.stderr)
        return 2
    ef = max(abs(r[1] - r[6]["force_N"]) / fpk for r in table)
    ep = max(abs(r[2] - r[6]["pressure_MPa"]) / ppk for r in table)
    at30 = min(table, key=lambda r: abs(r[0] - 30.0))
    last = table[-1]

    def desc(r):
        ref_at = r[6]
        return ("t = %g s: force %.5g N vs %.5g (%+.1e), p(xi 0.5) %.4g vs %.4g MPa, strains "
                "%.4f/%.4f/%.4f vs %.4f/%.4f/%.4f"
                % (r[0], r[1], ref_at["force_N"], (r[1] - ref_at["force_N"]) / ref_at["force_N"],
                   r[2], ref_at["pressure_MPa"], r[3], r[4], r[5],
                   ref_at["strain_deep_mm_per_mm"], ref_at["strain_middle_mm_per_mm"],
                   ref_at["strain_superficial_mm_per_mm"]))

    ok = ef <= tol
    print("%s thesis scene, ccx_biphasic vs reference_fe: force history %.2e of the peak, probe "
          "pressure history %.2e of the peak (%d times, tol %.0e); %s; %s"
          % ("PASS" if ok else "FAIL", ef, ep, len(table), tol, desc(at30), desc(last)))
    if plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(1, 2, figsize=(10, 4))
        ax[0].plot(ts, series["force_N"], "k-", label="reference_fe (IDA)")
        ax[0].plot([r[0] for r in table], [r[1] for r in table], "o", ms=3,
                   label="CalculiX + libcartumat (ccx_biphasic)")
        ax[0].set_xlabel("time (s)")
        ax[0].set_ylabel("platen force (N)")
        ax[0].legend()
        ax[1].plot(ts, series["pressure_MPa"], "k-")
        ax[1].plot([r[0] for r in table], [r[2] for r in table], "o", ms=3)
        ax[1].set_xlabel("time (s)")
        ax[1].set_ylabel("pore pressure, axis, xi = 0.5 (MPa)")
        fig.tight_layout()
        fig.savefig(plot, dpi=120)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
