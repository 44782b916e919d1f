/* sphere_order.c: the order of each sphere rule from the tolerance and b.  The constants
 * are fitted to convergence studies (worst case over random deformations), so that the
 * relative error stays below the tolerance; for the fibre moments the check is
 * verification/bench_sphere.c --calibrate. */
#include "internal.h"
#include "gauss.h"
#include <math.h>

/* Structure integral z(C): Gauss points in Theta over the hemisphere (2x that in phi).
 * The integrand rho A / I4 is smooth; it sharpens with the anisotropy kappa = lambda_max /
 * lambda_min of C (through 1/I4) and with |b| (through rho).  Fitted to the convergence of
 * Z and dZ/dC (relative error <= tol/4) over 30 random rotations per (kappa, b), kappa in
 * [1.2, 16], |b| <= 50, tol in [1e-12, 1e-6] (see umat/README.md). */
int cart_z_order(const cart_plan *pl, double kappa)
{
    if (pl->z_fixed) return pl->z_fixed;
    /* kappa is infinite when the smallest eigenvalue of C underflows, NaN if C is not finite:
     * both get the largest order, and the double is clamped before it becomes an int */
    if (!(kappa < HUGE_VAL)) return 64;
    double d = pl->z_digits, lk = log2(kappa > 1.0 ? kappa : 1.0);
    double ab = fmin(fabs(pl->dens.b), 12.0);
    double nk = d * (1.0 + 0.75 * lk) + 2.0 + 2.0 * lk;
    double nb = d * (1.0 + 0.0375 * ab) + 2.0 + 0.625 * ab;
    double n = ceil(fmax(nk, nb));
    if (!(n < 64.0)) return 64;   /* also NaN */
    return n < 4.0 ? 4 : (int)n;
}

static int pow2_at_least(int n)
{
    int p = 4;
    while (p < n && p < CC_NMAX) p *= 2;
    return p;
}

void cart_sphere_order(const cart_params *p, double b, cart_plan *pl)
{
    pl->z_fixed = p->z_order;
    pl->z_digits = fmax(1.0, log10(1.0 / p->z_tol));
    double tol = p->sphere_tol;
    pl->tol = tol;
    /* density support of the Gauss rule in Theta (fixed order): directions where
     * rho / rho_max < tol^2 / 100 are not integrated */
    pl->clip = log(100.0 / (tol * tol));
    pl->theta_piece = M_PI;
    if (p->sphere == CART_SPHERE_DESIGN) {
        pl->n_design = p->sphere_order ? p->sphere_order : (int)fmin(1e7, 1.0 / tol);
        return;
    }
    if (p->sphere_order) {
        /* fixed order: no adaptivity (convergence studies) */
        pl->n_theta = p->sphere_order > GAUSS_NMAX ? GAUSS_NMAX : p->sphere_order;
        pl->n_phi = pow2_at_least(p->sphere_order);
        pl->phi_adapt = 0;
        return;
    }
    /* Theta: closed form (sphere_meridian.c), no order to choose */
    pl->n_theta = 0;
    /* phi: nested rules doubled until two levels agree, from 8 nodes for a broad density
     * and from 16 for |b| > 4: from 8, a narrow density (b = -50) could make the first two
     * levels agree before they resolve it (bench_sphere --calibrate) */
    pl->n_phi = fabs(b) <= 4.0 ? 8 : 16;
    pl->phi_adapt = 1;
}
