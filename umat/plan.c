/* plan.c: from parameters and depth to what one material point computes.  An effect that
 * is off leaves a zero coefficient in the plan, and the kernel skips the part entirely. */
#include "density.h"
#include "internal.h"
#include <math.h>
#include <stdio.h>
#include <string.h>

double cart_depth_from_coords(const cart_params *p, const double X[3])
{
    int ax = (p->depth_axis >= 1 && p->depth_axis <= 3) ? p->depth_axis - 1 : 2;
    double xi = (X[ax] - p->z_bone) / p->thickness;
    if (!(xi >= 0.0)) xi = 0.0;   /* also catches NaN */
    if (xi > 1.0) xi = 1.0;
    return xi;
}

static double b_at(const cart_params *p, double xi)
{
    if (!p->depth_b) return p->b;
    if (xi <= p->b_xi[0]) return p->b_val[0];
    for (int i = 1; i < p->nb; i++)
        if (xi <= p->b_xi[i]) {
            double t = (xi - p->b_xi[i - 1]) / (p->b_xi[i] - p->b_xi[i - 1]);
            return p->b_val[i - 1] + t * (p->b_val[i] - p->b_val[i - 1]);
        }
    return p->b_val[p->nb - 1];
}

/* Orthonormal K-frame, columns e1', e2', K; e1' from the coordinate axis least aligned with K. */
static void k_frame(const cart_params *p, double R[9])
{
    double K[3] = {p->K[0], p->K[1], p->K[2]};
    /* scale by the largest component first: |K|^2 of a finite K may overflow (1e227) or
     * underflow (1e-170) although K has a direction; only K = 0 0 0 means the depth axis
     * (cart_params_check has rejected a non-finite K) */
    double amax = fmax(fabs(K[0]), fmax(fabs(K[1]), fabs(K[2])));
    if (!(amax > 0.0) || !isfinite(amax)) {
        K[0] = K[1] = K[2] = 0.0;
        K[(p->depth_axis >= 1 && p->depth_axis <= 3) ? p->depth_axis - 1 : 2] = 1.0;
        amax = 1.0;
    }
    for (int i = 0; i < 3; i++) K[i] /= amax;
    double n = sqrt(K[0] * K[0] + K[1] * K[1] + K[2] * K[2]);   /* in [1, sqrt 3] */
    for (int i = 0; i < 3; i++) K[i] /= n;
    int m = 0;
    for (int i = 1; i < 3; i++)
        if (fabs(K[i]) < fabs(K[m])) m = i;
    double a[3] = {0, 0, 0};
    a[m] = 1.0;
    double e1[3] = {a[1] * K[2] - a[2] * K[1], a[2] * K[0] - a[0] * K[2], a[0] * K[1] - a[1] * K[0]};
    double n1 = sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]);
    for (int i = 0; i < 3; i++) e1[i] /= n1;
    double e2[3] = {K[1] * e1[2] - K[2] * e1[1], K[2] * e1[0] - K[0] * e1[2], K[0] * e1[1] - K[1] * e1[0]};
    for (int i = 0; i < 3; i++) {
        R[3 * i + 0] = e1[i];
        R[3 * i + 1] = e2[i];
        R[3 * i + 2] = K[i];
    }
}

/* k_0R(xi) of (7.50)-(7.51): the local composition read as a deformation of the
 * homogeneous tissue (phi_sR,hom = phi0R + phi1R, the depth averages). */
double cart_k0R_at(const cart_params *p, double phisR_xi, double phis_hom)
{
    double eR = (1.0 - phisR_xi) / phisR_xi;
    double Jx = (1.0 + eR) / (1.0 + p->e_Rhom);
    double base = (Jx - phis_hom) / (1.0 - phis_hom);
    if (!(base > 0.0)) return 0.0;
    return p->k0R * pow(base, p->kappa) * exp(0.5 * p->perm_M * (Jx * Jx - 1.0));
}

/* Every constant of a plan is finite, or CART_E_PARAM: cart_params_check bounds them over the
 * depth range, this is the last word (also for the UMATHT hand-over, which it does not see). */
static int plan_finite(const cart_plan *pl, char *err, size_t errlen)
{
    const double v[] = {pl->phi0R, pl->phi1R, pl->phisR, pl->alpha, pl->a1, pl->a2, pl->beta,
                        pl->penalty_w, pl->J_crit, pl->r, pl->c_fib, pl->c1b, pl->dens.a,
                        pl->dens.norm, pl->dens.E2, pl->dens.E4, pl->tol, pl->clip, pl->k0R,
                        pl->perm_M, pl->kappa, pl->z_digits, pl->R_K[0], pl->R_K[1], pl->R_K[2],
                        pl->R_K[3], pl->R_K[4], pl->R_K[5], pl->R_K[6], pl->R_K[7], pl->R_K[8]};
    static const char *const name[] = {"phi0R(xi)", "phi1R(xi)", "phi_sR(xi)", "alpha", "a1",
                                       "a2", "beta", "penalty weight", "J_crit", "r", "c_fib",
                                       "c1b", "density a", "density norm", "density E2",
                                       "density E4", "sphere_tol", "density clip", "k0R(xi)",
                                       "M", "kappa", "z_tol digits", "K frame", "K frame",
                                       "K frame", "K frame", "K frame", "K frame", "K frame",
                                       "K frame", "K frame"};
    _Static_assert(sizeof v / sizeof v[0] == sizeof name / sizeof name[0], "names");
    /* the common case in one sweep: v * 0 is 0 for finite v, NaN for inf and NaN */
    double z = 0.0;
    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++) z += v[i] * 0.0;
    if (z == 0.0) return CART_OK;
    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++)
        if (!isfinite(v[i])) {
            snprintf(err, errlen, "derived constant %s = %g at depth xi = %g is not finite "
                     "(parameters out of the range where the model is defined)", name[i], v[i],
                     pl->xi);
            return CART_E_PARAM;
        }
    return CART_OK;
}

/* The part of a plan both builders share (the solid's and the UMATHT hand-over's): density
 * and K-frame at concentration b, rule orders, permeability; pl->phisR is already set. */
static int plan_orientation_perm(cart_plan *pl, const cart_params *p, double b, double phisR_hom,
                                 char *err, size_t errlen)
{
    density_init(&pl->dens, b);
    k_frame(p, pl->R_K);
    cart_sphere_order(p, b, pl);
    pl->perm_model = p->perm_model;
    pl->k0R = p->depth_k ? cart_k0R_at(p, pl->phisR, phisR_hom) : p->k0R;
    pl->perm_M = p->perm_M;
    pl->kappa = p->kappa;
    return plan_finite(pl, err, errlen);
}

int cart_plan_init(cart_plan *pl, const cart_params *p, double xi, char *err, size_t errlen)
{
    int rc = cart_params_check(p, err, errlen);
    if (rc) return rc;
    return cart_plan_build(pl, p, xi, err, errlen);
}

/* The plan from parameters that cart_params_check has already accepted (the UMAT's PROPS go
 * through cart_params_from_props, which checks them: checking again would be work done twice
 * on every call).  Still rejects what depends on xi. */
int cart_plan_build(cart_plan *pl, const cart_params *p, double xi, char *err, size_t errlen)
{
    if (!(xi >= 0.0 && xi <= 1.0)) {
        snprintf(err, errlen, "depth xi = %.17g is outside [0, 1]", xi);
        return CART_E_PARAM;
    }
    memset(pl, 0, sizeof *pl);
    pl->xi = xi;
    double phi0 = p->phi0R, phi1 = p->phi1R, s0 = 1.0, s1 = 1.0;
    if (p->depth_comp) {
        s0 = cart_phi0_shape(xi) / cart_phi0_shape_mean;
        s1 = cart_phi1_shape(xi) / cart_phi1_shape_mean;
        phi0 *= s0;
        phi1 *= s1;
    }
    pl->phi0R = phi0;
    pl->phi1R = phi1;
    pl->phisR = phi0 + phi1;

    /* Holmes-Mow (7.6), (7.48): H_A0 = H_A0exp / phi0R,hom */
    double HA = p->H_A0exp / p->phi0R, nu = p->nu0;
    double lam = HA * nu / (1.0 - nu), mu = HA * (1.0 - 2.0 * nu) / (2.0 * (1.0 - nu));
    pl->beta = p->beta;
    pl->a1 = p->beta * (2.0 * mu - lam) / (2.0 * mu + lam);
    pl->a2 = p->beta * lam / (2.0 * mu + lam);
    double alpha_hom = HA / (4.0 * p->beta);
    /* depth scaling (7.40)-(7.43); the isotropic fibre part shares the matrix parameters */
    double alpha0 = alpha_hom * pow(s0, 2.0 * p->beta);
    double alpha1 = alpha_hom * pow(s1, 2.0 * p->beta);
    pl->alpha = phi0 * alpha0 + (p->fibres >= CART_FIBRES_ISO ? phi1 * alpha1 : 0.0);

    if (p->J_crit <= pl->phisR) {
        snprintf(err, errlen, "parameter J_crit = %.17g must exceed phi_sR(xi = %g) = %.17g",
                 p->J_crit, xi, pl->phisR);
        return CART_E_PARAM;
    }
    pl->penalty_w = p->penalty ? pl->phisR : 0.0;
    pl->J_crit = p->J_crit;
    pl->q2 = (int)(2.0 * p->q);
    pl->r = p->r;

    pl->c1b = p->c1b > 0.0 ? p->c1b : cart_c1b_derived(p);
    pl->c_fib = (p->fibres == CART_FIBRES_FULL) ? phi1 * pl->c1b : 0.0;

    pl->sphere = p->sphere;
    return plan_orientation_perm(pl, p, b_at(p, xi), p->phi0R + p->phi1R, err, errlen);
}

int cart_perm_plan_init(cart_plan *pl, const cart_params *p, double phi1R, double phisR, double b,
                        const double K[3], double phisR_hom, char *err, size_t errlen)
{
    cart_params d;   /* only the permeability part of p is checked here */
    cart_params_default(&d);
    cart_params_copy_perm(&d, p);
    int rc = cart_params_check(&d, err, errlen);
    if (rc) return rc;
    if (!(phi1R >= 0.0 && phisR > phi1R && phisR < 1.0 && phisR_hom > 0.0 && phisR_hom < 1.0) ||
        !(fabs(b) <= 1000.0) || !isfinite(K[0] + K[1] + K[2])) {
        snprintf(err, errlen, "permeability hand-over invalid: phi1R = %g, phisR = %g, b = %g, "
                 "phisR_hom = %g (STATEV from the UMAT missing?)", phi1R, phisR, b, phisR_hom);
        return CART_E_PARAM;
    }
    memset(pl, 0, sizeof *pl);
    pl->phi1R = phi1R;
    pl->phisR = phisR;
    pl->phi0R = phisR - phi1R;
    d.K[0] = K[0];
    d.K[1] = K[1];
    d.K[2] = K[2];
    if (K[0] == 0.0 && K[1] == 0.0 && K[2] == 0.0) {
        snprintf(err, errlen, "permeability hand-over invalid: K = 0 0 0");
        return CART_E_PARAM;
    }
    d.b = b;
    return plan_orientation_perm(pl, &d, b, phisR_hom, err, errlen);
}

/* ------------------------------------------------------------------ the plan as STATEV values
 * Every field of cart_plan once, in one list, so that storing and loading cannot disagree.
 * Integers are stored as their (exact) double values: the slots stay ordinary finite numbers
 * for a host that prints, averages or checks its state variables. */
#define PLAN_FIELDS(X)                                                                        \
    X(xi) X(phi0R) X(phi1R) X(phisR) X(alpha) X(a1) X(a2) X(beta) X(penalty_w) X(J_crit)      \
    X(r) X(q2) X(c_fib) X(c1b) X(R_K[0]) X(R_K[1]) X(R_K[2]) X(R_K[3]) X(R_K[4]) X(R_K[5])   \
    X(R_K[6]) X(R_K[7]) X(R_K[8]) X(dens.a) X(dens.norm) X(dens.E2) X(dens.E4) X(dens.b)       \
    X(sphere) X(n_theta) X(n_phi) X(phi_adapt) X(tol) X(theta_piece) X(n_design) X(clip)      \
    X(perm_model) X(k0R) X(perm_M) X(kappa) X(z_digits) X(z_fixed)
#define PLAN_COUNT_ONE(f) +1
_Static_assert(0 PLAN_FIELDS(PLAN_COUNT_ONE) == CART_PLAN_NVALUES, "CART_PLAN_NVALUES");

void cart_plan_store(const cart_plan *pl, double *v)
{
#define PLAN_STORE(f) *v++ = (double)pl->f;
    PLAN_FIELDS(PLAN_STORE)
#undef PLAN_STORE
}

void cart_plan_load(cart_plan *pl, const double *v)
{
    memset(pl, 0, sizeof *pl);   /* padding as cart_plan_build leaves it */
#define PLAN_LOAD(f) pl->f = _Generic(pl->f, int: (int)*v, default: *v); v++;
    PLAN_FIELDS(PLAN_LOAD)
#undef PLAN_LOAD
}
