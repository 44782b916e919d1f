/* sphere.c: the K-frame of C and the dispatch between the tension-set rules; the moment
 * algebra they share is umat/moments.c. */
#include "sphere.h"
#include "tensor.h"
#include <string.h>

void sphere_C_in_K(const cart_plan *plan, const double C[6], double CK[6])
{
    double Rt[9];
    mat3_transpose(plan->R_K, Rt);
    sym_push(Rt, C, CK);
}

int sphere_tension_moments(const cart_plan *plan, const double D[6], double A4[SYM4_N])
{
    if (plan->sphere == CART_SPHERE_DESIGN) return sphere_design(plan, D, A4);
    return sphere_meridian(plan, D, A4);
}
