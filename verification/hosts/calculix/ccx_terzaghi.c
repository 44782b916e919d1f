/* ccx_terzaghi: compares a CalculiX run of the Terzaghi consolidation column (ccx_biphasic,
 * decks/terzaghi_*.inp) with the exact series solution of the linear problem.
 *
 * Column 0 <= Z <= L, laterally confined, base fixed and impermeable, top drained (p = 0) and
 * loaded at t = 0 by a step pressure sigma0.  Both constituents are incompressible, so at
 * t = 0+ p = sigma0 everywhere and (Terzaghi 1923; e.g. Verruijt, Theory of Consolidation):
 *   p(Z, t) = sum_m 4 sigma0 / (m pi) sin(m pi (L - Z) / (2L)) exp(-m^2 pi^2 c t / (4 L^2)),
 *   w(L, t) = -(sigma0 L / H) [1 - sum_m 8 / (m^2 pi^2) exp(-m^2 pi^2 c t / (4 L^2))],
 * m = 1, 3, 5, ..., consolidation coefficient c = H k.  H is the drained confined modulus of
 * the deck's material at the reference state on the compression side (dsigma_33/dlambda from
 * cart_point, no fibre in tension), k the deck's constant permeability (UMATHT perm_model 0).
 * The load keeps the strain near sigma0/H (1e-4 in the shipped decks), so the nonlinearity
 * of the material and of K = J F^-1 k F^-T is of that order.
 *
 * Per stored increment: settlement w(L) (mean over the top nodes) and base pressure p(0)
 * (mean over the base nodes) against the series, and the largest nodal |p - p_exact| / sigma0
 * over the column (--backward-euler DT: the same series with each mode's exp(-lambda t)
 * replaced by (1 + lambda DT)^(-t/DT), the exact solution of the time-discrete problem).
 * Prints a summary; --csv writes the table; exit status 0 when the largest
 * errors are within --tol (relative to sigma0 L / H and sigma0), 1 otherwise. */
#include "cartumat.h"
#include "deck.h"
#include "frd.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void usage(FILE *o)
{
    fprintf(o, "usage: ccx_terzaghi --deck DECK.inp --frd JOB.frd --sigma0 S [--tol T] [--from T0]\n"
               "         [--label NAME] [--csv PATH]\n"
               "  --sigma0 S  the step load on the top face (deck units, MPa)\n"
               "  --tol T     tolerance of settlement and pressure errors (default 0.01)\n"
               "  --from T0   compare only from time T0 on (deck time units, default 0)\n"
               "  --backward-euler DT  compare with the time-discrete solution of backward Euler\n"
               "              with constant step DT (exact in time for the run, continuous in\n"
               "              space: what remains is the spatial and the iteration error)\n");
}

static const double PI = 3.14159265358979323846;

/* decay of mode m over time t: exp(-lambda t), or with dt > 0 the backward-Euler factor
 * (1 + lambda dt)^(-t/dt) of the time-discrete problem (continuous in space) */
static double decay(int m, double t, double L, double c, double dt)
{
    double lam = m * m * PI * PI * c / (4 * L * L);
    return dt > 0 ? pow(1.0 + lam * dt, -floor(t / dt + 0.5)) : exp(-lam * t);
}

/* exact p(Z, t) and top settlement w(t) of the linear problem */
static double terz_p(double Z, double t, double L, double c, double s0, double dt)
{
    double sum = 0;
    for (int m = 1; m < 20000; m += 2) {
        double e = decay(m, t, L, c, dt);
        sum += 4 * s0 / (m * PI) * sin(m * PI * (L - Z) / (2 * L)) * e;
        if (e < 1e-18 || (dt > 0 && m > 4000)) break;
    }
    return sum;
}

static double terz_w(double t, double L, double c, double s0, double H, double dt)
{
    double sum = 0;
    for (int m = 1; m < 200000; m += 2) {
        double term = 8.0 / ((double)m * m * PI * PI) * decay(m, t, L, c, dt);
        sum += term;
        if (term < 1e-16) break;
    }
    return -(s0 * L / H) * (1.0 - sum);
}

int main(int argc, char **argv)
{
    const char *deck = NULL, *frdpath = NULL, *label = NULL, *csv = NULL;
    double s0 = NAN, tol = 0.01, from = 0, bedt = 0;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        int more = i + 1 < argc;
        if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
            usage(stdout);
            return 0;
        } else if (!strcmp(a, "--deck") && more) deck = argv[++i];
        else if (!strcmp(a, "--frd") && more) frdpath = argv[++i];
        else if (!strcmp(a, "--sigma0") && more) s0 = atof(argv[++i]);
        else if (!strcmp(a, "--tol") && more) tol = atof(argv[++i]);
        else if (!strcmp(a, "--from") && more) from = atof(argv[++i]);
        else if (!strcmp(a, "--backward-euler") && more) bedt = atof(argv[++i]);
        else if (!strcmp(a, "--label") && more) label = argv[++i];
        else if (!strcmp(a, "--csv") && more) csv = argv[++i];
        else {
            fprintf(stderr, "ccx_terzaghi: unknown or incomplete option '%s'\n", a);
            usage(stderr);
            return 2;
        }
    }
    if (!deck || !frdpath || !(s0 > 0) || !(tol > 0)) {
        usage(stderr);
        return 2;
    }
    if (!label) label = deck;
    char err[512];
    ccx_material m;
    if (ccx_read_deck(deck, &m, err, sizeof err)) {
        fprintf(stderr, "ccx_terzaghi: %s\n", err);
        return 2;
    }
    if (m.ntprops != 6 || m.tprops[0] != 0) {
        fprintf(stderr, "ccx_terzaghi: %s: needs the UMATHT with a constant permeability "
                "(TYPE=THERMAL, PROPS(1) = 0)\n", deck);
        return 2;
    }
    double k = m.tprops[1];
    cart_params p;
    cart_plan plan;
    if (cart_params_from_props(&p, m.props, 21, err, sizeof err) ||
        cart_plan_init(&plan, &p, 0.5, err, sizeof err)) {
        fprintf(stderr, "ccx_terzaghi: %s: %s\n", deck, err);
        return 2;
    }
    /* confined modulus on the compression side: central difference about lambda = 1 - 2h */
    double h = 1e-6, sg[2];
    for (int s = 0; s < 2; s++) {
        double F[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1 - 2 * h + (s ? h : -h)};
        cart_result r;
        if (cart_point(&plan, F, CART_FRAME_SPATIAL, CART_WANT_STRESS, &r)) {
            fprintf(stderr, "ccx_terzaghi: cart_point failed\n");
            return 2;
        }
        sg[s] = r.stress[2];
    }
    double H = (sg[1] - sg[0]) / (2 * h), c = H * k;
    frd_file f;
    if (frd_read_partial(frdpath, &f, err, sizeof err)) {
        fprintf(stderr, "ccx_terzaghi: %s\n", err);
        return 2;
    }
    double zlo = HUGE_VAL, zhi = -HUGE_VAL;
    for (int n = 0; n < f.nnode; n++) {
        zlo = fmin(zlo, f.X[3 * n + 2]);
        zhi = fmax(zhi, f.X[3 * n + 2]);
    }
    double L = zhi - zlo, wref = s0 * L / H;
    FILE *out = NULL;
    if (csv && !(out = fopen(csv, "w"))) {
        fprintf(stderr, "ccx_terzaghi: %s: cannot write\n", csv);
        return 2;
    }
    if (out)
        fprintf(out, "time (s),T_v (-),w_top_ccx (length),w_top_exact (length),p_base_ccx (MPa),"
                "p_base_exact (MPa),w_err (-),p_base_err (-),p_profile_err (-)\n");
    double ew = 0, ep = 0, epp = 0, tw = 0, tp = 0;
    int ninc = 0;
    for (int b = 0; b < f.nblock; b++) {
        const frd_block *T = &f.block[b];
        if (strcmp(T->name, "NDTEMP")) continue;
        const frd_block *D = frd_find_block(&f, "DISP", T->step, T->inc);
        if (!D) continue;
        double t = T->time;
        double wt = 0, pb = 0, prof = 0;
        int nt = 0, nb = 0;
        for (int n = 0; n < f.nnode; n++) {
            double Z = f.X[3 * n + 2] - zlo, pn = T->val[(size_t)T->ncomp * n];
            if (!isfinite(pn) || !isfinite(D->val[(size_t)D->ncomp * n + 2])) {
                fprintf(stderr, "ccx_terzaghi: time %g: non-finite result at node %d\n", t, f.id[n]);
                return 1;
            }
            if (fabs(Z - L) < 1e-9 * L) {
                wt += D->val[(size_t)D->ncomp * n + 2];
                nt++;
            }
            if (fabs(Z) < 1e-9 * L) {
                pb += pn;
                nb++;
            }
            prof = fmax(prof, fabs(pn - terz_p(Z, t, L, c, s0, bedt)) / s0);
        }
        wt /= nt;
        pb /= nb;
        double we = terz_w(t, L, c, s0, H, bedt), pe = terz_p(0, t, L, c, s0, bedt);
        double e1 = fabs(wt - we) / wref, e2 = fabs(pb - pe) / s0;
        if (out)
            fprintf(out, "%.6g,%.6g,%.10g,%.10g,%.10g,%.10g,%.3e,%.3e,%.3e\n", t, c * t / (L * L),
                    wt, we, pb, pe, e1, e2, prof);
        if (t < from) continue;
        ninc++;
        if (e1 > ew) { ew = e1; tw = t; }
        if (e2 > ep) { ep = e2; tp = t; }
        epp = fmax(epp, prof);
    }
    if (!f.complete) fprintf(stderr, "ccx_terzaghi: run cut short (%s); compared what it stored\n", err);
    int complete = f.complete;
    frd_free(&f);
    if (out) fclose(out);
    int pass = complete && ninc > 0 && ew <= tol && ep <= tol;
    printf("%s %s: Terzaghi%s, H = %.6g MPa, k = %.6g, c = %.6g, T_c = L^2/c = %.6g s; %d "
           "increments from t = %g: settlement error %.2e (at t = %g), base pressure error %.2e "
           "(at t = %g), worst nodal pressure %.2e of sigma0 (tol %.0e)%s\n",
           pass ? "PASS" : "FAIL", label, bedt > 0 ? " (backward Euler in time)" : "", H, k, c,
           L * L / c, ninc, from, ew, tw, ep, tp, epp, tol, complete ? "" : "; RUN CUT SHORT");
    return pass ? 0 : 1;
}
