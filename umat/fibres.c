/* fibres.c: the tension-only fibre ensemble V_1a (6.29), weighted by phi1R:
 *   W = c/2 D:A4:D,  S = 2 c A4:D,  CC = 4 c A4,   c = phi1R c_1b,  D = C - I,
 * with A4 the fourth moments of rho over the tension set {I4 > 1} (sphere.h), computed in
 * the K-frame and pushed by G = P R_K.  No direction can be in tension when the largest
 * eigenvalue of C is <= 1: then nothing is integrated; when the smallest is >= 1 every
 * direction is, and the closed-form full-sphere moments are used. */
#include "internal.h"
#include "sphere.h"
#include "tensor.h"
#include <string.h>

int part_fibres(const cart_plan *pl, const cart_kin *k, int want, double *W, double s[6],
                double t[36], cart_result *diag)
{
    double lam[3];
    diag->I4min = diag->I4max = diag->active = 0.0;
    diag->sphere_points = 0;
    if (pl->c_fib == 0.0) return CART_OK;
    sym_eigenvalues(k->C, lam);
    diag->I4min = lam[0];
    diag->I4max = lam[2];
    if (lam[2] <= 1.0) return CART_OK;

    double D[6], A4[SYM4_N], T[36];
    sphere_C_in_K(pl, k->C, D);
    for (int i = 0; i < 3; i++) D[i] -= 1.0;
    if (lam[0] >= 1.0) sphere_full_moments(&pl->dens, A4);
    else diag->sphere_points = sphere_tension_moments(pl, D, A4);
    sym4_to_voigt(A4, T);
    double A2[6];
    sym4_trace(A4, A2);
    diag->active = A2[0] + A2[1] + A2[2];

    /* A4 : D with tensor-shear D (off-diagonal counted twice) */
    double AD[6], c = pl->c_fib;
    for (int I = 0; I < 6; I++) {
        double v = 0.0;
        for (int J = 0; J < 6; J++) v += T[6 * I + J] * D[J] * (J < 3 ? 1.0 : 2.0);
        AD[I] = v;
    }
    if (want & CART_WANT_ENERGY) *W += 0.5 * c * sym_ddot(AD, D);
    /* pushed by G: the stress as G (A4:D) G^T, the tangent as the moments of G M (no 6x6
     * push matrix) */
    double G[9];
    mat3_mul(k->P, pl->R_K, G);
    if (want & CART_WANT_STRESS) {
        double GS[6];
        sym_push(G, AD, GS);
        for (int I = 0; I < 6; I++) s[I] += 2.0 * c * GS[I];
    }
    if (want & CART_WANT_TANGENT) {
        double A4G[SYM4_N], TQ[36];
        sym4_push(G, A4, A4G);
        sym4_to_voigt(A4G, TQ);
        for (int i = 0; i < 36; i++) t[i] += 4.0 * c * TQ[i];
    }
    return CART_OK;
}
