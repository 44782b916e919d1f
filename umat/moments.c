/* moments.c: the algebra of the 15 fourth moments of the orientation density (umat/sphere.h):
 * their closed form over the whole sphere, their 6x6 Voigt matrix and their trace.  Shared by
 * the fibre rules (sphere_meridian.c, sphere_design.c), the fibre part (fibres.c) and the
 * structure integral of the permeability. */
#include "sphere.h"
#include <string.h>

void sphere_full_moments(const cart_density *d, double A4[SYM4_N])
{
    /* M = (sin T cos p, sin T sin p, cos T); rho depends on T only.  Averages over p:
     * <cos^2> = 1/2, <cos^4> = 3/8, <cos^2 sin^2> = 1/8; over T: E2, E4, and
     * <sin^2 cos^2> = E2 - E4, <sin^4> = 1 - 2 E2 + E4. */
    double s4 = 1.0 - 2.0 * d->E2 + d->E4, s2c2 = d->E2 - d->E4;
    memset(A4, 0, SYM4_N * sizeof A4[0]);
    A4[sym4_index(0, 0)] = d->E4;
    A4[sym4_index(2, 0)] = 0.5 * s2c2;
    A4[sym4_index(2, 2)] = 0.5 * s2c2;
    A4[sym4_index(4, 0)] = 0.375 * s4;
    A4[sym4_index(4, 2)] = 0.125 * s4;
    A4[sym4_index(4, 4)] = 0.375 * s4;
}

/* Moment index of the Voigt pair (I, J): the index multiset {i, j, k, l} of (I, J) has
 * exponents (e1, e2, e3) of (M1, M2, M3), and its moment is sym4_index(e1 + e2, e2).  A
 * constant table, because sym4_to_voigt runs on every material-point call;
 * test_sphere checks it against that definition. */
const unsigned char sym4_of_voigt[36] = {10, 12, 3, 11, 6, 7, 12, 14, 5, 13, 8, 9, 3, 5, 0, 4, 1, 2, 11, 13, 4, 12, 7, 8, 6, 8, 1, 7, 3, 4, 7, 9, 2, 8, 4, 5};

void sym4_to_voigt(const double A4[SYM4_N], double T[36])
{
    for (int k = 0; k < 36; k++) T[k] = A4[sym4_of_voigt[k]];
}

void sym4_trace(const double A4[SYM4_N], double A2[6])
{
    /* A2_ab = sum_c A4_abcc: the moments of (I, cc), c = 1, 2, 3 */
    for (int I = 0; I < 6; I++)
        A2[I] = A4[sym4_of_voigt[6 * I]] + A4[sym4_of_voigt[6 * I + 1]] + A4[sym4_of_voigt[6 * I + 2]];
}

/* The moments of G M, from those of M (A4 -> A4' with A4'_abcd = G_aA G_bB G_cC G_dD A4_ABCD,
 * what Q T Q^T is in Voigt form, Q the Voigt push of G), one index at a time on the
 * symmetric parts only: 90 + 108 + 90 + 45 products instead of 2 x 216 for the 6x6 push and
 * 72 for Q.  With the Voigt pairs p = (a, b), a <= b, in Voigt order and the index triples
 * t = (j <= k <= l) in lexicographic order:
 *   B[a][t]  = sum_i G_ai A4({i} u t)                (T1[t][i] = the moment of {i} u t)
 *   C[p][q]  = sum_j G_bj B[a][{j} u q]              (symmetric in a, b and in q)
 *   E[m][l]  = sum_k G_ck C[p][(k, l)]               for the 10 (p, c) with a <= b <= c
 *   out[idx] = sum_l G_dl E[(a, b, c)][l]            for the 15 a <= b <= c <= d
 * written out (generated from those index tables: a loop over them costs four times the
 * products in index arithmetic).  test_sphere checks the push against the 6x6 one. */
void sym4_push(const double G[9], const double A4[SYM4_N], double out[SYM4_N])
{
    double B[3][10], C[6][6], E[10][3];
    B[0][0] = G[0] * A4[10] + G[1] * A4[11] + G[2] * A4[6];
    B[0][1] = G[0] * A4[11] + G[1] * A4[12] + G[2] * A4[7];
    B[0][2] = G[0] * A4[6] + G[1] * A4[7] + G[2] * A4[3];
    B[0][3] = G[0] * A4[12] + G[1] * A4[13] + G[2] * A4[8];
    B[0][4] = G[0] * A4[7] + G[1] * A4[8] + G[2] * A4[4];
    B[0][5] = G[0] * A4[3] + G[1] * A4[4] + G[2] * A4[1];
    B[0][6] = G[0] * A4[13] + G[1] * A4[14] + G[2] * A4[9];
    B[0][7] = G[0] * A4[8] + G[1] * A4[9] + G[2] * A4[5];
    B[0][8] = G[0] * A4[4] + G[1] * A4[5] + G[2] * A4[2];
    B[0][9] = G[0] * A4[1] + G[1] * A4[2] + G[2] * A4[0];
    B[1][0] = G[3] * A4[10] + G[4] * A4[11] + G[5] * A4[6];
    B[1][1] = G[3] * A4[11] + G[4] * A4[12] + G[5] * A4[7];
    B[1][2] = G[3] * A4[6] + G[4] * A4[7] + G[5] * A4[3];
    B[1][3] = G[3] * A4[12] + G[4] * A4[13] + G[5] * A4[8];
    B[1][4] = G[3] * A4[7] + G[4] * A4[8] + G[5] * A4[4];
    B[1][5] = G[3] * A4[3] + G[4] * A4[4] + G[5] * A4[1];
    B[1][6] = G[3] * A4[13] + G[4] * A4[14] + G[5] * A4[9];
    B[1][7] = G[3] * A4[8] + G[4] * A4[9] + G[5] * A4[5];
    B[1][8] = G[3] * A4[4] + G[4] * A4[5] + G[5] * A4[2];
    B[1][9] = G[3] * A4[1] + G[4] * A4[2] + G[5] * A4[0];
    B[2][0] = G[6] * A4[10] + G[7] * A4[11] + G[8] * A4[6];
    B[2][1] = G[6] * A4[11] + G[7] * A4[12] + G[8] * A4[7];
    B[2][2] = G[6] * A4[6] + G[7] * A4[7] + G[8] * A4[3];
    B[2][3] = G[6] * A4[12] + G[7] * A4[13] + G[8] * A4[8];
    B[2][4] = G[6] * A4[7] + G[7] * A4[8] + G[8] * A4[4];
    B[2][5] = G[6] * A4[3] + G[7] * A4[4] + G[8] * A4[1];
    B[2][6] = G[6] * A4[13] + G[7] * A4[14] + G[8] * A4[9];
    B[2][7] = G[6] * A4[8] + G[7] * A4[9] + G[8] * A4[5];
    B[2][8] = G[6] * A4[4] + G[7] * A4[5] + G[8] * A4[2];
    B[2][9] = G[6] * A4[1] + G[7] * A4[2] + G[8] * A4[0];
    C[0][0] = G[0] * B[0][0] + G[1] * B[0][1] + G[2] * B[0][2];
    C[0][1] = G[0] * B[0][3] + G[1] * B[0][6] + G[2] * B[0][7];
    C[0][2] = G[0] * B[0][5] + G[1] * B[0][8] + G[2] * B[0][9];
    C[0][3] = G[0] * B[0][1] + G[1] * B[0][3] + G[2] * B[0][4];
    C[0][4] = G[0] * B[0][2] + G[1] * B[0][4] + G[2] * B[0][5];
    C[0][5] = G[0] * B[0][4] + G[1] * B[0][7] + G[2] * B[0][8];
    C[1][0] = G[3] * B[1][0] + G[4] * B[1][1] + G[5] * B[1][2];
    C[1][1] = G[3] * B[1][3] + G[4] * B[1][6] + G[5] * B[1][7];
    C[1][2] = G[3] * B[1][5] + G[4] * B[1][8] + G[5] * B[1][9];
    C[1][3] = G[3] * B[1][1] + G[4] * B[1][3] + G[5] * B[1][4];
    C[1][4] = G[3] * B[1][2] + G[4] * B[1][4] + G[5] * B[1][5];
    C[1][5] = G[3] * B[1][4] + G[4] * B[1][7] + G[5] * B[1][8];
    C[2][0] = G[6] * B[2][0] + G[7] * B[2][1] + G[8] * B[2][2];
    C[2][1] = G[6] * B[2][3] + G[7] * B[2][6] + G[8] * B[2][7];
    C[2][2] = G[6] * B[2][5] + G[7] * B[2][8] + G[8] * B[2][9];
    C[2][3] = G[6] * B[2][1] + G[7] * B[2][3] + G[8] * B[2][4];
    C[2][4] = G[6] * B[2][2] + G[7] * B[2][4] + G[8] * B[2][5];
    C[2][5] = G[6] * B[2][4] + G[7] * B[2][7] + G[8] * B[2][8];
    C[3][0] = G[3] * B[0][0] + G[4] * B[0][1] + G[5] * B[0][2];
    C[3][1] = G[3] * B[0][3] + G[4] * B[0][6] + G[5] * B[0][7];
    C[3][2] = G[3] * B[0][5] + G[4] * B[0][8] + G[5] * B[0][9];
    C[3][3] = G[3] * B[0][1] + G[4] * B[0][3] + G[5] * B[0][4];
    C[3][4] = G[3] * B[0][2] + G[4] * B[0][4] + G[5] * B[0][5];
    C[3][5] = G[3] * B[0][4] + G[4] * B[0][7] + G[5] * B[0][8];
    C[4][0] = G[6] * B[0][0] + G[7] * B[0][1] + G[8] * B[0][2];
    C[4][1] = G[6] * B[0][3] + G[7] * B[0][6] + G[8] * B[0][7];
    C[4][2] = G[6] * B[0][5] + G[7] * B[0][8] + G[8] * B[0][9];
    C[4][3] = G[6] * B[0][1] + G[7] * B[0][3] + G[8] * B[0][4];
    C[4][4] = G[6] * B[0][2] + G[7] * B[0][4] + G[8] * B[0][5];
    C[4][5] = G[6] * B[0][4] + G[7] * B[0][7] + G[8] * B[0][8];
    C[5][0] = G[6] * B[1][0] + G[7] * B[1][1] + G[8] * B[1][2];
    C[5][1] = G[6] * B[1][3] + G[7] * B[1][6] + G[8] * B[1][7];
    C[5][2] = G[6] * B[1][5] + G[7] * B[1][8] + G[8] * B[1][9];
    C[5][3] = G[6] * B[1][1] + G[7] * B[1][3] + G[8] * B[1][4];
    C[5][4] = G[6] * B[1][2] + G[7] * B[1][4] + G[8] * B[1][5];
    C[5][5] = G[6] * B[1][4] + G[7] * B[1][7] + G[8] * B[1][8];
    E[0][0] = G[6] * C[2][0] + G[7] * C[2][3] + G[8] * C[2][4];
    E[0][1] = G[6] * C[2][3] + G[7] * C[2][1] + G[8] * C[2][5];
    E[0][2] = G[6] * C[2][4] + G[7] * C[2][5] + G[8] * C[2][2];
    E[1][0] = G[6] * C[4][0] + G[7] * C[4][3] + G[8] * C[4][4];
    E[1][1] = G[6] * C[4][3] + G[7] * C[4][1] + G[8] * C[4][5];
    E[1][2] = G[6] * C[4][4] + G[7] * C[4][5] + G[8] * C[4][2];
    E[2][0] = G[6] * C[5][0] + G[7] * C[5][3] + G[8] * C[5][4];
    E[2][1] = G[6] * C[5][3] + G[7] * C[5][1] + G[8] * C[5][5];
    E[2][2] = G[6] * C[5][4] + G[7] * C[5][5] + G[8] * C[5][2];
    E[3][0] = G[6] * C[0][0] + G[7] * C[0][3] + G[8] * C[0][4];
    E[3][1] = G[6] * C[0][3] + G[7] * C[0][1] + G[8] * C[0][5];
    E[3][2] = G[6] * C[0][4] + G[7] * C[0][5] + G[8] * C[0][2];
    E[4][0] = G[6] * C[3][0] + G[7] * C[3][3] + G[8] * C[3][4];
    E[4][1] = G[6] * C[3][3] + G[7] * C[3][1] + G[8] * C[3][5];
    E[4][2] = G[6] * C[3][4] + G[7] * C[3][5] + G[8] * C[3][2];
    E[5][0] = G[6] * C[1][0] + G[7] * C[1][3] + G[8] * C[1][4];
    E[5][1] = G[6] * C[1][3] + G[7] * C[1][1] + G[8] * C[1][5];
    E[5][2] = G[6] * C[1][4] + G[7] * C[1][5] + G[8] * C[1][2];
    E[6][0] = G[0] * C[0][0] + G[1] * C[0][3] + G[2] * C[0][4];
    E[6][1] = G[0] * C[0][3] + G[1] * C[0][1] + G[2] * C[0][5];
    E[6][2] = G[0] * C[0][4] + G[1] * C[0][5] + G[2] * C[0][2];
    E[7][0] = G[3] * C[0][0] + G[4] * C[0][3] + G[5] * C[0][4];
    E[7][1] = G[3] * C[0][3] + G[4] * C[0][1] + G[5] * C[0][5];
    E[7][2] = G[3] * C[0][4] + G[4] * C[0][5] + G[5] * C[0][2];
    E[8][0] = G[3] * C[3][0] + G[4] * C[3][3] + G[5] * C[3][4];
    E[8][1] = G[3] * C[3][3] + G[4] * C[3][1] + G[5] * C[3][5];
    E[8][2] = G[3] * C[3][4] + G[4] * C[3][5] + G[5] * C[3][2];
    E[9][0] = G[3] * C[1][0] + G[4] * C[1][3] + G[5] * C[1][4];
    E[9][1] = G[3] * C[1][3] + G[4] * C[1][1] + G[5] * C[1][5];
    E[9][2] = G[3] * C[1][4] + G[4] * C[1][5] + G[5] * C[1][2];
    out[0] = G[6] * E[0][0] + G[7] * E[0][1] + G[8] * E[0][2];
    out[1] = G[6] * E[1][0] + G[7] * E[1][1] + G[8] * E[1][2];
    out[2] = G[6] * E[2][0] + G[7] * E[2][1] + G[8] * E[2][2];
    out[3] = G[6] * E[3][0] + G[7] * E[3][1] + G[8] * E[3][2];
    out[4] = G[6] * E[4][0] + G[7] * E[4][1] + G[8] * E[4][2];
    out[5] = G[6] * E[5][0] + G[7] * E[5][1] + G[8] * E[5][2];
    out[6] = G[6] * E[6][0] + G[7] * E[6][1] + G[8] * E[6][2];
    out[7] = G[6] * E[7][0] + G[7] * E[7][1] + G[8] * E[7][2];
    out[8] = G[6] * E[8][0] + G[7] * E[8][1] + G[8] * E[8][2];
    out[9] = G[6] * E[9][0] + G[7] * E[9][1] + G[8] * E[9][2];
    out[10] = G[0] * E[6][0] + G[1] * E[6][1] + G[2] * E[6][2];
    out[11] = G[3] * E[6][0] + G[4] * E[6][1] + G[5] * E[6][2];
    out[12] = G[3] * E[7][0] + G[4] * E[7][1] + G[5] * E[7][2];
    out[13] = G[3] * E[8][0] + G[4] * E[8][1] + G[5] * E[8][2];
    out[14] = G[3] * E[9][0] + G[4] * E[9][1] + G[5] * E[9][2];
}
