/* umatht.c: the permeability as an Abaqus UMATHT, for hosts that run pore pressure through
 * the heat-transfer analogy ("temperature" = pore pressure p, MPa).
 *
 * UMATHT receives no deformation: it reads what the cartilage UMAT wrote into the SAME
 * STATEV array at this material point in the same iteration (Abaqus calls UMAT before
 * UMATHT and shares STATEV; NSTATV >= 23): F (STATEV 8-16), phi_1R, phi_sR, b, K and
 * phi_sR,hom (STATEV 17-23).  See umat/README.md for what a host must do.
 *
 * Conventions by CMNAME (same rule as the UMAT):
 *   default    Abaqus: DTEMDX = grad p in the current configuration, FLUX = -k grad p
 *              (mm/s), DFDG = dFLUX/dDTEMDX = -k;
 *   CART_TL... or CART_NL... CalculiX (either mechanical convention): DTEMDX = Grad p in
 *              the reference configuration (conduction is always assembled on the reference
 *              volume), FLUX = -K Grad p with the material
 *              permeability K = J F^-1 k F^-T, DFDG = +K (CalculiX stores DFDG as the
 *              conductivity itself).
 * Storage: U = DUDT = DUDG = 0.  Both constituents are intrinsically incompressible, so
 * pore pressure stores no fluid; the storage of the biphasic mixture is the solid's volume
 * change dJ/dt, which the host must add as a source (Abaqus: RPL = -(dJ/dt)/J from the
 * mechanical side) -- see umat/README.md.
 * Thermal PROPS (<= 6, CalculiX's limit): 1 perm_model (0 const, 1 Holmes-Mow, 2 fibre),
 * 2 k0R [mm^4/(N s)], 3 M, 4 kappa, 5 depth_k (0/1), 6 z_tol (< 1) or a z order (>= 1).
 * CMNAME is read as CHARACTER*80 (CalculiX passes extra arguments before the lengths). */
#include "internal.h"
#include "umat_adapter.h"
#include <math.h>
#include <stdio.h>
#include <string.h>

int cart_umatht_props(cart_params *p, const double *props, int nprops, char *err, size_t errlen)
{
    cart_params_default(p);
    if (nprops != 6) {
        snprintf(err, errlen, "UMATHT: NPROPS = %d, the permeability takes exactly 6 thermal "
                 "constants (umat/README.md)", nprops);
        return CART_E_PARAM;
    }
    for (int i = 0; i < 6; i++)
        if (!isfinite(props[i])) {
            snprintf(err, errlen, "UMATHT: PROPS(%d) = %g is not finite", i + 1, props[i]);
            return CART_E_PARAM;
        }
    if (props[0] != 0 && props[0] != 1 && props[0] != 2) {
        snprintf(err, errlen, "UMATHT: parameter perm_model (PROPS(1)) = %g must be 0, 1 or 2", props[0]);
        return CART_E_PARAM;
    }
    if (props[4] != 0 && props[4] != 1) {
        snprintf(err, errlen, "UMATHT: parameter depth_k (PROPS(5)) = %g must be 0 or 1", props[4]);
        return CART_E_PARAM;
    }
    p->perm_model = (int)props[0];
    p->k0R = props[1];
    p->perm_M = props[2];
    p->kappa = props[3];
    p->depth_k = (int)props[4];
    if (props[5] >= 1.0) {
        if (props[5] != floor(props[5]) || props[5] > 64) {
            snprintf(err, errlen, "UMATHT: parameter z_order (PROPS(6)) = %g must be an integer <= 64", props[5]);
            return CART_E_PARAM;
        }
        p->z_order = (int)props[5];
    } else {
        p->z_tol = props[5];
    }
    return cart_params_check(p, err, errlen);
}

int cart_umatht_point(const double *props, int nprops, const double *statev, int nstatv,
                      int frame, cart_perm_result *res, char *err, size_t errlen)
{
    cart_params p;
    int rc = cart_umatht_props(&p, props, nprops, err, errlen);
    if (rc) return rc;
    if (nstatv < CART_NSTATV_UMATHT) {
        snprintf(err, errlen, "UMATHT: NSTATV = %d, the deformation hand-over needs %d (*DEPVAR)",
                 nstatv, CART_NSTATV_UMATHT);
        return CART_E_PARAM;
    }
    if (statev[CART_SV_XISET] != 1.0) {
        snprintf(err, errlen, "UMATHT: STATEV holds no deformation (STATEV(2) = %g): the cartilage "
                 "UMAT must run before UMATHT at the same point and share STATEV", statev[CART_SV_XISET]);
        return CART_E_PARAM;
    }
    cart_plan plan;
    rc = cart_perm_plan_init(&plan, &p, statev[CART_SV_PHI1], statev[CART_SV_PHIS], statev[CART_SV_B],
                             statev + CART_SV_K, statev[CART_SV_PHISHOM], err, errlen);
    if (rc) return rc;
    (void)frame;
    return cart_permeability(&plan, statev + CART_SV_F, 0, res);
}

void umatht_(CART_UMATHT_ARGS)
{
    (void)temp; (void)dtemp; (void)time; (void)dtime; (void)predef; (void)dpred; (void)coords;
    (void)noel; (void)npt; (void)layer; (void)kspt; (void)kstep; (void)kinc;
    cart_umat_announce();
    int frame = cart_umat_mode(cmname, cmname_len < 80 ? cmname_len : 80);
    int n = *ntgrd;
    char err[512];
    if (n < 1 || n > 3) {
        snprintf(err, sizeof err, "UMATHT: NTGRD = %d", n);
        cart_umat_fatal(err);
    }
    cart_perm_result r;
    int rc = cart_umatht_point(props, *nprops, statev, *nstatv, frame, &r, err, sizeof err);
    if (rc == CART_E_PARAM) cart_umat_fatal(err);
    *u = 0.0;
    *dudt = 0.0;
    for (int i = 0; i < n; i++) {
        dudg[i] = 0.0;
        dfdt[i] = 0.0;
    }
    if (rc != CART_OK) {
        /* inadmissible deformation handed over: ask for a smaller increment */
        if (*pnewdt < 0.0 || *pnewdt > 0.25) *pnewdt = 0.25;
        for (int i = 0; i < n * n; i++) dfdg[i] = 0.0;
        for (int i = 0; i < n; i++) flux[i] = 0.0;
        return;
    }
    /* Abaqus: spatial k, DFDG = -k; CalculiX (CART_TL or CART_NL: its conduction is always on
     * the reference volume): material K, DFDG = +K */
    int calculix = frame != CART_FRAME_SPATIAL;
    const double *kk = calculix ? r.K : r.k;
    double sign = calculix ? 1.0 : -1.0;
    static const int vo[3][3] = {{0, 3, 4}, {3, 1, 5}, {4, 5, 2}};
    double fl[3], dg[9];
    int bad = 0;
    for (int i = 0; i < n; i++) {
        double f = 0.0;
        for (int j = 0; j < n; j++) {
            f -= kk[vo[i][j]] * dtemdx[j];
            dg[i + n * j] = sign * kk[vo[i][j]];
        }
        fl[i] = f;
        bad |= !isfinite(f);
    }
    if (bad) {
        /* a pressure gradient that is not finite, or a flux that overflows: not an answer */
        if (*pnewdt < 0.0 || *pnewdt > 0.25) *pnewdt = 0.25;
        for (int i = 0; i < n * n; i++) dfdg[i] = 0.0;
        for (int i = 0; i < n; i++) flux[i] = 0.0;
        return;
    }
    memcpy(flux, fl, (size_t)n * sizeof *fl);
    memcpy(dfdg, dg, (size_t)(n * n) * sizeof *dg);
}
