/* params.c: the parameter table (one table drives defaults, PROPS unpacking, validation and
 * the documentation), and the checks that give one message per invalid value. */
#include "cartumat.h"
#include "gauss.h"
#include "internal.h"
#include <math.h>
#include <stdio.h>
#include <string.h>

#define INF HUGE_VAL

/* Thesis b(xi) table (umat/MODEL.md 2, reading of Fig. 7.4). */
static const double thesis_b_xi[5] = {0.0, 0.5, 0.7, 0.9, 1.0};
static const double thesis_b_val[5] = {8.0, 4.0, 0.0, -4.0, -8.0};

/* rows of the table, in order (the checks index it directly: no string search per call) */
enum {
    P_H_A0exp,
    P_nu0,
    P_beta,
    P_E1,
    P_nu1,
    P_c1b,
    P_J_crit,
    P_q,
    P_r,
    P_phi0R,
    P_phi1R,
    P_b,
    P_K,
    P_depth_axis,
    P_z_bone,
    P_thickness,
    P_fibres,
    P_switches,
    P_penalty,
    P_depth_comp,
    P_depth_b,
    P_sphere,
    P_sphere_tol,
    P_sphere_order,
    P_xi,
    P_b_table,
    P_perm_model,
    P_k0R,
    P_M,
    P_kappa,
    P_depth_k,
    P_e_Rhom,
    P_z_tol,
    P_z_order,
    P_COUNT
};

static const cart_param_info table[P_COUNT] = {
    {"H_A0exp", "MPa", "experimental aggregate modulus of the tissue (H_A0 = H_A0exp / phi0R)", 1, 0.5, 1e-9, 1e5},
    {"nu0", "-", "Poisson ratio of the matrix", 2, 0.1, -0.999, 0.499},
    {"beta", "-", "Holmes-Mow exponent beta = a1 + 2 a2", 3, 1.0, 1e-6, 50.0},
    {"E1", "MPa", "Young's modulus of collagen (for c1b by (7.49))", 4, 10.0, 0.0, 1e6},
    {"nu1", "-", "Poisson ratio of collagen (for c1b by (7.49))", 5, 0.3, -0.999, 0.499},
    {"c1b", "MPa", "fibre ensemble modulus; 0 = derive from E1, nu1 and E0 by (7.49)", 6, 0.0, 0.0, 1e6},
    {"J_crit", "-", "compaction penalty active for J < J_crit; J_crit in ]phi_sR, 1]", 7, 0.6, 0.0, 1.0},
    {"q", "-", "penalty exponent, integer >= 2", 8, 2.0, 2.0, 50.0},
    {"r", "-", "penalty exponent in ]0, 1]", 9, 0.5, 1e-9, 1.0},
    {"phi0R", "-", "proteoglycan volume fraction (uniform, or depth average of (7.46))", 10, 0.065 - 0.062 / 3.0, 0.0, 0.999},
    {"phi1R", "-", "collagen volume fraction (uniform, or depth average of (7.46))", 11, 0.135 + 0.062 / 3.0, 0.0, 0.999},
    {"b", "-", "concentration of the fibre density (7.44); with depth_b on in PROPS: b(0) of the thesis b(xi) shape", 12, 0.0, -1000.0, 1000.0},
    {"K", "-", "axis of transverse isotropy (3 numbers; 0 0 0 = the depth axis)", 13, 0.0, -INF, INF},
    {"depth_axis", "-", "coordinate (1, 2 or 3) that measures depth", 16, 3.0, 1.0, 3.0},
    {"z_bone", "mm", "coordinate of the cartilage-bone interface", 17, 0.0, -INF, INF},
    {"thickness", "mm", "cartilage thickness", 18, 1.0, 1e-12, INF},
    {"fibres", "-", "0 off, 1 isotropic part only, 2 full (INI: off / iso / full)", 19, 2.0, 0.0, 2.0},
    {"switches", "-", "sum of 1 compaction penalty, 2 depth composition, 4 b(xi) table, 8 baseline design rule (INI: the four keys below)", 20, 1.0, 0.0, 15.0},
    {"penalty", "-", "INI: compaction penalty on/off (PROPS(20) bit 1)", 0, 1.0, 0.0, 1.0},
    {"depth_comp", "-", "INI: depth profiles of composition (7.46) and alpha (7.40)-(7.43) on/off (PROPS(20) bit 2)", 0, 0.0, 0.0, 1.0},
    {"depth_b", "-", "INI: b from b_table on/off (PROPS(20) bit 4)", 0, 0.0, 0.0, 1.0},
    {"sphere", "-", "INI: sphere rule meridian (exact tension boundary) / design (baseline; PROPS(20) bit 8)", 0, 2.0, 1.0, 2.0},
    {"sphere_tol", "-", "sphere rule: tolerance (< 1) choosing the order from b, or a fixed order (>= 1; INI: sphere_order)", 21, 1e-6, 1e-14, 1e7},
    {"sphere_order", "-", "INI: fixed order instead of sphere_tol: Gauss points per piece (meridian) or points N (design); 0 = from sphere_tol", 0, 0.0, 0.0, 1e7},
    {"xi", "-", "depth of the point for single-point drivers (hosts compute it from coordinates)", 0, 0.5, 0.0, 1.0},
    {"b_table", "-", "b(xi) table 'xi:b xi:b ...' used when depth_b = on (default: thesis Fig. 7.4 reading)", 0, 0.0, -1000.0, 1000.0},
    {"perm_model", "-", "permeability model: const / holmes_mow / fibre (hook and UMATHT PROPS(1): 0 / 1 / 2)", 0, 2.0, 0.0, 2.0},
    {"k0R", "mm^4/(N s)", "reference permeability k_0R,hom", 0, 0.001, 1e-30, 1e10},
    {"M", "-", "Holmes-Mow exponent M of k_0(J) (7.25)", 0, 4.638, 0.0, 100.0},
    {"kappa", "-", "Holmes-Mow exponent kappa of k_0(J) (7.25)", 0, 0.0848, 0.0, 100.0},
    {"depth_k", "-", "depth-dependent k_0R(xi) of (7.50)-(7.51)", 0, 0.0, 0.0, 1.0},
    {"e_Rhom", "-", "homogeneous void ratio e_R,hom of (7.50)", 0, 4.0, 1e-9, 1e6},
    {"z_tol", "-", "tolerance of the structure integral z(C) (6.38)", 0, 1e-10, 1e-15, 0.5},
    {"z_order", "-", "Gauss points in Theta for z(C); 0 = from z_tol", 0, 0.0, 0.0, 64},
};

_Static_assert(sizeof table / sizeof table[0] == P_COUNT, "parameter table and its row enum differ");

const cart_param_info *cart_param_table(int *n)
{
    *n = (int)(sizeof table / sizeof table[0]);
    return table;
}

void cart_params_default(cart_params *p)
{
    memset(p, 0, sizeof *p);
    p->H_A0exp = table[P_H_A0exp].def;
    p->nu0 = table[P_nu0].def;
    p->beta = table[P_beta].def;
    p->E1 = table[P_E1].def;
    p->nu1 = table[P_nu1].def;
    p->c1b = table[P_c1b].def;
    p->J_crit = table[P_J_crit].def;
    p->q = table[P_q].def;
    p->r = table[P_r].def;
    p->phi0R = table[P_phi0R].def;
    p->phi1R = table[P_phi1R].def;
    p->b = table[P_b].def;
    p->K[0] = p->K[1] = p->K[2] = 0.0;
    p->nb = 5;
    memcpy(p->b_xi, thesis_b_xi, sizeof thesis_b_xi);
    memcpy(p->b_val, thesis_b_val, sizeof thesis_b_val);
    p->depth_axis = 3;
    p->z_bone = 0.0;
    p->thickness = 1.0;
    p->xi = 0.5;
    p->fibres = CART_FIBRES_FULL;
    p->penalty = 1;
    p->depth_comp = 0;
    p->depth_b = 0;
    p->sphere = CART_SPHERE_MERIDIAN;
    p->sphere_tol = 1e-6;
    p->sphere_order = 0;
    p->perm_model = CART_PERM_FIBRE;
    p->k0R = table[P_k0R].def;
    p->perm_M = table[P_M].def;
    p->kappa = table[P_kappa].def;
    p->depth_k = 0;
    p->e_Rhom = table[P_e_Rhom].def;
    p->z_tol = table[P_z_tol].def;
    p->z_order = 0;
}

void cart_params_copy_perm(cart_params *dst, const cart_params *src)
{
    dst->perm_model = src->perm_model;
    dst->k0R = src->k0R;
    dst->perm_M = src->perm_M;
    dst->kappa = src->kappa;
    dst->depth_k = src->depth_k;
    dst->e_Rhom = src->e_Rhom;
    dst->z_tol = src->z_tol;
    dst->z_order = src->z_order;
}

/* ---------------------------------------------------------------- checks */
#define FAIL(...)                                        \
    do {                                                 \
        if (err && errlen) snprintf(err, errlen, __VA_ARGS__); \
        return CART_E_PARAM;                             \
    } while (0)

static int range(int row, double v, char *err, size_t errlen)
{
    const cart_param_info *t = &table[row];
    const char *key = t->key;
    if (!isfinite(v) || v < t->lo || v > t->hi) {
        if (t->props)
            FAIL("parameter %s (PROPS(%d)) = %.17g is outside its admissible range [%g, %g] %s",
                 key, t->props, v, t->lo, t->hi, t->unit);
        FAIL("parameter %s = %.17g is outside its admissible range [%g, %g] %s", key, v, t->lo,
             t->hi, t->unit);
    }
    return 0;
}

/* Shapes of the composition profiles (7.46) and their depth averages. */
double cart_phi0_shape(double xi) { return -0.062 * xi * xi + 0.038 * xi + 0.046; }
double cart_phi1_shape(double xi) { return 0.062 * xi * xi - 0.138 * xi + 0.204; }
const double cart_phi0_shape_mean = -0.062 / 3.0 + 0.019 + 0.046;
const double cart_phi1_shape_mean = 0.062 / 3.0 - 0.069 + 0.204;

/* (7.49) with E0 from H_A0 = H_A0exp / phi0R */
double cart_c1b_derived(const cart_params *p)
{
    double HA0 = p->H_A0exp / p->phi0R;
    double E0 = HA0 * (1 + p->nu0) * (1 - 2 * p->nu0) / (1 - p->nu0);
    return 0.25 * (p->E1 * (1 - p->nu1) / ((1 + p->nu1) * (1 - 2 * p->nu1)) -
                   E0 * (1 - 3 * p->nu0) / ((1 + p->nu0) * (1 - 2 * p->nu0)));
}

/* The constants every plan is built from, at their worst over the depth (phis_min: the
 * smallest phi_sR(xi), where the depth-dependent k_0R(xi) of (7.50) is largest).  NULL if all
 * are finite, else the name of the first that is not. */
static const char *derived_constants(const cart_params *p, double phis_min, double d[8])
{
    static const char *const names[8] = {"H_A0 = H_A0exp / phi0R", "lambda of H_A0, nu0",
                                         "mu of H_A0, nu0", "a1, a2 of (7.6)", "alpha of (7.6)",
                                         "alpha(xi) of (7.40)-(7.43)", "c1b", "k0R(xi) of (7.50)"};
    double HA = p->H_A0exp / p->phi0R, nu = p->nu0;
    double lam = HA * nu / (1.0 - nu), mu = HA * (1.0 - 2.0 * nu) / (2.0 * (1.0 - nu));
    double a1 = p->beta * (2.0 * mu - lam) / (2.0 * mu + lam), a2 = p->beta * lam / (2.0 * mu + lam);
    double alpha_hom = HA / (4.0 * p->beta);
    /* largest depth scalings s0, s1 of (7.46) on [0, 1]: phi0 at its vertex, phi1 at xi = 0 */
    double s0 = 1.0, s1 = 1.0;
    if (p->depth_comp) {
        s0 = cart_phi0_shape(0.038 / 0.124) / cart_phi0_shape_mean;
        s1 = cart_phi1_shape(0.0) / cart_phi1_shape_mean;
    }
    double alpha = alpha_hom * (p->phi0R * pow(s0, 2.0 * p->beta) + p->phi1R * pow(s1, 2.0 * p->beta));
    double c1b = p->c1b > 0.0 ? p->c1b : cart_c1b_derived(p);
    double k0 = p->depth_k ? cart_k0R_at(p, phis_min, p->phi0R + p->phi1R) : p->k0R;
    d[0] = HA;
    d[1] = lam;
    d[2] = mu;
    d[3] = a1 + a2;
    d[4] = alpha_hom;
    d[5] = alpha;
    d[6] = c1b * p->phi1R * s1;
    d[7] = k0;
    for (int i = 0; i < 8; i++)
        if (!isfinite(d[i])) return names[i];
    return NULL;
}

/* The checks.  *keys receives the INI key(s) at fault, space-separated, most likely first
 * (a combined condition names every key it reads), so that an INI reader can point at the line
 * the user wrote. */
int cart_params_check_keys(const cart_params *p, const char **keys, char *err, size_t errlen)
{
    int rc;
    const char *keys_dummy;
    if (!keys) keys = &keys_dummy;
    *keys = "";
#define R(k, v) if ((*keys = table[k].key, rc = range(k, v, err, errlen))) return rc
#define FAILK(k, ...) do { *keys = (k); FAIL(__VA_ARGS__); } while (0)
    R(P_H_A0exp, p->H_A0exp);
    R(P_nu0, p->nu0);
    R(P_beta, p->beta);
    R(P_E1, p->E1);
    R(P_nu1, p->nu1);
    R(P_c1b, p->c1b);
    R(P_J_crit, p->J_crit);
    R(P_q, p->q);
    R(P_r, p->r);
    R(P_phi0R, p->phi0R);
    R(P_phi1R, p->phi1R);
    R(P_b, p->b);
    R(P_thickness, p->thickness);
    R(P_xi, p->xi);
    R(P_sphere_tol, p->sphere_tol);
    /* the field is a tolerance; a fixed order is sphere_order (PROPS(21) >= 1 sets that) */
    if (p->sphere_tol >= 1.0)
        FAILK("sphere_tol", "parameter sphere_tol = %.17g must be a tolerance < 1 (a fixed order "
              "is sphere_order)", p->sphere_tol);
    if (p->q != floor(p->q)) FAILK("q", "parameter q (PROPS(8)) = %.17g must be an integer >= 2", p->q);
    if (p->phi0R <= 0.0)
        FAILK("phi0R", "parameter phi0R (PROPS(10)) = %.17g must be > 0 (it normalises H_A0exp)", p->phi0R);
    if (p->phi0R + p->phi1R >= 1.0)
        FAILK("phi1R phi0R", "parameters phi0R + phi1R = %.17g must be < 1 (no fluid left)", p->phi0R + p->phi1R);
    for (int k = 0; k < 3; k++)
        if (!isfinite(p->K[k])) FAILK("K", "parameter K (PROPS(%d)) = %.17g is not finite", 13 + k, p->K[k]);
    if (p->depth_axis < 1 || p->depth_axis > 3)
        FAILK("depth_axis", "parameter depth_axis (PROPS(16)) = %d must be 1, 2 or 3", p->depth_axis);
    if (!isfinite(p->z_bone)) FAILK("z_bone", "parameter z_bone (PROPS(17)) = %.17g is not finite", p->z_bone);
    if (p->fibres < 0 || p->fibres > 2)
        FAILK("fibres", "parameter fibres (PROPS(19)) = %d must be 0 (off), 1 (iso) or 2 (full)", p->fibres);
    if (p->sphere != CART_SPHERE_MERIDIAN && p->sphere != CART_SPHERE_DESIGN)
        FAILK("sphere", "parameter sphere = %d must be %d (meridian) or %d (design)", p->sphere,
             CART_SPHERE_MERIDIAN, CART_SPHERE_DESIGN);
    if (p->sphere_order < 0 ||
        (p->sphere == CART_SPHERE_MERIDIAN && p->sphere_order > GAUSS_NMAX) ||
        p->sphere_order > 10000000)
        FAILK("sphere_order sphere", "parameter sphere_order = %d is outside [0, %d]", p->sphere_order,
             p->sphere == CART_SPHERE_MERIDIAN ? GAUSS_NMAX : 10000000);
    /* phi_sR over the depth range, for J_crit */
    double phis_max = p->phi0R + p->phi1R, phis_min = phis_max;
    if (p->depth_comp) {
        /* phi_sR(xi) is a quadratic: its maximum on [0, 1] is at an end or at the vertex */
        double c2 = -0.062 * p->phi0R / cart_phi0_shape_mean + 0.062 * p->phi1R / cart_phi1_shape_mean;
        double c1 = 0.038 * p->phi0R / cart_phi0_shape_mean - 0.138 * p->phi1R / cart_phi1_shape_mean;
        double xs[3] = {0.0, 1.0, c2 != 0.0 ? -c1 / (2.0 * c2) : 0.0};
        phis_max = 0.0;
        phis_min = HUGE_VAL;
        for (int i = 0; i < 3; i++) {
            double xi = fmin(1.0, fmax(0.0, xs[i]));
            double s = p->phi0R * cart_phi0_shape(xi) / cart_phi0_shape_mean +
                       p->phi1R * cart_phi1_shape(xi) / cart_phi1_shape_mean;
            if (s > phis_max) phis_max = s;
            if (s < phis_min) phis_min = s;
        }
        if (phis_max >= 1.0)
            FAILK("phi1R phi0R depth_comp", "parameters phi0R = %g, phi1R = %g: the depth profiles (7.46) reach phi_sR = %g >= 1",
                 p->phi0R, p->phi1R, phis_max);
    }
    if (p->J_crit <= phis_max)
        FAILK("J_crit phi0R phi1R depth_comp", "parameter J_crit (PROPS(7)) = %.17g must exceed phi_sR = %.17g (admissible ]phi_sR, 1])",
             p->J_crit, phis_max);
    /* Derived constants must be finite (a tiny admissible phi0R can make H_A0 = H_A0exp /
     * phi0R overflow, and nothing downstream could then be finite): the plan of every depth
     * is built from these, so a parameter set passing here gives a finite plan. */
    {
        double d[8];
        const char *what = derived_constants(p, phis_min, d);
        if (what)
            FAILK("phi0R H_A0exp nu0 beta E1 nu1 c1b k0R M kappa e_Rhom",
                  "parameters H_A0exp = %g MPa, phi0R = %.17g, nu0 = %g, beta = %g: the derived "
                  "constant %s is not finite (admissible parameters give finite ones)",
                  p->H_A0exp, p->phi0R, p->nu0, p->beta, what);
    }
    if (p->fibres == CART_FIBRES_FULL && p->c1b == 0.0) {
        double c = cart_c1b_derived(p);
        if (!(c >= 0.0))
            FAILK("E1 nu1 c1b H_A0exp nu0 phi0R", "parameter c1b derived by (7.49) from E1 = %g MPa, nu1 = %g is negative (%g MPa): "
                 "raise E1 or set c1b (PROPS(6)) directly", p->E1, p->nu1, c);
    }
    if (p->depth_b) {
        if (p->nb < 1 || p->nb > CART_BTAB_MAX)
            FAILK("b_table", "parameter b_table has %d points, needs 1 to %d", p->nb, CART_BTAB_MAX);
        for (int i = 0; i < p->nb; i++) {
            if (!(p->b_xi[i] >= 0.0 && p->b_xi[i] <= 1.0) || (i && p->b_xi[i] <= p->b_xi[i - 1]))
                FAILK("b_table", "parameter b_table: xi = %g at point %d must increase within [0, 1]",
                     p->b_xi[i], i + 1);
            *keys = "b_table";
            if ((rc = range(P_b_table, p->b_val[i], err, errlen))) return rc;
        }
    }
    if (p->perm_model < 0 || p->perm_model > 2)
        FAILK("perm_model", "parameter perm_model = %d must be 0 (const), 1 (holmes_mow) or 2 (fibre)", p->perm_model);
    R(P_k0R, p->k0R);
    R(P_M, p->perm_M);
    R(P_kappa, p->kappa);
    R(P_e_Rhom, p->e_Rhom);
    R(P_z_tol, p->z_tol);
    if (p->z_order < 0 || p->z_order > 64)
        FAILK("z_order", "parameter z_order = %d is outside [0, 64]", p->z_order);
#undef R
#undef FAILK
    return CART_OK;
}

int cart_params_check(const cart_params *p, char *err, size_t errlen)
{
    return cart_params_check_keys(p, NULL, err, errlen);
}

/* ---------------------------------------------------------------- PROPS */
#define NPROPS_CART 21

int cart_params_from_props(cart_params *p, const double *props, int nprops, char *err,
                           size_t errlen)
{
    cart_params_default(p);
    if (nprops != NPROPS_CART)
        FAIL("NPROPS = %d: the cartilage UMAT takes exactly %d PROPS (layout in umat/README.md)",
             nprops, NPROPS_CART);
    for (int i = 0; i < nprops; i++)
        if (!isfinite(props[i])) FAIL("PROPS(%d) = %g is not finite", i + 1, props[i]);
    p->H_A0exp = props[0];
    p->nu0 = props[1];
    p->beta = props[2];
    p->E1 = props[3];
    p->nu1 = props[4];
    p->c1b = props[5];
    p->J_crit = props[6];
    p->q = props[7];
    p->r = props[8];
    p->phi0R = props[9];
    p->phi1R = props[10];
    p->b = props[11];
    p->K[0] = props[12];
    p->K[1] = props[13];
    p->K[2] = props[14];
    if (props[15] != floor(props[15]) || props[15] < 1 || props[15] > 3)
        FAIL("parameter depth_axis (PROPS(16)) = %g must be 1, 2 or 3", props[15]);
    p->depth_axis = (int)props[15];
    p->z_bone = props[16];
    p->thickness = props[17];
    if (props[18] != 0 && props[18] != 1 && props[18] != 2)
        FAIL("parameter fibres (PROPS(19)) = %g must be 0 (off), 1 (iso) or 2 (full)", props[18]);
    p->fibres = (int)props[18];
    if (props[19] != floor(props[19]) || props[19] < 0 || props[19] > 15)
        FAIL("parameter switches (PROPS(20)) = %g must be an integer sum of 1, 2, 4, 8", props[19]);
    int sw = (int)props[19];
    p->penalty = (sw & 1) != 0;
    p->depth_comp = (sw & 2) != 0;
    p->depth_b = (sw & 4) != 0;
    p->sphere = (sw & 8) ? CART_SPHERE_DESIGN : CART_SPHERE_MERIDIAN;
    double t = props[20];
    if (!(t > 0.0))
        FAIL("parameter sphere_tol (PROPS(21)) = %g must be a tolerance in ]0, 1[ or an order >= 1", t);
    if (t < 1.0) {
        p->sphere_tol = t;
        p->sphere_order = 0;
    } else {
        if (t != floor(t) || t > 1e7) FAIL("parameter sphere_tol (PROPS(21)) = %g: an order must be an integer", t);
        p->sphere_order = (int)t;
    }
    if (p->depth_b) {
        /* compact table: the thesis b(xi) shape scaled so that b(0) = PROPS(12) */
        p->nb = 5;
        for (int i = 0; i < 5; i++) {
            p->b_xi[i] = thesis_b_xi[i];
            p->b_val[i] = thesis_b_val[i] * p->b / 8.0;
        }
    }
    return cart_params_check(p, err, errlen);
}

int cart_params_to_props(const cart_params *p, double props[21], char *err, size_t errlen)
{
    int rc = cart_params_check(p, err, errlen);
    if (rc) return rc;
    if (p->depth_b) {
        /* only the thesis b(xi) shape, scaled by b(0), fits in PROPS */
        int same = p->nb == 5;
        for (int i = 0; same && i < 5; i++)
            same = p->b_xi[i] == thesis_b_xi[i] &&
                   fabs(p->b_val[i] - thesis_b_val[i] * p->b_val[0] / 8.0) <= 1e-12 * (1 + fabs(p->b_val[0]));
        if (!same)
            FAIL("parameter b_table: only the thesis b(xi) shape scaled by b(0) fits in PROPS");
    }
    double v[21] = {p->H_A0exp, p->nu0, p->beta, p->E1, p->nu1, p->c1b, p->J_crit, p->q, p->r,
                    p->phi0R, p->phi1R, p->depth_b ? p->b_val[0] : p->b, p->K[0], p->K[1], p->K[2],
                    (double)p->depth_axis, p->z_bone, p->thickness, (double)p->fibres,
                    (double)((p->penalty ? 1 : 0) + (p->depth_comp ? 2 : 0) + (p->depth_b ? 4 : 0) +
                             (p->sphere == CART_SPHERE_DESIGN ? 8 : 0)),
                    p->sphere_order ? (double)p->sphere_order : p->sphere_tol};
    if (p->sphere_order == 0 && p->sphere_tol >= 1.0)
        FAIL("parameter sphere_tol = %g: PROPS(21) reads values >= 1 as an order", p->sphere_tol);
    memcpy(props, v, sizeof v);
    return CART_OK;
}
