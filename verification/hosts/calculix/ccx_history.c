/* ccx_history: the time history of a CalculiX run as CSV, for comparisons with a reference
 * curve (compare_unconfined.py, compare_drained.py): per stored increment the time, the summed
 * reaction force RF_a over the nodes on the face X_a = max, the mean displacement U_a there,
 * the mean nodal temperature (= pore pressure, if stored) over the nodes where X_b = min (the
 * axis r = 0 of the shipped sector decks, b = 1), with --probe the pressure at one point of
 * that line, and with --zones the engineering strains
 * dU_a/dX_a of the zones between the given X_a values along that line: U_a on the line is
 * interpolated quadratically through each element's three nodes (corner, mid-side, corner),
 * as a quadratic element does.  Reads the binary double .frd (*NODE FILE, DOUBLE) and keeps
 * what a run that stopped early stored.  Units are the deck's. */
#include "frd.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void usage(FILE *o)
{
    fprintf(o, "usage: ccx_history --frd JOB.frd [--face A] [--line B] [--out PATH]\n"
               "  --face A   axis of the loaded face X_A = max (default 2, CAX: z)\n"
               "  --line B   axis whose minimum picks the pressure nodes (default 1, CAX: r = 0)\n"
               "  --probe Z  also the pore pressure on the line at X_A = Z (quadratic interpolation)\n"
               "  --zones Z0,Z1,...  strains of the zones [Z0,Z1], [Z1,Z2], ... along the line\n"
               "             (X_A values in deck units, at most 8)\n"
               "  --out PATH CSV (default stdout): time,RF_A,U_A,p_line[,strain_k] (deck units)\n");
}

/* U_a at X_a = z on the line, from the line's nodes sorted by X_a (n odd: corner, mid-side,
 * corner, ...): the quadratic through the three nodes of the element containing z */
static double line_value(const double *zs, const double *us, int n, double z)
{
    int e = 0;
    while (2 * e + 2 < n - 1 && z > zs[2 * e + 2]) e++;
    const double *x = zs + 2 * e, *u = us + 2 * e;
    double l0 = (z - x[1]) * (z - x[2]) / ((x[0] - x[1]) * (x[0] - x[2]));
    double l1 = (z - x[0]) * (z - x[2]) / ((x[1] - x[0]) * (x[1] - x[2]));
    double l2 = (z - x[0]) * (z - x[1]) / ((x[2] - x[0]) * (x[2] - x[1]));
    return l0 * u[0] + l1 * u[1] + l2 * u[2];
}

int main(int argc, char **argv)
{
    const char *frdpath = NULL, *outpath = NULL;
    int fa = 2, lb = 1, nzone = 0, probe = 0;
    double zone[9], zprobe = 0;
    for (int i = 1; i < argc; i++) {
        int more = i + 1 < argc;
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
            usage(stdout);
            return 0;
        } else if (!strcmp(argv[i], "--frd") && more) frdpath = argv[++i];
        else if (!strcmp(argv[i], "--face") && more) fa = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--line") && more) lb = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--out") && more) outpath = argv[++i];
        else if (!strcmp(argv[i], "--probe") && more) {
            probe = 1;
            zprobe = atof(argv[++i]);
        } else if (!strcmp(argv[i], "--zones") && more) {
            char *s = argv[++i], *end;
            while (nzone < 9 && *s) {
                zone[nzone++] = strtod(s, &end);
                if (end == s) break;
                s = *end == ',' ? end + 1 : end;
            }
            if (*s || nzone < 2) {
                fprintf(stderr, "ccx_history: --zones: 2 to 9 comma-separated values\n");
                return 2;
            }
        }
        else {
            fprintf(stderr, "ccx_history: unknown or incomplete option '%s'\n", argv[i]);
            usage(stderr);
            return 2;
        }
    }
    if (!frdpath || fa < 1 || fa > 3 || lb < 1 || lb > 3) {
        usage(stderr);
        return 2;
    }
    frd_file f;
    char err[512];
    if (frd_read_partial(frdpath, &f, err, sizeof err)) {
        fprintf(stderr, "ccx_history: %s\n", err);
        return 2;
    }
    if (!f.complete) fprintf(stderr, "ccx_history: run cut short (%s): writing what it stored\n", err);
    fa--;
    lb--;
    double hi = -HUGE_VAL, lo = HUGE_VAL, size = 0;
    for (int k = 0; k < f.nnode; k++) {
        if (f.nblock && isnan(f.block[0].val[(size_t)f.block[0].ncomp * k])) continue;
        hi = fmax(hi, f.X[3 * k + fa]);
        lo = fmin(lo, f.X[3 * k + lb]);
        for (int a = 0; a < 3; a++) size = fmax(size, fabs(f.X[3 * k + a]));
    }
    FILE *out = outpath ? fopen(outpath, "w") : stdout;
    if (!out) {
        fprintf(stderr, "ccx_history: %s: cannot write\n", outpath);
        return 2;
    }
    /* the line's nodes in the order of X_a */
    int nl = 0;
    int *line = malloc(sizeof(int) * (size_t)f.nnode);
    double *zs = malloc(sizeof(double) * (size_t)f.nnode), *us = malloc(sizeof(double) * (size_t)f.nnode);
    if (!line || !zs || !us) {
        fprintf(stderr, "ccx_history: out of memory\n");
        return 2;
    }
    for (int k = 0; k < f.nnode; k++)
        if (!(f.nblock && isnan(f.block[0].val[(size_t)f.block[0].ncomp * k])) &&
            fabs(f.X[3 * k + lb] - lo) <= 1e-12 * size)
            line[nl++] = k;
    for (int i = 1; i < nl; i++)
        for (int j = i; j > 0 && f.X[3 * line[j] + fa] < f.X[3 * line[j - 1] + fa]; j--) {
            int t = line[j];
            line[j] = line[j - 1];
            line[j - 1] = t;
        }
    for (int i = 0; i < nl; i++) zs[i] = f.X[3 * line[i] + fa];
    if ((nzone || probe) && (nl < 3 || nl % 2 == 0)) {
        fprintf(stderr, "ccx_history: --zones: %d nodes on the line; quadratic elements give an "
                "odd number >= 3\n", nl);
        return 2;
    }
    fprintf(out, "time (s),RF_%d (force),U_%d (length),p_line (MPa)", fa + 1, fa + 1);
    if (probe) fprintf(out, ",p_at_%g (MPa)", zprobe);
    for (int z = 0; z + 1 < nzone; z++) fprintf(out, ",strain_%g_%g (-)", zone[z], zone[z + 1]);
    fprintf(out, "\n");
    int rows = 0;
    for (int b = 0; b < f.nblock; b++) {
        const frd_block *R = &f.block[b];
        if (strcmp(R->name, "FORC")) continue;
        const frd_block *D = frd_find_block(&f, "DISP", R->step, R->inc);
        const frd_block *T = frd_find_block(&f, "NDTEMP", R->step, R->inc);
        if (!D) continue;
        double rf = 0, u = 0, p = 0;
        int nu = 0, np = 0;
        for (int k = 0; k < f.nnode; k++) {
            if (isnan(D->val[(size_t)D->ncomp * k])) continue;   /* a node ccx added */
            if (fabs(f.X[3 * k + fa] - hi) <= 1e-12 * size) {
                rf += R->val[(size_t)R->ncomp * k + fa];
                u += D->val[(size_t)D->ncomp * k + fa];
                nu++;
            }
            if (T && fabs(f.X[3 * k + lb] - lo) <= 1e-12 * size) {
                p += T->val[(size_t)T->ncomp * k];
                np++;
            }
        }
        fprintf(out, "%.10g,%.17g,%.17g,%.17g", R->time, rf, u / nu, np ? p / np : NAN);
        if (probe) {
            for (int i = 0; i < nl; i++) us[i] = T ? T->val[(size_t)T->ncomp * line[i]] : NAN;
            fprintf(out, ",%.17g", line_value(zs, us, nl, zprobe));
        }
        for (int i = 0; i < nl; i++) us[i] = D->val[(size_t)D->ncomp * line[i] + fa];
        for (int z = 0; z + 1 < nzone; z++)
            fprintf(out, ",%.17g", (line_value(zs, us, nl, zone[z + 1]) - line_value(zs, us, nl, zone[z])) /
                                       (zone[z + 1] - zone[z]));
        fprintf(out, "\n");
        rows++;
    }
    if (outpath) fclose(out);
    free(line);
    free(zs);
    free(us);
    frd_free(&f);
    if (!rows) {
        fprintf(stderr, "ccx_history: %s: no increment with RF and U\n", frdpath);
        return 1;
    }
    return 0;
}
