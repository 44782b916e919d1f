/* ccx_darcy: checks a CalculiX Darcy-flow run of the cartilage UMATHT against libcartumat's
 * permeability hook at full precision.
 *
 * The deck: a mechanical step (NLGEOM) that deforms the sample homogeneously with our umat_,
 * then a heat-transfer step ("temperature" = pore pressure p, MPa) in which our umatht_
 * returns FLUX = -K Grad p, K = J F^-1 k F^-T the material permeability at the F that umat_
 * left in STATEV 8-16 (mode CART_TL: CalculiX conducts on the reference configuration).
 * From the binary double .frd (*NODE FILE, DOUBLE):
 *
 *   F        affine fit of the last mechanical DISP block (homogeneity to 1e-9, as ccx_compare);
 *   hand-over SDV 8-16 of the flow step, divided by the extrapolated SDV(2) = 1 (see
 *            ccx_compare.c), against that F: what umatht_ actually read;
 *   p        affine fit p = p0 + G.X of the nodal temperatures NDTEMP: the steady solution of
 *            a homogeneous medium with p given on two faces is exactly linear, so the fit
 *            residual (relative to max |p|) tests ccx's solve with our DFDG;
 *   W        the expected material (reference-configuration) flux W = -K G, with K from
 *            cart_permeability() at the fitted F and a plan built from the deck's mechanical
 *            and thermal PROPS by the public parameter path (not umatht_'s hand-over path);
 *   RFL      reaction heat flux summed over each face X_a = max against -W_a A0 (RFL is what
 *            enters the body at a node; fluid leaves through the face the flux points to);
 *            exact for a homogeneous field with any isoparametric element;
 *   FLUX     ccx's nodal flux (HFL) divided by the nodal SDV(2), against W at every node;
 *   HM       with perm_model = 1 also the closed form K = J k_0(J) C^-1, (7.25), independent
 *            of the hook's code.
 * One PASS/FAIL line; exit status 0 only if every number is within its tolerance.  Deck units
 * (shipped decks: um, uN, MPa, s; K in um^4/(uN s) = 1e-6 mm^4/(N s)). */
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
            "usage: ccx_darcy --deck DECK.inp --frd JOB.frd [options]\n"
            "  --tol T       tolerance of the flux checks, relative (default 1e-8)\n"
            "  --label NAME  name on the summary line (default: the deck file name)\n"
            "  --csv PATH    one row per flow increment (CSV with units)\n"
            "The deck: one cartilage material with *USER MATERIAL, CONSTANTS=21 and\n"
            "*USER MATERIAL, TYPE=THERMAL, CONSTANTS=6; a mechanical step, then a heat-transfer\n"
            "step.  Exit status 0 when every check passes, 1 on a miss, 2 on bad input.\n");
}

/* Holmes-Mow (7.25), written out here independently of umat/permeability.c */
static void holmes_mow_K(const cart_params *p, double phisR, const double F[9], double K[6])
{
    double C[6], Ci[6];
    sym_ata(F, C);
    double J = sqrt(sym_inverse(C, Ci));
    double k0 = p->k0R * pow((J - phisR) / (1.0 - phisR), p->kappa) *
                exp(0.5 * p->perm_M * (J * J - 1.0));
    for (int i = 0; i < 6; i++) K[i] = J * k0 * Ci[i];
}

static double vmax(const double *v, int n)
{
    double m = 0;
    for (int i = 0; i < n; i++) m = fmax(m, fabs(v[i]));
    return m;
}

int main(int argc, char **argv)
{
    const char *deck = NULL, *frdpath = NULL, *label = NULL, *csv = NULL;
    double tol = 1e-8;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        int more = i + 1 < argc;
        if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
            usage(stdout);
            return 0;
        } else if (!strcmp(a, "--deck") && more) deck = argv[++i];
        else if (!strcmp(a, "--frd") && more) frdpath = argv[++i];
        else if (!strcmp(a, "--tol") && more) tol = atof(argv[++i]);
        else if (!strcmp(a, "--label") && more) label = argv[++i];
        else if (!strcmp(a, "--csv") && more) csv = argv[++i];
        else {
            fprintf(stderr, "ccx_darcy: unknown or incomplete option '%s'\n", a);
            usage(stderr);
            return 2;
        }
    }
    if (!deck || !frdpath || !(tol > 0)) {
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
        fprintf(stderr, "ccx_darcy: %s\n", err);
        return 2;
    }
    if (m.ntprops != 6) {
        fprintf(stderr, "ccx_darcy: %s: no *USER MATERIAL, TYPE=THERMAL, CONSTANTS=6\n", deck);
        return 2;
    }
    /* mechanical PROPS, then the permeability fields from the thermal PROPS */
    cart_params p;
    cart_plan plan;
    if (ccx_uniform_plan("ccx_darcy", deck, &m, 1, &p, &plan)) return 2;
    int frame = cart_umat_mode(m.name, strlen(m.name));   /* what umatht_ sees: the full name */

    frd_file f;
    if (frd_read(frdpath, &f, err, sizeof err)) {
        fprintf(stderr, "ccx_darcy: %s\n", err);
        return 2;
    }
    double lo[3], hi[3];
    frd_bbox(&f, lo, hi);
    double L[3] = {hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]};
    double size = fmax(L[0], fmax(L[1], L[2]));
    int rc = 0;

    /* the mechanical state: the last DISP block */
    const frd_block *D = NULL;
    for (int b = 0; b < f.nblock; b++)
        if (!strcmp(f.block[b].name, "DISP")) D = &f.block[b];
    if (!D || D->ncomp < 3) {
        fprintf(stderr, "ccx_darcy: %s: no DISP block (mechanical step with *NODE FILE U)\n", frdpath);
        frd_free(&f);
        return 2;
    }
    double *pt = malloc(sizeof(double) * (size_t)f.nnode);
    if (!pt) {
        fprintf(stderr, "ccx_darcy: out of memory\n");
        return 2;
    }
    double F[9];
    double hom = ccx_fit_F(f.nnode, f.X, D->val, D->ncomp, F) / size;
    cart_perm_result kr;
    if (cart_permeability(&plan, F, 0, &kr) != CART_OK) {
        fprintf(stderr, "ccx_darcy: cart_permeability at the fitted F: %s\n",
                cart_status_name(kr.status));
        return 1;
    }
    double Khm[6];
    holmes_mow_K(&p, plan.phisR, F, Khm);
    double ehm = 0;
    if (p.perm_model == CART_PERM_HM) {
        for (int i = 0; i < 6; i++) ehm = fmax(ehm, fabs(Khm[i] - kr.K[i]));
        ehm /= vmax(kr.K, 6);
    }

    FILE *out = NULL;
    if (csv) {
        out = fopen(csv, "w");
        if (!out) {
            fprintf(stderr, "ccx_darcy: %s: cannot write\n", csv);
            return 2;
        }
        fprintf(out, "step,increment,F11 (-),F22 (-),F33 (-),J (-),K11 (deck length^4/(force s)),"
                "K22 (same),K33 (same),Gp1 (MPa/length),Gp2 (MPa/length),Gp3 (MPa/length),"
                "W1 (length/s),W2 (length/s),W3 (length/s),W1_rfl (length/s),W2_rfl (length/s),"
                "W3_rfl (length/s),p_linearity (-),handover_err (-),rfl_err (-),flux_err (-)\n");
    }
    static const int vo[3][3] = {{0, 3, 4}, {3, 1, 5}, {4, 5, 2}};
    double worst_lin = 0, worst_ho = 0, worst_rfl = 0, worst_fl = 0, worst_x = 0;
    double Glast[3] = {0, 0, 0};
    int ninc = 0;
    for (int b = 0; b < f.nblock; b++) {
        const frd_block *T = &f.block[b];
        if (strcmp(T->name, "NDTEMP")) continue;
        const frd_block *R = frd_find_block(&f, "RFL", T->step, T->inc);
        const frd_block *Q = frd_find_block(&f, "FLUX", T->step, T->inc);
        const frd_block *V = frd_find_block(&f, "SDV", T->step, T->inc);
        if (!R || !Q || !V || Q->ncomp < 3 || V->ncomp < 16) {
            fprintf(stderr, "ccx_darcy: %s: step %d increment %d lacks NT, RFL, HFL or SDV(1..16)\n",
                    frdpath, T->step, T->inc);
            rc = 1;
            continue;
        }
        for (int k = 0; k < f.nnode; k++) pt[k] = T->val[(size_t)T->ncomp * k];
        double G[3], p0;
        double lin = ccx_fit_affine(f.nnode, f.X, pt, 1, 1, G, &p0) / fmax(vmax(pt, f.nnode), 1e-300);
        double W[3];
        for (int i = 0; i < 3; i++) {
            W[i] = 0;
            for (int j = 0; j < 3; j++) W[i] -= kr.K[vo[i][j]] * G[j];
        }
        double wmax = vmax(W, 3);
        /* hand-over and nodal flux, both through the extrapolated SDV(2) = 1 */
        double eho = 0, efl = 0;
        for (int k = 0; k < f.nnode; k++) {
            double x = V->val[(size_t)V->ncomp * k + 1];
            worst_x = fmax(worst_x, fabs(1.0 - x));
            if (!(fabs(1.0 - x) < 0.01)) {
                fprintf(stderr, "ccx_darcy: node %d: SDV(2) = %g in the flow step, not 1: no "
                        "hand-over from our umat_?\n", f.id[k], x);
                rc = 1;
                break;
            }
            for (int c = 0; c < 9; c++)
                eho = fmax(eho, fabs(V->val[(size_t)V->ncomp * k + 7 + c] / x - F[c]));
            for (int i = 0; i < 3; i++)
                efl = fmax(efl, fabs(Q->val[(size_t)Q->ncomp * k + i] / x - W[i]));
        }
        efl /= wmax;
        /* reactions: what enters at face X_a = max is -W_a A0 */
        double Wr[3], erfl = 0;
        for (int a = 0; a < 3; a++) {
            double A0 = L[(a + 1) % 3] * L[(a + 2) % 3];
            Wr[a] = -frd_face_sum(&f, R, a, hi[a], 0) / A0;
            erfl = fmax(erfl, fabs(Wr[a] - W[a]));
        }
        erfl /= wmax;
        if (!(wmax > 0)) {
            fprintf(stderr, "ccx_darcy: step %d increment %d: no pressure gradient\n", T->step, T->inc);
            rc = 1;
        }
        ninc++;
        worst_lin = fmax(worst_lin, lin);
        worst_ho = fmax(worst_ho, eho);
        worst_rfl = fmax(worst_rfl, erfl);
        worst_fl = fmax(worst_fl, efl);
        memcpy(Glast, G, sizeof G);
        if (out)
            fprintf(out, "%d,%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,"
                    "%.17g,%.17g,%.17g,%.17g,%.17g,%.3e,%.3e,%.3e,%.3e\n", T->step, T->inc, F[0],
                    F[4], F[8], kr.J, kr.K[0], kr.K[1], kr.K[2], G[0], G[1], G[2], W[0], W[1],
                    W[2], Wr[0], Wr[1], Wr[2], lin, eho, erfl, efl);
    }
    if (out) fclose(out);
    free(pt);
    frd_free(&f);
    if (!ninc) {
        fprintf(stderr, "ccx_darcy: %s: no flow increment (NDTEMP block)\n", frdpath);
        rc = 1;
    }
    /* the flow direction: the largest pressure-gradient component; K along it, relative to
     * Holmes-Mow alone (fibre effect) */
    int fa = 0;
    for (int a = 1; a < 3; a++)
        if (fabs(Glast[a]) > fabs(Glast[fa])) fa = a;
    double Kf = kr.K[fa], Kfhm = Khm[fa];
    static const char *model[3] = {"const", "Holmes-Mow", "fibre"};
    int pass = !rc && worst_rfl <= tol && worst_fl <= tol && worst_ho <= tol && worst_lin <= 1e-9 &&
               hom <= 1e-9 && ehm <= 1e-12;
    printf("%s %s: UMATHT %s (%s), b = %g, %d flow increment(s), J = %.6f: K_%d%d = %.10g "
           "(%.4f x Holmes-Mow); flux from RFL %.2e, nodal flux %.2e, hand-over F %.1e, "
           "p linearity %.1e, homogeneity %.1e", pass ? "PASS" : "FAIL", label, model[p.perm_model],
           frame == CART_FRAME_MATERIAL ? "CART_TL: -K Grad p" : "not CART_TL", p.b, ninc, kr.J,
           fa + 1, fa + 1, Kf, Kf / Kfhm, worst_rfl, worst_fl, worst_ho, worst_lin, hom);
    if (p.perm_model == CART_PERM_HM) printf(", closed form (7.25) %.1e", ehm);
    printf(" (tol %.0e)\n", tol);
    return pass ? 0 : 1;
}
