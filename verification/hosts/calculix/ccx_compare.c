/* ccx_compare: compares a CalculiX run of the cartilage UMAT with libcartumat's C API at full
 * precision.  The deck gives the 21 PROPS (the only *USER MATERIAL of the deck) and the host
 * mode (material name); the binary double-precision .frd (*NODE FILE, DOUBLE) gives, per stored
 * increment, the nodal displacements U, reactions RF and Cauchy stresses S.
 *
 * For each increment:
 *   F        affine least-squares fit u = (F - I) X + c over all nodes; the fit residual,
 *            relative to the sample size, says whether the deformation is homogeneous (it
 *            must be, to 1e-9, for these decks);
 *   RF       the summed reaction on the face X_a = max of each axis a against P N A0
 *            (P = J sigma F^-T, N = e_a, A0 = reference face area, sigma from cart_point at the
 *            fitted F): exact for a homogeneous state with any isoparametric element, so the
 *            three faces give all nine P_ia of ccx's integration-point stress at full
 *            precision ("material-point agreement");
 *   stress   max |S_ccx - sigma(F)| / max |sigma(F)| over nodes and components.  CalculiX
 *            extrapolates S from the integration points to the nodes with 4-digit constants
 *            (extrapolate.f: a C3D8 row sums to 0.99996), so the nodal S is divided by the
 *            nodal SDV(2): our UMAT sets STATEV(2) = 1 at every point, so its extrapolation is
 *            exactly that row sum, and S / SDV(2) is the integration-point stress of a
 *            homogeneous field.  The raw factor is reported;
 *   equil.   with --uniaxial a: an independent uniaxial solve with the C API (lateral
 *            stretches such that the two lateral Cauchy stresses vanish, axial stretch = F_aa)
 *            against ccx's axial reaction: tests ccx's equilibrium iterations as well.
 * Prints one line per increment (or CSV with --csv) and a PASS/FAIL summary; exit status 0 only
 * if every number is within its tolerance. */
#include "cartumat.h"
#include "deck.h"
#include "frd.h"
#include "tensor.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void usage(FILE *o)
{
    fprintf(o,
            "usage: ccx_compare --deck DECK.inp --frd JOB.frd [options]\n"
            "  --tol T         material-point and RF tolerance, relative (default 1e-8)\n"
            "  --eq-tol T      tolerance of the uniaxial equilibrium check (default 1e-8)\n"
            "  --uniaxial A    also check a uniaxial state along axis A (1, 2 or 3), lateral free\n"
            "  --label NAME    name on the summary line (default: the deck file name)\n"
            "  --csv PATH      per-increment table (CSV with units)\n"
            "  --props         print the 21 PROPS read from the deck and exit\n"
            "Any consistent deck units with stresses in MPa (the shipped decks: um, uN, MPa).  Exit status 0 when every check passes.\n");
}

static const char *mode_name(int frame)
{
    switch (frame) {
    case CART_FRAME_MATERIAL: return "CART_TL (PK2 + dS/dE)";
    case CART_FRAME_ROTATED: return "CART_NL (R^T sigma R + rotated Truesdell)";
    default: return "Abaqus NLGEOM (Cauchy + Jaumann)";
    }
}

/* ------------------------------------------------------------------ kinematics */
/* u = (F - I) X + c by least squares over all nodes; returns the largest fit residual */
/* first Piola P = J sigma F^-T (row-major) */
static void first_piola(const double F[9], const double sigma[6], double P[9])
{
    double Finv[9], s[9], FinvT[9];
    double J = mat3_inverse(F, Finv);
    mat3_transpose(Finv, FinvT);
    sym_to_mat(sigma, s);
    mat3_mul(s, FinvT, P);
    for (int k = 0; k < 9; k++) P[k] *= J;
}

/* Uniaxial state along axis a with axial stretch lam: lateral stretches (diagonal F) such that
 * the lateral Cauchy stresses vanish.  Newton with a central-difference Jacobian; returns P_aa
 * (MPa) or NAN. */
static double uniaxial_P(const cart_plan *plan, int a, double lam, double lat0[2], double *resid)
{
    int l[2] = {(a + 1) % 3, (a + 2) % 3};
    double x[2] = {lat0[0], lat0[1]};
    cart_result r;
    double scale = 1.0;
    for (int it = 0; it < 60; it++) {
        double F[9] = {0};
        F[4 * a] = lam;
        F[4 * l[0]] = x[0];
        F[4 * l[1]] = x[1];
        if (cart_point(plan, F, CART_FRAME_SPATIAL, CART_WANT_STRESS, &r)) return NAN;
        double g[2] = {r.stress[l[0]], r.stress[l[1]]};
        if (it == 0) scale = fmax(fabs(r.stress[a]), 1e-300);
        *resid = fmax(fabs(g[0]), fabs(g[1])) / scale;
        if (*resid < 1e-14) {
            double P[9];
            first_piola(F, r.stress, P);
            lat0[0] = x[0];
            lat0[1] = x[1];
            return P[4 * a];
        }
        double Jm[4];
        for (int c = 0; c < 2; c++) {
            double h = 1e-6 * x[c], gp[2], gm[2];
            for (int sgn = -1; sgn <= 1; sgn += 2) {
                double Fp[9];
                memcpy(Fp, F, sizeof Fp);
                Fp[4 * l[c]] += sgn * h;
                if (cart_point(plan, Fp, CART_FRAME_SPATIAL, CART_WANT_STRESS, &r)) return NAN;
                double *dst = sgn < 0 ? gm : gp;
                dst[0] = r.stress[l[0]];
                dst[1] = r.stress[l[1]];
            }
            Jm[c] = (gp[0] - gm[0]) / (2 * h);
            Jm[2 + c] = (gp[1] - gm[1]) / (2 * h);
        }
        double det = Jm[0] * Jm[3] - Jm[1] * Jm[2];
        if (!(fabs(det) > 0)) return NAN;
        x[0] -= (Jm[3] * g[0] - Jm[1] * g[1]) / det;
        x[1] -= (-Jm[2] * g[0] + Jm[0] * g[1]) / det;
    }
    return NAN;
}

/* ------------------------------------------------------------------ main */
int main(int argc, char **argv)
{
    const char *deck = NULL, *frdpath = NULL, *label = NULL, *csv = NULL;
    double tol = 1e-8, eqtol = 1e-8;
    int uni = 0, print_props = 0;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        int more = i + 1 < argc;
        if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
            usage(stdout);
            return 0;
        } else if (!strcmp(a, "--deck") && more) deck = argv[++i];
        else if (!strcmp(a, "--frd") && more) frdpath = argv[++i];
        else if (!strcmp(a, "--tol") && more) tol = atof(argv[++i]);
        else if (!strcmp(a, "--eq-tol") && more) eqtol = atof(argv[++i]);
        else if (!strcmp(a, "--uniaxial") && more) uni = atoi(argv[++i]);
        else if (!strcmp(a, "--label") && more) label = argv[++i];
        else if (!strcmp(a, "--csv") && more) csv = argv[++i];
        else if (!strcmp(a, "--props")) print_props = 1;
        else {
            fprintf(stderr, "ccx_compare: unknown or incomplete option '%s'\n", a);
            usage(stderr);
            return 2;
        }
    }
    if (!deck || (!frdpath && !print_props) || uni < 0 || uni > 3 || !(tol > 0) || !(eqtol > 0)) {
        usage(stderr);
        return 2;
    }
    if (!label) {
        const char *s = strrchr(deck, '/');
        label = s ? s + 1 : deck;
    }
    char err[512];
    ccx_material m;
    if (ccx_read_deck(deck, &m, err, sizeof err)) {
        fprintf(stderr, "ccx_compare: %s\n", err);
        return 2;
    }
    if (print_props) {
        for (int k = 0; k < 21; k++) printf("PROPS(%d) = %.17g\n", k + 1, m.props[k]);
        return 0;
    }
    const char *host;
    const char *cm = ccx_host_cmname(m.name, &host);
    int frame = cart_umat_mode(cm, strlen(cm));
    cart_params p;
    cart_plan plan;
    if (ccx_uniform_plan("ccx_compare", deck, &m, 0, &p, &plan)) return 2;
    frd_file f;
    if (frd_read(frdpath, &f, err, sizeof err)) {
        fprintf(stderr, "ccx_compare: %s\n", err);
        return 2;
    }
    /* reference box: faces X_a = min / max, areas */
    double lo[3], hi[3];
    frd_bbox(&f, lo, hi);
    double L[3] = {hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]};
    FILE *out = NULL;
    if (csv) {
        out = fopen(csv, "w");
        if (!out) {
            fprintf(stderr, "ccx_compare: %s: cannot write\n", csv);
            return 2;
        }
        fprintf(out, "step,increment,F11 (-),F22 (-),F33 (-),J (-),sigma11 (MPa),sigma22 (MPa),"
                "sigma33 (MPa),homogeneity (-),stress_err (-),rf_err (-),equil_err (-),"
                "P_axial_ccx (MPa),P_axial_uniaxial (MPa)\n");
    }
    double worst_s = 0, worst_rf = 0, worst_eq = 0, worst_h = 0, worst_lat = 0, worst_x = 0;
    int ninc = 0, bad = 0;
    double lat[2] = {1.0, 1.0};
    for (int b = 0; b < f.nblock; b++) {
        const frd_block *D = &f.block[b];
        if (strcmp(D->name, "DISP")) continue;
        const frd_block *S = frd_find_block(&f, "STRESS", D->step, D->inc);
        const frd_block *R = frd_find_block(&f, "FORC", D->step, D->inc);
        const frd_block *V = frd_find_block(&f, "SDV", D->step, D->inc);
        if (!S || !R || !V || D->ncomp < 3 || S->ncomp != 6 || R->ncomp < 3 || V->ncomp < 2) {
            fprintf(stderr, "ccx_compare: %s: step %d increment %d lacks U, RF, S or SDV(1..2)\n",
                    frdpath, D->step, D->inc);
            bad = 1;
            continue;
        }
        double F[9];
        double h = ccx_fit_F(f.nnode, f.X, D->val, D->ncomp, F) / fmax(L[0], fmax(L[1], L[2]));   /* relative to the size */
        cart_result r;
        if (cart_point(&plan, F, CART_FRAME_SPATIAL, CART_WANT_STRESS, &r)) {
            fprintf(stderr, "ccx_compare: step %d increment %d: cart_point: %s\n", D->step, D->inc,
                    cart_status_name(r.status));
            bad = 1;
            continue;
        }
        double smax = 0;
        for (int c = 0; c < 6; c++) smax = fmax(smax, fabs(r.stress[c]));
        /* CalculiX S order: xx yy zz xy yz zx; ours 11 22 33 12 13 23 */
        static const int ccx_of[6] = {0, 1, 2, 3, 5, 4};
        double es = 0;
        for (int k = 0; k < f.nnode; k++) {
            double x = V->val[(size_t)V->ncomp * k + 1];   /* SDV(2) extrapolated */
            worst_x = fmax(worst_x, fabs(1.0 - x));
            if (!(fabs(1.0 - x) < 0.01)) {
                fprintf(stderr, "ccx_compare: node %d: SDV(2) = %g, not 1: is ccx running our "
                        "UMAT?\n", f.id[k], x);
                bad = 1;
                continue;
            }
            for (int c = 0; c < 6; c++)
                es = fmax(es, fabs(S->val[6 * (size_t)k + ccx_of[c]] / x - r.stress[c]));
        }
        es /= smax;
        /* reactions on the three faces X_a = max */
        double P[9], erf = 0, pmax = 0;
        first_piola(F, r.stress, P);
        for (int a = 0; a < 3; a++) {
            double A0 = L[(a + 1) % 3] * L[(a + 2) % 3];
            for (int i = 0; i < 3; i++) {
                pmax = fmax(pmax, fabs(P[3 * i + a] * A0));
                erf = fmax(erf, fabs(frd_face_sum(&f, R, a, hi[a], i) - P[3 * i + a] * A0));
            }
        }
        erf /= pmax;
        double eeq = 0, elat = 0, Pccx = NAN, Pu = NAN;
        if (uni) {
            int a = uni - 1;
            double A0 = L[(a + 1) % 3] * L[(a + 2) % 3], resid = 1;
            double sum = frd_face_sum(&f, R, a, hi[a], a);
            Pu = uniaxial_P(&plan, a, F[4 * a], lat, &resid);
            Pccx = sum / A0;
            eeq = isfinite(Pu) ? fabs(Pccx - Pu) / fabs(Pu) : HUGE_VAL;
            for (int c = 0; c < 3; c++)
                if (c != a) elat = fmax(elat, fabs(r.stress[c]) / fabs(r.stress[a]));
        }
        ninc++;
        worst_s = fmax(worst_s, es);
        worst_rf = fmax(worst_rf, erf);
        worst_eq = fmax(worst_eq, eeq);
        worst_h = fmax(worst_h, h);
        worst_lat = fmax(worst_lat, elat);
        if (out)
            fprintf(out, "%d,%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.3e,%.3e,%.3e,%.3e,%.17g,"
                    "%.17g\n", D->step, D->inc, F[0], F[4], F[8], mat3_det(F), r.stress[0],
                    r.stress[1], r.stress[2], h, es, erf, eeq, Pccx, Pu);
    }
    frd_free(&f);
    if (out) fclose(out);
    if (!ninc) {
        fprintf(stderr, "ccx_compare: %s: no increment with U, RF and S\n", frdpath);
        bad = 1;
    }
    int pass = !bad && worst_s <= tol && worst_rf <= tol && worst_h <= 1e-9 &&
               (!uni || worst_eq <= eqtol);
    printf("%s %s: %s via %s, %d increments: P from RF %.2e, nodal S %.2e (ccx extrapolation "
           "factor 1-%.1e)", pass ? "PASS" : "FAIL", label, mode_name(frame), host, ninc,
           worst_rf, worst_s, worst_x);
    if (uni) printf(", uniaxial equilibrium %.2e (lateral sigma/axial %.1e)", worst_eq, worst_lat);
    printf(", homogeneity %.1e (tol %.0e)\n", worst_h, tol);
    return pass ? 0 : 1;
}
