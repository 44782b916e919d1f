/* abaqus_umat.c: the Abaqus UMAT entry point (Fortran ABI).  Host convention from CMNAME:
 *   default    Abaqus NLGEOM: STRESS Cauchy, DDSDDE the Jaumann-rate tangent (umat/MODEL.md 3);
 *   CART_TL... CalculiX "ABAQUS" materials: STRESS PK2, DDSDDE dS/dE (total Lagrangian);
 *   CART_NL... CalculiX "ABAQUSNL": STRESS R^T sigma R, DDSDDE the rotated Truesdell tangent
 *              of Kirchhoff stress U(x)U(x)U(x)U : CC.
 * F = DFGRD1 in every mode.  NTENS = 6
 * (11,22,33,12,13,23) or 4 (11,22,33,12: axisymmetric r,z,hoop / plane strain).  Thin: it
 * unpacks PROPS, STATEV and COORDS, calls the kernel and repacks.  PROPS and STATEV
 * layouts: umat/README.md. */
#include "internal.h"
#include "umat_adapter.h"
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static pthread_once_t banner_once = PTHREAD_ONCE_INIT;

static void banner(void)
{
    const char *q = getenv("CARTUMAT_QUIET");
    if (q && *q && strcmp(q, "0")) return;
    fprintf(stderr, "cartumat %s: Federico-Grillo cartilage UMAT loaded\n", CART_VERSION);
}

void cart_umat_announce(void) { pthread_once(&banner_once, banner); }

/* Abaqus' own stop routine (Fortran SUBROUTINE XIT): inside Abaqus a user subroutine must
 * end the job through it so that the .msg/.dat files are closed properly.  Weak: where the
 * host provides none, the address is null and we fall back to exit(3). */
extern void xit_(void) __attribute__((weak));

void cart_umat_fatal(const char *msg)
{
    fprintf(stderr, "cartumat: fatal: %s\n", msg);
    fflush(stderr);
    if (xit_) xit_();
    exit(3);
}

int cart_umat_point(const double *props, int nprops, double *statev, int nstatv,
                    const double *coords, const double *dfgrd1, int frame, cart_result *res,
                    char *err, size_t errlen)
{
    cart_params p;
    int rc = cart_params_from_props(&p, props, nprops, err, errlen);
    if (rc) return rc;
    if (nstatv < CART_NSTATV_MIN) {
        snprintf(err, errlen, "NSTATV = %d: the cartilage UMAT needs at least %d state variables "
                 "(*DEPVAR; layout in umat/README.md)", nstatv, CART_NSTATV_MIN);
        return CART_E_PARAM;
    }
    if (statev[CART_SV_XISET] != 1.0) {
        statev[CART_SV_XI] = cart_depth_from_coords(&p, coords);
        statev[CART_SV_XISET] = 1.0;
    }
    cart_plan plan;
    rc = cart_plan_build(&plan, &p, statev[CART_SV_XI], err, errlen);   /* p checked above */
    if (rc) return rc;
    double F[9];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) F[3 * i + j] = dfgrd1[i + 3 * j];   /* column-major in */
    rc = cart_point(&plan, F, frame, CART_WANT_ALL, res);
    if (rc == CART_OK) {
        double out[CART_NSTATV_MAX];
        out[CART_SV_J] = res->J;
        out[CART_SV_ACTIVE] = res->active;
        out[CART_SV_I4MIN] = res->I4min;
        out[CART_SV_I4MAX] = res->I4max;
        out[CART_SV_W] = res->W;
        for (int k = 0; k < 9; k++) out[CART_SV_F + k] = F[k];
        out[CART_SV_PHI1] = plan.phi1R;
        out[CART_SV_PHIS] = plan.phisR;
        out[CART_SV_B] = plan.dens.b;
        for (int k = 0; k < 3; k++) out[CART_SV_K + k] = plan.R_K[3 * k + 2];
        out[CART_SV_PHISHOM] = p.phi0R + p.phi1R;
        for (int k = CART_SV_J; k < CART_NSTATV_MAX && k < nstatv; k++) statev[k] = out[k];
    } else {
        /* a finite fallback tangent: the reference-state one; where even that is not finite
         * (parameters at the edge of the double range), zero: always defined */
        double I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
        cart_result r0;
        if (cart_point(&plan, I, frame, CART_WANT_ALL, &r0) == CART_OK) {
            memcpy(res->tangent, r0.tangent, sizeof r0.tangent);
            memcpy(res->ddsdde, r0.ddsdde, sizeof r0.ddsdde);
        } else {
            memset(res->tangent, 0, sizeof res->tangent);
            memset(res->ddsdde, 0, sizeof res->ddsdde);
        }
    }
    return rc;
}

int cart_umat_mode(const char *cmname, size_t len)
{
    /* CMNAME is blank-padded, not NUL-terminated; hosts may upper-case it */
    char buf[32] = {0};
    size_t n = 0;
    while (n < len && n < sizeof buf - 1 && cmname[n] && cmname[n] != ' ') {
        char c = cmname[n];
        buf[n++] = (c >= 'a' && c <= 'z') ? (char)(c - 32) : c;
    }
    /* CalculiX strips its ABAQUS / ABAQUSNL routing prefix for the UMAT but passes the
     * full material name to UMATHT: skip it here so both see the same mode */
    const char *s = buf;
    if (!strncmp(s, "ABAQUSNL", 8)) s += 8;
    else if (!strncmp(s, "ABAQUS", 6)) s += 6;
    if (!strncmp(s, "CART_TL", 7)) return CART_FRAME_MATERIAL;
    if (!strncmp(s, "CART_NL", 7)) return CART_FRAME_ROTATED;
    return CART_FRAME_SPATIAL;
}

void cart_umat_pack(int ntens, const double *v6, const double *m36, double *stress, double *ddsdde)
{
    /* NTENS = 4 (11, 22, 33, 12) is the leading block of our Voigt order 11, 22, 33, 12, 13, 23,
     * so both sizes are the same transposing copy (DDSDDE column-major out) */
    for (int a = 0; a < ntens; a++) {
        if (stress) stress[a] = v6[a];
        for (int b = 0; b < ntens; b++) ddsdde[a + ntens * b] = m36[6 * a + b];
    }
}

void umat_(CART_UMAT_ARGS)
{
    (void)spd; (void)scd; (void)rpl; (void)ddsddt; (void)drplde; (void)drpldt; (void)stran;
    (void)dstran; (void)time; (void)dtime; (void)temp; (void)dtemp; (void)predef; (void)dpred;
    (void)drot; (void)celent; (void)dfgrd0; (void)noel; (void)npt; (void)layer;
    (void)kspt; (void)kstep; (void)kinc;
    cart_umat_announce();
    char err[512];
    if (!((*ntens == 6 && *ndi == 3 && *nshr == 3) || (*ntens == 4 && *ndi == 3 && *nshr == 1))) {
        snprintf(err, sizeof err, "NTENS = %d (NDI = %d, NSHR = %d): only 3-D (6) and "
                 "axisymmetric/plane strain (4) elements are supported", *ntens, *ndi, *nshr);
        cart_umat_fatal(err);
    }
    int frame = cart_umat_mode(cmname, cmname_len);
    cart_result res;
    int rc = cart_umat_point(props, *nprops, statev, *nstatv, coords, dfgrd1, frame, &res, err,
                             sizeof err);
    if (rc == CART_E_PARAM) cart_umat_fatal(err);
    if (rc != CART_OK) {
        /* inadmissible kinematics: keep STRESS, ask for a smaller increment */
        if (*pnewdt < 0.0 || *pnewdt > 0.25) *pnewdt = 0.25;
        cart_umat_pack(*ntens, res.stress, frame == CART_FRAME_SPATIAL ? res.ddsdde : res.tangent,
                       NULL, ddsdde);
        return;
    }
    cart_umat_pack(*ntens, res.stress, frame == CART_FRAME_SPATIAL ? res.ddsdde : res.tangent,
                   stress, ddsdde);
    *sse = res.W;
}
