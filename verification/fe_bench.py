#!/usr/bin/python3
"""fe_bench.py [--bin DIR] [--out DIR] [--readme reference_fe/README.md] [--quick]: accuracy vs
time of reference_fe on the thesis scene (examples/thesis_unconfined.ini).

Sweeps the mesh (nr x nz Q9/Q4 elements, grade_r = 3) and the IDA tolerance (rtol, with
atol_u = atol_p = 1e-2 rtol in mm and MPa) with the default linear solver (linear = auto); the
error of every run is measured against the finest run (the largest mesh at the tightest
tolerance): peak force, force at 1200 s, and the largest force difference over the history
relative to the peak.  The time per step is also measured on larger meshes (to 48 x 32) at
rtol 1e-4, with a least-squares fit and the local exponent of the two largest.  Writes OUT/fe_bench.csv,
OUT/fe_bench.md (tables, including time per step vs elements) and OUT/fe_bench.png, and puts the
table between <!-- fe-bench:begin/end --> in the README given (and the CSV next to it)."""
import argparse
import bisect
import math
import os
import re
import resource
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.path.dirname(HERE), "examples", "reference_fe"))
import fe_io  # noqa: E402

SCENE = "examples/thesis_unconfined.ini"
TARGET = 0.005


REPEAT = 3   # runs per mesh of the time-per-step sweep


def run(a, nr, nz, rtol, linear="auto", threads=0):
    out = os.path.join(a.out, "fe_%dx%d_%g_%s_t%d" % (nr, nz, rtol, linear, threads))
    cmd = [os.path.join(a.bin, "reference_fe"), SCENE, "--quiet", "--out", out,
           "--set", "mesh.nr=%d" % nr, "--set", "mesh.nz=%d" % nz, "--set", "solver.rtol=%g" % rtol,
           "--set", "solver.atol_u=%g" % (1e-2 * rtol), "--set", "solver.atol_p=%g" % (1e-2 * rtol),
           "--set", "outputs.vtk_times=1200", "--set", "solver.linear=" + linear,
           "--set", "solver.threads=%d" % threads]
    u0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.time()
    r = subprocess.run(cmd, env=dict(os.environ, CARTUMAT_QUIET="1"))
    wall = time.time() - t0
    u1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    if r.returncode:
        raise SystemExit("fe_bench: %s failed (exit %d)" % (" ".join(cmd), r.returncode))
    summ = open(os.path.join(out, "summary.txt")).read()
    info = {}
    for line in summ.splitlines():
        k, _, v = line.partition(":")
        info[k.strip()] = v.strip()
    s = fe_io.read_series(os.path.join(out, "series.csv"))
    return {"nr": nr, "nz": nz, "nel": nr * nz, "rtol": rtol, "wall": wall,
            "cpu": (u1.ru_utime - u0.ru_utime) + (u1.ru_stime - u0.ru_stime),
            "unknowns": int(info["unknowns"].split()[0]), "steps": int(info["steps"].split()[0]),
            "t": s["time_s"], "F": s["force_N"], "peak": max(s["force_N"]), "final": s["force_N"][-1],
            "summary": info}


def interp(t, F, x):
    i = bisect.bisect_left(t, x)
    if i <= 0:
        return F[0]
    if i >= len(t):
        return F[-1]
    w = (x - t[i - 1]) / (t[i] - t[i - 1])
    return F[i - 1] + w * (F[i] - F[i - 1])


def errors(r, ref):
    e_peak = abs(r["peak"] / ref["peak"] - 1)
    e_fin = abs(r["final"] / ref["final"] - 1)
    # history: on the reference's times (dense), both sides interpolated linearly
    e_hist = max(abs(interp(r["t"], r["F"], x) - f) for x, f in zip(ref["t"], ref["F"])) / ref["peak"]
    return e_peak, e_fin, e_hist


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--bin", default="build/bin")
    ap.add_argument("--out", default="out/bench")
    ap.add_argument("--readme", default="reference_fe/README.md")
    ap.add_argument("--quick", action="store_true")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    if a.quick:
        meshes, tols, finest = [(3, 2), (6, 4)], [1e-3, 1e-4], (12, 8, 1e-5)
        big = [(8, 6)]
    else:
        meshes = [(3, 2), (4, 3), (6, 4), (8, 6), (12, 8), (16, 12)]
        tols = [1e-2, 1e-3, 1e-4, 1e-5]
        finest = (24, 18, 1e-6)
        big = [(24, 18), (32, 24), (48, 32)]   # time per step only
    print("fe_bench: finest run %d x %d, rtol %g" % finest, flush=True)
    ref = run(a, *finest)
    runs = []
    for nr, nz in meshes:
        for rt in tols:
            print("fe_bench: %d x %d, rtol %g" % (nr, nz, rt), flush=True)
            r = run(a, nr, nz, rt)
            r["err"] = errors(r, ref)
            runs.append(r)
    def write_csv(rows, mode):
        with open(os.path.join(a.out, "fe_bench.csv"), mode) as f:
            if mode == "w":
                f.write("nr,nz,elements,unknowns,rtol,steps,wall_s,cpu_s,ms_per_step,peak_force_N,"
                        "final_force_N,err_peak,err_final,err_history\n")
            for r in rows:
                f.write("%d,%d,%d,%d,%g,%d,%.4f,%.4f,%.4f,%.8g,%.8g,%.3e,%.3e,%.3e\n" % (
                    r["nr"], r["nz"], r["nel"], r["unknowns"], r["rtol"], r["steps"], r["wall"], r["cpu"],
                    1e3 * r["wall"] / r["steps"], r["peak"], r["final"], *r["err"]))
    write_csv(runs + [dict(ref, err=(0.0, 0.0, 0.0))], "w")
    md = []
    md.append("Thesis scene (examples/thesis_unconfined.ini: 15 %% in 30 s, hold to 1200 s, every effect on), "
              "Q9/Q4 elements graded towards the draining edge, IDA with the default linear solver "
              "(`linear = auto`: LAPACK band LU below 400 unknowns, KLU from there on), %s thread(s). "
              "Errors against the finest run (%d x %d, rtol %g: peak %.5f N, %.5f N at 1200 s). "
              "Wall and CPU time of the whole program (outputs included). **Bold**: peak and "
              "1200 s force within 0.5 %% of the finest run." % (
                  ref["summary"].get("solver", "").split(";")[-1].strip().split()[0] or "?",
                  finest[0], finest[1], finest[2], ref["peak"], ref["final"]))
    md.append("")
    md.append("| mesh | unknowns | rtol | steps | wall [s] | CPU [s] | ms/step | peak err | 1200 s err | history err |")
    md.append("|---|---|---|---|---|---|---|---|---|---|")
    for r in sorted(runs, key=lambda r: r["wall"]):
        ok = r["err"][0] <= TARGET and r["err"][1] <= TARGET
        b = "**" if ok else ""
        md.append("| %s%d x %d%s | %d | %g | %d | %.2f | %.2f | %.1f | %.2e | %.2e | %.2e |" % (
            b, r["nr"], r["nz"], b, r["unknowns"], r["rtol"], r["steps"], r["wall"], r["cpu"],
            1e3 * r["wall"] / r["steps"], *r["err"]))
    best = min((r for r in runs if r["err"][0] <= TARGET and r["err"][1] <= TARGET), key=lambda r: r["wall"],
               default=None)
    md.append("")
    if best:
        md.append("Cheapest run within 0.5 %% of the finest: %d x %d elements, rtol %g: %.2f s wall "
                  "(%.2f s CPU), %d steps, peak error %.2e, 1200 s error %.2e." % (
                      best["nr"], best["nz"], best["rtol"], best["wall"], best["cpu"], best["steps"],
                      best["err"][0], best["err"][1]))
    # time per step vs elements at one tolerance, to larger meshes than the accuracy sweep
    # (each mesh the fastest of REPEAT runs: one slow run on a shared machine would bend the fit)
    rt0 = 1e-4 if 1e-4 in tols else tols[-1]
    sel = []
    for r0 in [r for r in runs if r["rtol"] == rt0]:
        r = min([r0] + [run(a, r0["nr"], r0["nz"], rt0) for _ in range(REPEAT - 1)],
                key=lambda r: r["wall"])
        r["err"] = errors(r, ref)
        sel.append(r)
    for nr, nz in big:
        print("fe_bench: time per step, %d x %d, rtol %g (fastest of %d)" % (nr, nz, rt0, REPEAT),
              flush=True)
        r = min((run(a, nr, nz, rt0) for _ in range(REPEAT)), key=lambda r: r["wall"])
        r["err"] = errors(r, ref)
        write_csv([r], "a")
        sel.append(r)
    md.append("")
    md.append("Time per step vs elements (rtol %g, the default solver; Jacobians per step = IDA's "
              "factorisations of its Jacobian per accepted step; per factorisation includes the "
              "consistent-rate problems; each mesh the fastest of %d runs):" % (rt0, REPEAT))
    md.append("")
    md.append("| elements | mesh | unknowns | solver | steps | Newton/step | Jacobians/step | "
              "per factorisation [ms] | ms/step (wall) | ms/step (CPU) | ms/step/element | "
              "solid us/call | permeability us/call | linear solver share |")
    md.append("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in sel:
        s = r["summary"]
        mat = s.get("material", "")
        us = re.findall(r"\(([0-9.]+) us/call", mat) + ["?", "?"]
        us_s, us_p = us[0], us[1]
        tl = s.get("time", "")
        try:
            lin = float(tl.split("linear solver ")[1].split()[0]) / float(tl.split()[0])
        except (IndexError, ValueError):
            lin = float("nan")
        fac = re.search(r"factorisations ([0-9.]+) ms", tl)
        newton = re.search(r"([0-9]+) Newton iterations", s.get("steps", ""))
        jac = re.search(r"\(([0-9.]+) per step\)", s.get("linear", ""))
        solver = s.get("solver", "")
        solver = "KLU" if "KLU" in solver else "UMFPACK" if "UMFPACK" in solver else "band LU"
        md.append("| %d | %d x %d | %d | %s | %d | %.2f | %s | %s | %.2f | %.2f | %.3f | %s | %s | %.1f %% |" % (
            r["nel"], r["nr"], r["nz"], r["unknowns"], solver, r["steps"],
            int(newton.group(1)) / r["steps"] if newton else float("nan"), jac.group(1) if jac else "?",
            fac.group(1) if fac else "?", 1e3 * r["wall"] / r["steps"], 1e3 * r["cpu"] / r["steps"],
            1e3 * r["wall"] / r["steps"] / r["nel"], us_s, us_p, 100 * lin))
    if len(sel) >= 3:
        sel.sort(key=lambda r: r["nel"])
        fits = []
        for key in ("wall", "cpu"):
            xs = [math.log(r["nel"]) for r in sel]
            ys = [math.log(r[key] / r["steps"]) for r in sel]
            n = len(xs)
            mx, my = sum(xs) / n, sum(ys) / n
            slope = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)
            local = (ys[-1] - ys[-2]) / (xs[-1] - xs[-2])
            fits.append((slope, local))
        md.append("")
        md.append("Time per step ~ elements^p: least-squares fit over %d x %d .. %d x %d p = %.2f (wall), "
                  "%.2f (CPU); between the two largest meshes (%d x %d, %d x %d) p = %.2f (wall), %.2f (CPU)." % (
                      sel[0]["nr"], sel[0]["nz"], sel[-1]["nr"], sel[-1]["nz"], fits[0][0], fits[1][0],
                      sel[-2]["nr"], sel[-2]["nz"], sel[-1]["nr"], sel[-1]["nz"], fits[0][1], fits[1][1]))
    # linear solvers and threads on the larger meshes
    lin_meshes = [(6, 4), (12, 8)] if a.quick else [(8, 6), (16, 12), (24, 18)]
    md.append("")
    md.append("Linear solver and threads (rtol %g): wall time of the whole run and of the linear solver "
              "(factorisations + solves, including the consistent-rate solves)." % rt0)
    md.append("")
    md.append("| mesh | unknowns | solver | threads | wall [s] | linear solver [s] | per factorisation [ms] | "
              "assembly [s] |")
    md.append("|---|---|---|---|---|---|---|---|")
    for nr, nz in lin_meshes:
        for linear, th in [("band", 1), ("klu", 1), ("umfpack", 1), ("auto", 2)]:
            try:
                r = run(a, nr, nz, rt0, linear, th)
            except SystemExit as e:
                md.append("| %d x %d | | %s | %d | failed: %s | | | |" % (nr, nz, linear, th, e))
                continue
            tl = r["summary"].get("time", "")
            lin = re.search(r"linear solver ([0-9.]+) s \(([0-9]+) factorisations ([0-9.]+) ms", tl)
            asm = re.search(r"assembly ([0-9.]+) s", tl)
            md.append("| %d x %d | %d | %s | %d | %.2f | %s | %s | %s |" % (
                nr, nz, r["unknowns"], {"band": "LAPACK band LU", "klu": "SUNDIALS KLU (AMD)", "umfpack": "UMFPACK",
                                            "auto": "auto (%s)" % ("KLU" if "KLU" in r["summary"].get("solver", "") else "band LU")}[linear], th,
                r["wall"], lin.group(1) if lin else "?", lin.group(3) if lin else "?",
                asm.group(1) if asm else "?"))
    md.append("")
    md.append("![error vs wall time](fe_bench.png)")
    text = "\n".join(md) + "\n"
    with open(os.path.join(a.out, "fe_bench.md"), "w") as f:
        f.write(text)
    print(text)
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, axs = plt.subplots(1, 2, figsize=(11, 4.2))
        for k, (lab, ax) in enumerate([("peak force", axs[0]), ("force at 1200 s", axs[1])]):
            for nr, nz in meshes:
                rr = [r for r in runs if r["nr"] == nr and r["nz"] == nz]
                ax.loglog([r["wall"] for r in rr], [max(r["err"][k], 1e-8) for r in rr], "o-",
                          label="%d x %d" % (nr, nz))
            ax.axhline(TARGET, color="k", ls=":", lw=1)
            ax.axvline(5.0, color="k", ls="--", lw=1)
            ax.set_xlabel("wall time [s]")
            ax.set_ylabel("relative error of the %s" % lab)
            ax.grid(alpha=0.3, which="both")
            ax.legend(fontsize=8, title="mesh (rtol 1e-2..1e-5)", title_fontsize=8)
        fig.suptitle("reference_fe, thesis scene: error vs the finest run (%d x %d, rtol %g)" % finest, fontsize=10)
        fig.tight_layout()
        fig.savefig(os.path.join(a.out, "fe_bench.png"), dpi=120)
    except ImportError:
        pass
    if a.readme and os.path.exists(a.readme):
        subprocess.run(["/usr/bin/python3", os.path.join(HERE, "readme_block.py"), a.readme, "fe-bench",
                        os.path.join(a.out, "fe_bench.md")], check=True)
        # the measured CSV next to the README, so that it is versioned with the table
        with open(os.path.join(a.out, "fe_bench.csv")) as src, \
                open(os.path.join(os.path.dirname(a.readme) or ".", "fe_bench.csv"), "w") as dst:
            dst.write(src.read())
        png = os.path.join(a.out, "fe_bench.png")
        if os.path.exists(png):
            with open(png, "rb") as src, open(os.path.join(os.path.dirname(a.readme) or ".", "fe_bench.png"), "wb") as dst:
                dst.write(src.read())


if __name__ == "__main__":
    main()
