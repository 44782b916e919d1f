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
